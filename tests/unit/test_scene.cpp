// test_scene.cpp — scene parsing, its errors (file:line), mesh triangles and the camera matrix.
#include "core/scene.h"
#include "scene_test_util.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

namespace {

std::string scenePath(const std::string& name) {
  return std::string(TEXFILTER_SOURCE_DIR) + "/scenes/" + name + ".toml";
}

// The shipped scenes: the names of scenes/*.toml, sorted (so a new scene is covered at once).
std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TEXFILTER_SOURCE_DIR) + "/scenes"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

} // namespace

TEST(SceneParse, MinimalSceneHasDefaults) {
  Scene scene;
  std::string error;
  ASSERT_TRUE(parseScene(scene, kMinimal, "mini.toml", error)) << error;
  EXPECT_EQ(scene.name, "t");
  EXPECT_EQ(scene.width, 1280);
  EXPECT_EQ(scene.height, 720);
  EXPECT_EQ(scene.texture.kind, TextureKind::Checker);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].kind, MeshKind::Plane);
  EXPECT_FALSE(scene.affineUv);
}

TEST(SceneParse, EveryShippedSceneLoads) {
  const std::vector<std::string> names = shippedScenes();
  ASSERT_GE(names.size(), 7u); // plane, magnify, rotated-plane, tunnel, miplevels, probe-d2, perspective
  for (const std::string& name : names) {
    if (!haveAssimpModels() && readText(scenePath(name)).find(kAssimpModels) != std::string::npos) {
      std::printf("%s: skipped, %s (Debian assimp-testmodels) is missing\n", name.c_str(), kAssimpModels);
      continue;
    }
    Scene scene;
    std::string error;
    EXPECT_TRUE(loadScene(scene, scenePath(name), error)) << name << ": " << error;
    EXPECT_EQ(scene.name, name);
    EXPECT_FALSE(scene.description.empty()) << name;
    EXPECT_FALSE(scene.meshes.empty()) << name;
    EXPECT_FALSE(scene.affineUv) << name << ": the CLI sets affine_uv, not the scene";
  }
}

TEST(SceneParse, ProbeD2MapsFourTexelsPerPixel) {
  Scene scene;
  std::string error;
  ASSERT_TRUE(loadScene(scene, scenePath("probe-d2"), error)) << error;
  ASSERT_EQ(scene.camera.projection, Projection::Orthographic);
  ASSERT_EQ(scene.meshes.size(), 1u);
  const MeshDesc& quad = scene.meshes[0];
  ASSERT_EQ(quad.kind, MeshKind::Quad);
  EXPECT_EQ(quad.extent.y, scene.camera.orthoHeight);
  EXPECT_EQ(quad.extent.x, scene.camera.orthoHeight * float(scene.width) / float(scene.height));
  EXPECT_EQ(scene.texture.size / scene.width, 4);
  EXPECT_EQ(scene.texture.size / scene.height, 4);
  EXPECT_EQ(scene.texture.kind, TextureKind::Miplevels);
}

TEST(SceneParse, ReadsAllFields) {
  std::string text = R"(name = "all"
description = "every field"
[output]
width = 64
height = 32
[camera]
eye = [1, 2, 3]
target = [0, 0.5, -1]
up = [0, 1, 0]
projection = "orthographic"
fov_y_deg = 45
ortho_height = 3.5
near = 0.5
far = 50
[texture]
kind = "checker"
size = 100
squares = 10
srgb = false
wrap = "mirror"
[render]
affine_uv = true
[[mesh]]
kind = "quad"
center = [1, 2, 3]
extent = [4, 5]
axis_u = [0, 0, 1]
axis_v = [0, 1, 0]
repeat = [2, 3]
[[mesh]]
kind = "cylinder"
radius = 2
length = 30
start = -1
segments = 12
repeat = 4
)";
  Scene scene;
  std::string error;
  ASSERT_TRUE(parseScene(scene, text, "all.toml", error)) << error;
  EXPECT_EQ(scene.description, "every field");
  EXPECT_EQ(scene.width, 64);
  EXPECT_EQ(scene.height, 32);
  EXPECT_EQ(scene.camera.eye, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.target, glm::vec3(0, 0.5f, -1));
  EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
  EXPECT_EQ(scene.camera.fovYDeg, 45.0f);
  EXPECT_EQ(scene.camera.orthoHeight, 3.5f);
  EXPECT_EQ(scene.camera.nearPlane, 0.5f);
  EXPECT_EQ(scene.camera.farPlane, 50.0f);
  EXPECT_EQ(scene.texture.size, 100);
  EXPECT_EQ(scene.texture.squares, 10);
  EXPECT_FALSE(scene.texture.srgb);
  EXPECT_EQ(scene.texture.wrap, WrapMode::Mirror);
  EXPECT_TRUE(scene.affineUv);
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[0].kind, MeshKind::Quad);
  EXPECT_EQ(scene.meshes[0].center, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.meshes[0].extent, glm::vec2(4, 5));
  EXPECT_EQ(scene.meshes[0].axisU, glm::vec3(0, 0, 1));
  EXPECT_EQ(scene.meshes[0].repeat, glm::vec2(2, 3));
  EXPECT_EQ(scene.meshes[1].kind, MeshKind::Cylinder);
  EXPECT_EQ(scene.meshes[1].radius, 2.0f);
  EXPECT_EQ(scene.meshes[1].length, 30.0f);
  EXPECT_EQ(scene.meshes[1].start, -1.0f);
  EXPECT_EQ(scene.meshes[1].segments, 12);
  EXPECT_EQ(scene.meshes[1].repeat, glm::vec2(4, 4));
}

TEST(SceneParse, FileTextureResolvesAgainstSceneFolder) {
  const std::filesystem::path dir = testTempDir("texfilter-scene-file-texture");
  std::filesystem::create_directories(dir / "tex");
  std::ofstream(dir / "tex" / "a.png") << "not really a png, but readable";
  std::string text = std::string(kMinimal);
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"file\"\npath = \"tex/a.png\"");
  Scene scene;
  std::string error;
  ASSERT_TRUE(parseScene(scene, text, (dir / "s.toml").string(), error)) << error;
  EXPECT_EQ(scene.texture.kind, TextureKind::File);
  EXPECT_TRUE(std::filesystem::equivalent(scene.texture.path, dir / "tex" / "a.png"));
  std::filesystem::remove_all(dir);
}

TEST(SceneErrors, SyntaxError) {
  expectError(std::string(kMinimal) + "[output]\nwidth = = 3\n", 10, "syntax");
}

TEST(SceneErrors, UnknownKey) {
  std::string text = kMinimal;
  text.insert(text.find("target"), "fvo_y_deg = 60\n");
  expectError(text, 4, "[camera] fvo_y_deg: unknown key");
  expectError(std::string("nmae = \"x\"\n") + kMinimal, 1, "nmae: unknown key");
}

TEST(SceneErrors, UnknownTable) {
  expectError(std::string(kMinimal) + "[cmaera]\neye = [0, 0, 0]\n", 9, "cmaera: unknown table");
  expectError(std::string(kMinimal) + "[camera.extra]\nx = 1\n", 9, "extra: unknown table");
}

TEST(SceneErrors, WrongType) {
  expectError(std::string(kMinimal) + "[output]\nwidth = \"wide\"\n", 10, "[output] width = \"wide\": expected an integer");
  expectError(std::string(kMinimal) + "[output]\nwidth = 12.5\n", 10, "expected an integer");
  std::string text = kMinimal;
  text.replace(text.find("eye = [0, 1, 4]"), 15, "eye = [0, \"1\", 4]");
  expectError(text, 3, "[camera] eye[1]");
  text = kMinimal;
  text.replace(text.find("eye = [0, 1, 4]"), 15, "eye = [0, 1]");
  expectError(text, 3, "expected an array of 3 numbers");
  expectError(std::string(kMinimal) + "[render]\naffine_uv = 1\n", 10, "expected true or false");
  expectError(std::string("camera = 3\n") + "name = \"t\"\n", 1, "expected a table");
}

TEST(SceneErrors, OutOfRange) {
  std::string text = kMinimal;
  text.insert(text.find("[texture]"), "fov_y_deg = 190\n");
  expectError(text, 5, "bad.toml:5: [camera] fov_y_deg = 190: must be in (0, 180)");
  expectError(std::string(kMinimal) + "[output]\nheight = 0\n", 10, "[output] height = 0: must be in [1, 16384]");
  expectError(std::string(kMinimal) + "[output]\nwidth = 16385\n", 10, "must be in [1, 16384]");
  text = kMinimal;
  text.insert(text.find("[texture]"), "near = 2.0\nfar = 1.0\n");
  expectError(text, 6, "0 < near < far");
  text = kMinimal;
  text.replace(text.find("target = [0, 0, 0]"), 18, "target = [0, 1, 4]");
  expectError(text, 4, "must differ from eye");
  text = kMinimal;
  text.insert(text.find("[texture]"), "up = [0, -1, -4]\n");
  expectError(text, 5, "not parallel");
  expectError(std::string(kMinimal) + "size = -1\n", 9, "must be > 0");
  text = kMinimal;
  text.insert(text.find("[[mesh]]"), "size = 8193\n");
  expectError(text, 7, "[texture] size = 8193: must be in [1, 8192]");
  expectError(std::string(kMinimal) + "rotate_deg = 400\n", 9, "rotate_deg = 400: must be in [-360, 360]");
}

TEST(SceneErrors, NonFiniteNumbers) {
  std::string text = kMinimal;
  text.insert(text.find("[texture]"), "fov_y_deg = nan\n");
  expectError(text, 5, "must be a finite number");
  expectError(std::string(kMinimal) + "repeat = inf\n", 9, "must be a finite number");
  expectError(std::string(kMinimal) + "repeat = 1e300\n", 9, "must be a finite number");
}

TEST(SceneErrors, IntegersAcceptedAsFloats) {
  Scene scene;
  std::string error;
  EXPECT_TRUE(parseScene(scene, std::string(kMinimal) + "size = 20\nrepeat = 3\n", "ok.toml", error)) << error;
  EXPECT_EQ(scene.meshes[0].size, 20.0f);
}

TEST(SceneErrors, MissingRequired) {
  std::string text = kMinimal;
  text.erase(text.find("kind = \"checker\""), 17);
  expectError(text, 5, "[texture]: missing required key kind");
  text = kMinimal;
  text.erase(text.find("eye = [0, 1, 4]\n"), 16);
  expectError(text, 2, "[camera]: missing required key eye");
  text = kMinimal;
  text.erase(text.find("[[mesh]]"));
  expectError(text, 1, "[[mesh]]");
  expectError("name = \"t\"\n[texture]\nkind = \"checker\"\n[[mesh]]\nkind = \"plane\"\n", 1,
              "missing required table [camera]");
  text = kMinimal;
  text.erase(0, text.find('\n') + 1);
  expectError(text, 1, "missing required key name");
  text = kMinimal;
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"file\"");
  expectError(text, 5, "missing required key path");
  expectError(std::string(kMinimal) + "[[mesh]]\nsize = 3\n", 9, "[[mesh]] #2: missing required key kind");
}

TEST(SceneErrors, BadEnumString) {
  std::string text = kMinimal;
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"bricks\"");
  expectError(text, 6, "[texture] kind = \"bricks\": expected \"checker\" | \"zoneplate\"");
  expectError(std::string(kMinimal) + "[texture.x]\n", 9, "unknown table");
  text = kMinimal;
  text.insert(text.find("[texture]"), "projection = \"fisheye\"\n");
  expectError(text, 5, "[camera] projection = \"fisheye\"");
  text = kMinimal;
  text.insert(text.find("[[mesh]]"), "wrap = \"border\"\n");
  expectError(text, 7, "\"repeat\" | \"clamp\" | \"mirror\"");
  text = kMinimal;
  text.replace(text.find("kind = \"plane\""), 14, "kind = \"sphere\"");
  expectError(text, 8, "[[mesh]] #1 kind = \"sphere\"");
}

TEST(SceneErrors, MissingTextureFile) {
  std::string text = kMinimal;
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"file\"\nsrgb = true\npath = \"no/such.png\"");
  expectError(text, 8, "[texture] path = \"no/such.png\": cannot read texture file");
}

TEST(SceneErrors, KeyNotValidForMeshKind) {
  expectError(std::string(kMinimal) + "radius = 2.0\n", 9, "[[mesh]] #1 (\"plane\") radius: unknown key");
  std::string text = std::string(kMinimal) + "[[mesh]]\nkind = \"cylinder\"\nradius = 2\nextent = [1, 2]\n";
  expectError(text, 12, "[[mesh]] #2 (\"cylinder\") extent: unknown key");
  text = kMinimal;
  text.insert(text.find("[[mesh]]"), "squares = 4\n");
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"zoneplate\"");
  expectError(text, 7, "[texture] squares = 4: only valid for kind \"checker\"");
}

TEST(SceneErrors, LoadSceneNamesFileAndLine) {
  std::string error;
  Scene scene;
  EXPECT_FALSE(loadScene(scene, "/no/such/scene.toml", error));
  EXPECT_EQ(error.rfind("/no/such/scene.toml: ", 0), 0u) << error;

  const std::filesystem::path dir = testTempDir("texfilter-scene-bad");
  const std::filesystem::path path = dir / "bad.toml";
  std::string text = kMinimal;
  text.insert(text.find("[texture]"), "fov_y_deg = 190\n");
  std::ofstream(path) << text;
  EXPECT_FALSE(loadScene(scene, path.string(), error));
  EXPECT_EQ(error, path.string() + ":5: [camera] fov_y_deg = 190: must be in (0, 180)");
  std::filesystem::remove_all(dir);
}

// Deterministic fuzzing: mutate the shipped scenes 1000 times; parseScene must return (true, or false
// with "source:line: message") and never crash or throw.
TEST(SceneFuzz, MutatedScenesNeverCrash) {
  std::vector<std::string> texts;
  for (const std::string& name : shippedScenes())
    texts.push_back(readText(scenePath(name)));
  ASSERT_FALSE(texts.empty());
  const char* replacements[] = {"1e400", "-1", "-0.0", "nan", "inf", "-inf", "\"x\"", "true", "[]",
                                "99999999999999999999", "0", "{}", "[1, [2]]", "1979-05-27", "\"\""};
  const char bytes[] = "[]{}=\"'#.,\n\t 0123456789-+eE_abc\\\x01\xff";
  uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&](uint64_t n) { // xorshift64*: the same sequence on every run
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (state * 0x2545F4914F6CDD1Dull >> 33) % n;
  };
  std::regex prefix(R"(^fuzz\.toml:[0-9]+: .+)");
  int accepted = 0;
  for (int iteration = 0; iteration < 1000; ++iteration) {
    std::string text = texts[next(texts.size())];
    int mutations = 1 + int(next(4));
    for (int m = 0; m < mutations && !text.empty(); ++m) {
      size_t at = next(text.size());
      switch (next(6)) {
      case 0: text.erase(at, 1 + next(8)); break;                                  // delete characters
      case 1: text.insert(at, text.substr(at, 1 + next(16))); break;               // duplicate
      case 2: text[at] = bytes[next(sizeof(bytes) - 1)]; break;                    // replace a character
      case 3: {                                                                    // swap a number
        size_t digit = text.find_first_of("0123456789", at);
        if (digit == std::string::npos)
          break;
        size_t end = text.find_first_not_of("0123456789.", digit);
        text.replace(digit, end - digit, replacements[next(std::size(replacements))]);
        break;
      }
      case 4: {                                                                    // drop a line
        size_t begin = text.rfind('\n', at);
        begin = begin == std::string::npos ? 0 : begin;
        size_t end = text.find('\n', at);
        text.erase(begin, end == std::string::npos ? std::string::npos : end - begin);
        break;
      }
      default: {                                                                   // duplicate a line
        size_t begin = text.rfind('\n', at);
        begin = begin == std::string::npos ? 0 : begin;
        size_t end = text.find('\n', at);
        text.insert(begin, text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
        break;
      }
      }
    }
    Scene scene;
    std::string error;
    bool ok = false;
    ASSERT_NO_THROW(ok = parseScene(scene, text, "fuzz.toml", error)) << text;
    if (ok) {
      ++accepted;
      EXPECT_FALSE(scene.meshes.empty());
    } else {
      EXPECT_TRUE(std::regex_search(error, prefix)) << "error: " << error << "\ntext:\n" << text;
    }
  }
  // Some mutations are harmless (comments, whitespace): the parser must not reject everything.
  RecordProperty("accepted", accepted);
  EXPECT_GT(accepted, 0);
}

TEST(SceneMesh, PlaneTrianglesAndCornerUv) {
  MeshDesc plane;
  plane.kind = MeshKind::Plane;
  plane.size = 10.0f;
  plane.repeat = {4.0f, 2.0f};
  std::vector<Vertex> tris;
  appendMeshTriangles(tris, plane);
  ASSERT_EQ(tris.size(), 6u);
  for (const Vertex& v : tris) {
    EXPECT_EQ(v.position.y, 0.0f);
    EXPECT_EQ(std::fabs(v.position.x), 5.0f);
    EXPECT_EQ(std::fabs(v.position.z), 5.0f);
    glm::vec2 expected = glm::vec2(v.position.x / 10.0f + 0.5f, v.position.z / 10.0f + 0.5f) * plane.repeat;
    EXPECT_EQ(v.uv, expected);
  }
  // Counter-clockwise seen from above: the normal points up.
  glm::vec3 n = glm::cross(tris[1].position - tris[0].position, tris[2].position - tris[0].position);
  EXPECT_GT(n.y, 0.0f);
}

// rotate_deg turns the plane about y and its texture with it: a corner keeps its uv and moves to
// the rotated position (90 degrees: (x, z) -> (z, -x)).
TEST(SceneMesh, RotatedPlaneTurnsItsTexture) {
  MeshDesc plane;
  plane.kind = MeshKind::Plane;
  plane.size = 10.0f;
  std::vector<Vertex> straight, turned;
  appendMeshTriangles(straight, plane);
  plane.rotateDeg = 90.0f;
  appendMeshTriangles(turned, plane);
  ASSERT_EQ(turned.size(), straight.size());
  for (size_t i = 0; i < turned.size(); ++i) {
    EXPECT_EQ(turned[i].uv, straight[i].uv);
    EXPECT_NEAR(turned[i].position.x, straight[i].position.z, 1e-5f);
    EXPECT_NEAR(turned[i].position.z, -straight[i].position.x, 1e-5f);
  }
}

TEST(SceneMesh, QuadCornersFollowTheDocumentedUv) {
  MeshDesc quad;
  quad.kind = MeshKind::Quad;
  quad.center = {1.0f, 2.0f, 3.0f};
  quad.extent = {4.0f, 2.0f};
  quad.axisU = {2.0f, 0.0f, 0.0f}; // lengths do not matter: the axes are directions
  quad.axisV = {0.0f, 1.0f, 0.0f};
  quad.repeat = {1.0f, 1.0f};
  std::vector<Vertex> tris;
  appendMeshTriangles(tris, quad);
  ASSERT_EQ(tris.size(), 6u);
  for (const Vertex& v : tris) {
    // uv (0,0) at centre - u/2 + v/2 (top-left), u along +x, v along -y.
    glm::vec3 expected = quad.center + glm::vec3((v.uv.x - 0.5f) * 4.0f, (0.5f - v.uv.y) * 2.0f, 0.0f);
    EXPECT_EQ(v.position, expected);
    EXPECT_TRUE(v.uv.x == 0.0f || v.uv.x == 1.0f);
    EXPECT_TRUE(v.uv.y == 0.0f || v.uv.y == 1.0f);
  }
  glm::vec3 n = glm::cross(tris[1].position - tris[0].position, tris[2].position - tris[0].position);
  EXPECT_GT(n.z, 0.0f); // faces U x V = +z
}

TEST(SceneMesh, CylinderSegmentsSeenFromInside) {
  MeshDesc cyl;
  cyl.kind = MeshKind::Cylinder;
  cyl.radius = 2.0f;
  cyl.length = 10.0f;
  cyl.start = 1.0f;
  cyl.segments = 8;
  cyl.repeat = {3.0f, 5.0f};
  std::vector<Vertex> tris;
  appendMeshTriangles(tris, cyl);
  ASSERT_EQ(tris.size(), size_t(8 * 6));
  float maxU = 0.0f;
  for (const Vertex& v : tris) {
    EXPECT_NEAR(glm::length(glm::vec2(v.position)), 2.0f, 1e-5f);
    EXPECT_TRUE(v.position.z == 1.0f || v.position.z == -9.0f);
    EXPECT_EQ(v.uv.y, v.position.z == 1.0f ? 0.0f : 5.0f);
    maxU = std::max(maxU, v.uv.x);
  }
  EXPECT_EQ(maxU, 3.0f);
  for (size_t t = 0; t < tris.size(); t += 3) {
    glm::vec3 a = tris[t].position, b = tris[t + 1].position, c = tris[t + 2].position;
    glm::vec3 n = glm::cross(b - a, c - a);
    glm::vec3 centre = (a + b + c) / 3.0f;
    EXPECT_LT(glm::dot(n, glm::vec3(centre.x, centre.y, 0.0f)), 0.0f) << "normal must point to the axis";
  }
}

TEST(SceneCamera, TargetMapsToImageCentre) {
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    CameraDesc cam;
    cam.eye = {0.0f, 1.0f, 4.0f};
    cam.target = {0.0f, 0.6f, -10.0f};
    cam.projection = projection;
    glm::mat4 vp = cameraViewProj(cam, 16.0f / 9.0f);
    glm::vec4 clip = vp * glm::vec4(cam.target, 1.0f);
    EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-5f);
    EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-5f);
    float depth = clip.z / clip.w;
    EXPECT_GT(depth, 0.0f);
    EXPECT_LT(depth, 1.0f);
  }
}

TEST(SceneCamera, UpPointsToRowZeroAndRightToPositiveX) {
  CameraDesc cam;
  cam.eye = {0.0f, 0.0f, 5.0f};
  cam.target = {0.0f, 0.0f, 0.0f};
  glm::mat4 vp = cameraViewProj(cam, 1.0f);
  glm::vec4 above = vp * glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
  glm::vec4 right = vp * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_LT(above.y / above.w, 0.0f); // Vulkan: y = -1 is the top row
  EXPECT_GT(right.x / right.w, 0.0f);
}

TEST(SceneCamera, OrthoHeightSpansTheImage) {
  CameraDesc cam;
  cam.eye = {0.0f, 0.0f, 1.0f};
  cam.target = {0.0f, 0.0f, 0.0f};
  cam.projection = Projection::Orthographic;
  cam.orthoHeight = 2.0f;
  glm::mat4 vp = cameraViewProj(cam, 2.0f);
  glm::vec4 corner = vp * glm::vec4(2.0f, -1.0f, 0.0f, 1.0f); // bottom-right at aspect 2
  EXPECT_NEAR(corner.x, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 1.0f, 1e-6f);
}

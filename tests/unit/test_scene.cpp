// test_scene.cpp — scene parsing, its errors (file:line), mesh triangles and the camera matrix.
#include "core/scene.h"
#include "../fuzz/mutate.h"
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
#include <sys/stat.h>
#include <sstream>
#include <vector>

namespace {

std::string scenePath(const std::string& name) {
  return std::string(TEXFILTER_SOURCE_DIR) + "/scenes/" + name + ".toml";
}

// The shipped scenes: the names of scenes/*.toml, sorted (so a new scene is covered at once).
std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const std::filesystem::path& path : fuzz::shippedScenePaths(TEXFILTER_SOURCE_DIR)) names.push_back(path.stem().string());
  return names;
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
  expectError(text, 8, "[texture] path = \"no/such.png\": /"); // the path resolved
  expectError(text, 8, "/no/such.png: cannot read texture file: No such file or directory");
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

// Cameras the renderer cannot use, though every number is finite: each is a file:line error naming
// the key, not an all-black image.
TEST(SceneErrors, DegenerateCameras) {
  auto camera = [](const std::string& lines) {
    return "name = \"t\"\n[camera]\n" + lines + "[texture]\nkind = \"checker\"\n[[mesh]]\nkind = \"plane\"\n";
  };
  // eye and target differ by 1e-30: the difference's length underflows, it does not normalise.
  expectError(camera("eye = [1e-30, 0, 0]\ntarget = [0, 0, 0]\n"), 4, "the view direction target - eye does not normalise");
  // 1 / tan(fov / 2) overflows float.
  expectError(camera("eye = [0, 1, 4]\ntarget = [0, 0, 0]\nfov_y_deg = 1e-37\n"), 5,
              "[camera] fov_y_deg = 1.0000000000000001e-37: the projection's scale 1 / tan(fov_y_deg / 2) is not a finite");
  // 2 / ortho_height overflows; a huge height makes the width overflow at 16:9.
  expectError(camera("eye = [0, 1, 4]\ntarget = [0, 0, 0]\nprojection = \"orthographic\"\northo_height = 1e-45\n"), 6,
              "[camera] ortho_height = 9.9999999999999998e-46: the projection's scale 2 / ortho_height");
  expectError(camera("eye = [0, 1, 4]\ntarget = [0, 0, 0]\nprojection = \"orthographic\"\northo_height = 3e38\n"), 6,
              "the projection's scale 2 / ortho_height");
  // up: too small to normalise, or along the view direction (also by default: looking straight down).
  expectError(camera("eye = [0, 1, 4]\ntarget = [0, 0, 0]\nup = [0, 1e-30, 0]\n"), 5, "must be a non-zero direction that normalises in float");
  expectError(camera("eye = [0, 5, 0]\ntarget = [0, 0, 0]\n"), 2, "[camera] up: must be non-zero and not parallel");
  // near * far overflows float in the depth mapping.
  expectError(camera("eye = [0, 1, 4]\ntarget = [0, 0, 0]\nnear = 1e30\nfar = 3e38\n"), 6,
              "near and far do not give a finite depth mapping");
  // An eye beyond what float resolves for the rasteriser.
  expectError(camera("eye = [0, 1, 4e6]\ntarget = [0, 0, 0]\n"), 3, "reaches 4e+06 from the origin");
}

TEST(SceneErrors, GeometryBeyondFloatPrecision) {
  // A plane of size 1e7 reaches 7.07e6 from the origin (its corners): it used to render all black.
  expectError(std::string(kMinimal) + "size = 1e7\n", 7, "[[mesh]] #1 (\"plane\"): reaches 7.07e+06 from the origin");
  expectError(std::string(kMinimal) + "[[mesh]]\nkind = \"quad\"\ncenter = [0, 0, -2e6]\n", 9,
              "[[mesh]] #2 (\"quad\"): reaches 2e+06");
  expectError(std::string(kMinimal) + "[[mesh]]\nkind = \"cylinder\"\nradius = 3e6\n", 9, "[[mesh]] #2 (\"cylinder\"): reaches 3e+06");
  // Just inside the limit is accepted: a plane whose corners are 1e6 from the origin.
  Scene scene;
  std::string error;
  EXPECT_TRUE(parseScene(scene, std::string(kMinimal) + "size = 1414213\n", "ok.toml", error)) << error;
}

// A scene path that is not a regular file is refused before it is opened (a FIFO would block,
// /dev/zero would be read until memory runs out), and so is one over kMaxSceneBytes.
TEST(SceneLoad, SpecialFilesAndHugeFilesAreRefused) {
  const std::filesystem::path dir = testTempDir("texfilter-scene-special");
  Scene scene;
  std::string error;
  EXPECT_FALSE(loadScene(scene, dir.string(), error));
  EXPECT_EQ(error, dir.string() + ": is a folder, not a scene file");
  EXPECT_FALSE(loadScene(scene, "/dev/zero", error));
  EXPECT_EQ(error, "/dev/zero: is a device, not a scene file");
  const std::filesystem::path fifo = dir / "fifo.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(loadScene(scene, fifo.string(), error));
  EXPECT_EQ(error, fifo.string() + ": is a FIFO (named pipe), not a scene file");
  const std::filesystem::path huge = dir / "huge.toml";
  std::ofstream(huge) << kMinimal << std::string(kMaxSceneBytes, '#');
  EXPECT_FALSE(loadScene(scene, huge.string(), error));
  EXPECT_NE(error.find("larger than 1048576 bytes"), std::string::npos) << error;
  // A texture path that is a FIFO is refused at parse time, unopened.
  std::string text = kMinimal;
  text.replace(text.find("kind = \"checker\""), 16, "kind = \"file\"\npath = \"fifo.toml\"");
  const std::filesystem::path withFifo = dir / "fifo-texture.toml";
  std::ofstream(withFifo) << text;
  EXPECT_FALSE(loadScene(scene, withFifo.string(), error));
  EXPECT_EQ(error, withFifo.string() + ":7: [texture] path = \"fifo.toml\": " + fifo.string() +
                       ": is a FIFO (named pipe), not a texture file");
  std::filesystem::remove_all(dir);
}

// Deterministic fuzzing: mutate the shipped scenes 1000 times; parseScene must return (true, or false
// with "source:line: message") and never crash or throw.
TEST(SceneFuzz, MutatedScenesNeverCrash) {
  std::vector<std::string> texts = fuzz::shippedSceneTexts(TEXFILTER_SOURCE_DIR);
  ASSERT_FALSE(texts.empty());
  fuzz::Random random(0x9E3779B97F4A7C15ull);
  std::regex prefix(R"(^fuzz\.toml:[0-9]+: .+)");
  int accepted = 0;
  for (int iteration = 0; iteration < 1000; ++iteration) {
    std::string text = fuzz::mutate(texts[random.next(texts.size())], random);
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

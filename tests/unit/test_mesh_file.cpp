// test_mesh_file.cpp — file meshes (assimp) on Debian's assimp-testmodels: triangles, uv, node
// transforms, material textures (Windows paths), and each bad file as a scene error at its line.
#include "core/mesh_file.h"
#include "core/scene.h"
#include "core/textures.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace {

#define REQUIRE_MODELS()                                                                            \
  if (!haveAssimpModels()) GTEST_SKIP() << kAssimpModels << " is missing: install Debian's assimp-testmodels (tools/setup.sh)"

std::string model(const std::string& relative) { return std::string(kAssimpModels) + "/" + relative; }

const char* kCamera = "name = \"t\"\n[camera]\neye = [0, 1, 4]\ntarget = [0, 0, 0]\n";

// A scene of one file mesh (line 6 is its path), plus `extra` lines after it.
std::string fileMeshScene(const std::string& path, const std::string& extra = "") {
  return std::string(kCamera) + "[[mesh]]\nkind = \"file\"\npath = \"" + path + "\"\n" + extra;
}

std::string parseError(const std::string& text, const std::string& source = "s.toml") {
  Scene scene;
  std::string error;
  return parseScene(scene, text, source, error) ? "" : error;
}

void expectError(const std::string& text, const std::string& prefix, const std::string& fragment,
                 const std::string& source = "s.toml") {
  std::string error = parseError(text, source);
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << error;
  EXPECT_NE(error.find(fragment), std::string::npos) << error << "\nexpected: " << fragment;
}

} // namespace

TEST(MeshFile, GltfBoxHasItsTrianglesUvAndTexture) {
  REQUIRE_MODELS();
  MeshFile file;
  std::string error;
  MeshTransform scaled;
  scaled.scale = glm::vec3(2.0f);
  ASSERT_TRUE(loadMeshFile(file, model("glTF2/BoxTextured-glTF/BoxTextured.gltf"), 0, meshTransformMatrix(scaled), error)) << error;
  ASSERT_EQ(file.parts.size(), 1u);
  EXPECT_EQ(file.parts[0].triangles.size(), 36u); // 6 faces x 2 triangles
  // The accessor's bounds are +-0.5; the root node turns y into z, which keeps the cube; scale 2.
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const Vertex& v : file.parts[0].triangles) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
    EXPECT_GE(v.uv.x, 0.0f);
    EXPECT_LE(v.uv.x, 6.0f);
  }
  EXPECT_EQ(lo, glm::vec3(-1.0f));
  EXPECT_EQ(hi, glm::vec3(1.0f));
  const MeshFileMaterial& material = file.materials.at(size_t(file.parts[0].material));
  EXPECT_EQ(material.name, "Texture");
  EXPECT_EQ(fs::path(material.texturePath).filename(), "CesiumLogoFlat.png");
  EXPECT_EQ(material.wrap, WrapMode::Mirror); // its sampler's wrapS is MIRRORED_REPEAT
}

TEST(MeshFile, TransformOrderIsScaleRotateTranslate) {
  MeshTransform t;
  t.scale = {2.0f, 1.0f, 1.0f};
  t.rotateDeg = {0.0f, 90.0f, 0.0f};
  t.translate = {0.0f, 5.0f, 0.0f};
  glm::vec4 p = meshTransformMatrix(t) * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  // (1,0,0) scaled to (2,0,0), turned 90 degrees about y to (0,0,-2), moved up by 5.
  EXPECT_NEAR(p.x, 0.0f, 1e-6f);
  EXPECT_NEAR(p.y, 5.0f, 1e-6f);
  EXPECT_NEAR(p.z, -2.0f, 1e-6f);
}

TEST(MeshFile, ObjMaterialsFindTheirWindowsPathTextures) {
  REQUIRE_MODELS();
  Scene scene;
  std::string error;
  ASSERT_TRUE(parseScene(scene, fileMeshScene(model("OBJ/spider.obj")), "s.toml", error)) << error;
  // spider.mtl: map_Kd .\wal67ar_small.jpg etc.; four materials are used by its meshes.
  std::set<std::string> files;
  for (const TextureDesc& t : scene.textures) {
    EXPECT_EQ(t.kind, TextureKind::File);
    EXPECT_TRUE(fs::is_regular_file(t.path)) << t.path;
    EXPECT_TRUE(t.srgb);
    files.insert(fs::path(t.path).filename().string());
  }
  EXPECT_EQ(files, (std::set<std::string>{"wal67ar_small.jpg", "SpiderTex.jpg", "drkwood2.jpg", "engineflare1.jpg"}));
  EXPECT_EQ(scene.textures.size(), 4u);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].parts.size(), 19u);
  std::vector<Vertex> triangles;
  std::vector<DrawBatch> batches;
  buildDrawList(scene, triangles, batches);
  ASSERT_EQ(batches.size(), 4u); // one per texture
  uint32_t next = 0;
  for (const DrawBatch& b : batches) {
    EXPECT_EQ(b.firstVertex, next);
    EXPECT_GT(b.vertexCount, 0u);
    EXPECT_EQ(b.vertexCount % 3u, 0u);
    next += b.vertexCount;
  }
  EXPECT_EQ(next, triangles.size());
}

TEST(MeshFile, SceneTextureOverridesTheMaterials) {
  REQUIRE_MODELS();
  Scene scene;
  std::string error;
  std::string text = std::string(kCamera) + "[[texture]]\nname = \"c\"\nkind = \"checker\"\n" +
                     "[[mesh]]\nkind = \"file\"\ntexture = \"c\"\nuv_set = 0\nrepeat = 2\npath = \"" +
                     model("glTF2/BoxTextured-glTF/BoxTextured.gltf") + "\"\n";
  ASSERT_TRUE(parseScene(scene, text, "s.toml", error)) << error;
  ASSERT_EQ(scene.textures.size(), 1u); // the material's own texture is not loaded
  EXPECT_EQ(scene.meshes[0].parts.at(0).texture, 0);
  float maxU = 0.0f;
  for (const Vertex& v : scene.meshes[0].parts[0].triangles) maxU = std::max(maxU, v.uv.x);
  EXPECT_EQ(maxU, 12.0f); // the file's u reaches 6; repeat = 2
}

// A .glb holds its texture inside: the material keeps the image file's bytes, and the texture
// built from them is the one the .gltf variant reads from CesiumLogoFlat.png, texel for texel.
TEST(MeshFile, GlbEmbeddedTextureIsTheGltfVariantsImage) {
  REQUIRE_MODELS();
  Scene glb, gltf;
  std::string error;
  ASSERT_TRUE(parseScene(glb, fileMeshScene(model("glTF2/BoxTextured-glTF-Binary/BoxTextured.glb")), "s.toml", error)) << error;
  ASSERT_TRUE(parseScene(gltf, fileMeshScene(model("glTF2/BoxTextured-glTF/BoxTextured.gltf")), "s.toml", error)) << error;
  ASSERT_EQ(glb.textures.size(), 1u);
  EXPECT_FALSE(glb.textures[0].embedded.empty());
  EXPECT_EQ(glb.textures[0].embeddedFormat, "png");
  EXPECT_NE(glb.textures[0].path.find("BoxTextured.glb#*0"), std::string::npos) << glb.textures[0].path;
  TextureData fromGlb, fromGltf;
  ASSERT_TRUE(buildSceneTexture(fromGlb, glb.textures[0], error)) << error;
  ASSERT_TRUE(buildSceneTexture(fromGltf, gltf.textures[0], error)) << error;
  ASSERT_EQ(fromGlb.levels[0].width, 211);
  EXPECT_EQ(fromGlb.format, fromGltf.format);
  EXPECT_TRUE(fromGlb.levels[0].pixels == fromGltf.levels[0].pixels);
  // Bytes that are no image: an error naming the model's texture.
  glb.textures[0].embedded.assign(64, 0x7f);
  EXPECT_FALSE(buildSceneTexture(fromGlb, glb.textures[0], error));
  EXPECT_NE(error.find("BoxTextured.glb#*0"), std::string::npos) << error;
}

TEST(MeshFile, BadFilesAreErrorsAtThePathLine) {
  REQUIRE_MODELS();
  expectError(fileMeshScene("no/such.gltf"), "s.toml:7: [[mesh]] #1 path = \"no/such.gltf\"", "no such file");
  // A PNG is no model; box.obj has no texture coordinates; testpoints.obj has only points.
  expectError(fileMeshScene(model("glTF2/BoxTextured-glTF/CesiumLogoFlat.png")), "s.toml:7: ", "cannot read model file");
  expectError(fileMeshScene(model("OBJ/box.obj")), "s.toml:7: ", "has no uv set 0");
  expectError(fileMeshScene(model("glTF2/BoxTextured-glTF/BoxTextured.gltf"), "uv_set = 1\n"), "s.toml:7: ",
              "has no uv set 1");
  expectError(fileMeshScene(model("OBJ/testpoints.obj")), "s.toml:7: ", "no triangles");
  expectError(fileMeshScene(model("OBJ/spider.obj"), "uv_set = 8\n"), "s.toml:8: ", "uv_set = 8: must be in [0, 7]");
  expectError(fileMeshScene(model("OBJ/spider.obj"), "transform = { scale = 0 }\n"), "s.toml:8: ", "must be > 0");
  expectError(fileMeshScene(model("OBJ/spider.obj"), "transform = { turn = 1 }\n"), "s.toml:8: ", "turn: unknown key");
  expectError(fileMeshScene(model("OBJ/spider.obj"), "texture = \"wood\"\n"), "s.toml:8: ", "no texture of that name");
  expectError(fileMeshScene(model("OBJ/spider.obj"), "size = 3\n"), "s.toml:8: ", "size: unknown key");
}

// Model files written here: a texture that does not exist, a material without one.
TEST(MeshFile, MaterialTextureProblemsNameTheMaterial) {
  fs::path dir = testTempDir("texfilter-mesh-file");
  std::ofstream(dir / "tri.obj") << "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                    "usemtl Wood\nf 1/1 2/2 3/3\n";
  std::ofstream(dir / "tri.mtl") << "newmtl Wood\nKd 1 1 1\nmap_Kd textures\\missing.png\n";
  std::string scene = (dir / "s.toml").string();
  expectError(fileMeshScene("tri.obj"), scene + ":7: ", " \"Wood\": base-colour texture", scene);
  expectError(fileMeshScene("tri.obj"), scene + ":7: ", "\"textures\\missing.png\" not found", scene);
  std::ofstream(dir / "tri.mtl") << "newmtl Wood\nKd 1 1 1\n";
  expectError(fileMeshScene("tri.obj"), scene + ":7: ", "without a base-colour texture", scene);
  // The same file with a scene texture is fine; the Windows path resolves once the file exists.
  EXPECT_EQ(parseError(std::string(kCamera) + "[texture]\nkind = \"checker\"\n[[mesh]]\nkind = \"file\"\n"
                       "path = \"tri.obj\"\ntexture = \"default\"\n", scene), "");
  fs::create_directories(dir / "textures");
  std::ofstream(dir / "textures" / "missing.png") << "x";
  std::ofstream(dir / "tri.mtl") << "newmtl Wood\nmap_Kd textures\\missing.png\n";
  Scene parsed;
  std::string error;
  ASSERT_TRUE(parseScene(parsed, fileMeshScene("tri.obj"), scene, error)) << error;
  EXPECT_TRUE(fs::equivalent(parsed.textures.at(0).path, dir / "textures" / "missing.png"));
  fs::remove_all(dir);
}

TEST(SceneTextures, NamedTablesAndMeshReferences) {
  std::string text = std::string(kCamera) +
                     "[[texture]]\nname = \"a\"\nkind = \"checker\"\n[[texture]]\nname = \"b\"\nkind = \"zoneplate\"\n"
                     "[[mesh]]\nkind = \"plane\"\n[[mesh]]\nkind = \"quad\"\ntexture = \"b\"\n";
  Scene scene;
  std::string error;
  ASSERT_TRUE(parseScene(scene, text, "s.toml", error)) << error;
  ASSERT_EQ(scene.textures.size(), 2u);
  EXPECT_EQ(scene.meshes[0].texture, 0); // no texture key: the first
  EXPECT_EQ(scene.meshes[1].texture, 1);
  EXPECT_EQ(scene.texture.name, "a");
  std::vector<Vertex> triangles;
  std::vector<DrawBatch> batches;
  buildDrawList(scene, triangles, batches);
  ASSERT_EQ(batches.size(), 2u);
  EXPECT_EQ(batches[0].texture, 0);
  EXPECT_EQ(batches[1].texture, 1);
  EXPECT_EQ(batches[1].firstVertex, 6u);
  EXPECT_EQ(batches[1].vertexCount, 6u);

  std::string dup = std::string(kCamera) + "[[texture]]\nname = \"a\"\nkind = \"checker\"\n[[texture]]\nname = \"a\"\n"
                    "kind = \"checker\"\n[[mesh]]\nkind = \"plane\"\n";
  expectError(dup, "s.toml:9: ", "name = \"a\": used by an earlier [[texture]]");
  expectError(std::string(kCamera) + "[[texture]]\nkind = \"checker\"\n[[mesh]]\nkind = \"plane\"\n", "s.toml:5: ",
              "[[texture]] #1: missing required key name");
  expectError(std::string(kCamera) + "[[mesh]]\nkind = \"plane\"\n", "s.toml:5: ", "has no texture");
  expectError("texture = 3\n" + std::string(kCamera) + "[[mesh]]\nkind = \"plane\"\n", "s.toml:1: ", "expected a [texture] table");
  expectError(text + "[[mesh]]\nkind = \"plane\"\ntexture = \"c\"\n", "s.toml:18: ", "texture = \"c\": no texture of that name (the scene has \"a\", \"b\")");
}

// Scenes built in code (the tests' probes) set only Scene::texture: it is the one texture.
TEST(SceneTextures, CodeBuiltSceneUsesItsOneTexture) {
  Scene scene;
  scene.texture.kind = TextureKind::Zoneplate;
  MeshDesc quad;
  quad.kind = MeshKind::Quad;
  scene.meshes.push_back(quad);
  std::vector<TextureDesc> textures = sceneTextures(scene);
  ASSERT_EQ(textures.size(), 1u);
  EXPECT_EQ(textures[0].kind, TextureKind::Zoneplate);
  std::vector<Vertex> triangles;
  std::vector<DrawBatch> batches;
  buildDrawList(scene, triangles, batches);
  ASSERT_EQ(batches.size(), 1u);
  EXPECT_EQ(batches[0].vertexCount, 6u);
}

// scene_file_mesh.cpp — [[mesh]] kind = "file": path, transform, uv_set; the model file is loaded
// here (core/mesh_file.cpp) so that a bad file is an error at the line of its path.
#include "core/scene_file_mesh.h"

#include "core/mesh_file.h"

#include <filesystem>

using namespace toml_read;

namespace {

constexpr int kMaxUvSet = 7; // assimp keeps up to 8 uv sets (AI_MAX_NUMBER_OF_TEXTURECOORDS)

// A number (the same on every axis) or an array of 3 numbers, each > 0.
bool readScale(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec3& out) {
  if (node.is_array()) {
    if (!readVec3(ctx, node, what, out)) return false;
  } else {
    float s = 0.0f;
    if (!readFloat(ctx, node, what, s)) return false;
    out = glm::vec3(s);
  }
  if (!(out.x > 0.0f && out.y > 0.0f && out.z > 0.0f))
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be > 0");
  return true;
}

bool readTransform(ParseContext& ctx, const toml::node& node, const std::string& name, MeshTransform& out) {
  const toml::table* t = node.as_table();
  std::string what = name + " transform";
  if (!t) return fail(ctx, lineOf(node, 1), what + ": expected a table { translate, rotate_deg, scale }, got " + typeName(node));
  if (!checkKeys(ctx, *t, what, {"translate", "rotate_deg", "scale"})) return false;
  if (auto n = t->get("translate"); n && !readVec3(ctx, *n, what + " translate", out.translate)) return false;
  if (auto n = t->get("rotate_deg"); n && !readVec3(ctx, *n, what + " rotate_deg", out.rotateDeg)) return false;
  if (auto n = t->get("scale"); n && !readScale(ctx, *n, what + " scale", out.scale)) return false;
  return true;
}

// The index of the material's texture (path, wrap) in scene.textures, added when new.
int materialTexture(Scene& scene, const MeshFileMaterial& material, const std::string& label) {
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const TextureDesc& t = scene.textures[i];
    if (t.name.empty() && t.path == material.texturePath && t.wrap == material.wrap) return int(i);
  }
  TextureDesc tex;
  tex.label = label;
  tex.kind = TextureKind::File;
  tex.path = material.texturePath;
  tex.embedded = material.embedded;
  tex.embeddedFormat = material.embeddedFormat;
  tex.srgb = true; // base colour is sRGB-encoded (glTF 2.0 spec, "Metallic-Roughness Material")
  tex.srgbFromFile = false;
  tex.wrap = material.wrap;
  scene.textures.push_back(tex);
  return int(scene.textures.size()) - 1;
}

} // namespace

bool parseFileMesh(ParseContext& ctx, const toml::table& t, const std::string& name, int textureOverride,
                   MeshDesc& mesh, Scene& scene) {
  int tableLine = lineOf(t, 1);
  const toml::node* pathNode = t.get("path");
  if (!pathNode) return fail(ctx, tableLine, name + ": missing required key path (kind \"file\": a model file)");
  std::string relative;
  if (!readString(ctx, *pathNode, name + " path", relative)) return false;
  if (relative.empty()) return fail(ctx, lineOf(*pathNode, tableLine), name + " path = \"\": must not be empty");
  // Relative to the scene file's folder, as texture paths.
  std::error_code ec;
  std::filesystem::path resolved = std::filesystem::path(ctx.source).parent_path() / relative;
  mesh.path = std::filesystem::absolute(resolved, ec).lexically_normal().string();
  if (auto n = t.get("transform"); n && !readTransform(ctx, *n, name, mesh.transform)) return false;
  if (auto n = t.get("uv_set"); n && !readInt(ctx, *n, name + " uv_set", 0, kMaxUvSet, mesh.uvSet)) return false;

  MeshFile file;
  std::string error;
  if (!loadMeshFile(file, mesh.path, mesh.uvSet, meshTransformMatrix(mesh.transform), error))
    return fail(ctx, lineOf(*pathNode, tableLine), keyValue(name + " path", *pathNode) + ": " + error);
  std::string fileName = std::filesystem::path(mesh.path).filename().string();
  for (MeshFilePart& part : file.parts) {
    const MeshFileMaterial& material = file.materials[size_t(part.material)];
    MeshPart out;
    out.name = part.name;
    if (textureOverride >= 0) {
      out.texture = textureOverride;
    } else if (material.texturePath.empty()) {
      return fail(ctx, lineOf(*pathNode, tableLine),
                  keyValue(name + " path", *pathNode) + ": " + part.name + " has material \"" + material.name +
                      "\" without a base-colour texture; give the mesh a texture = \"name\" of a [[texture]] table");
    } else {
      std::string label = fileName + " material \"" + material.name + "\"";
      out.texture = materialTexture(scene, material, label);
    }
    out.triangles = std::move(part.triangles);
    for (Vertex& v : out.triangles) v.uv *= mesh.repeat;
    mesh.parts.push_back(std::move(out));
  }
  return true;
}

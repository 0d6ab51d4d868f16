// mesh_file.cpp — model files through the Open Asset Import Library (assimp): triangulated meshes
// with one uv set, node transforms applied, and each used material's base-colour texture path.
#include "core/mesh_file.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

glm::mat4 meshTransformMatrix(const MeshTransform& t) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), t.translate);
  m = glm::rotate(m, glm::radians(t.rotateDeg.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(t.rotateDeg.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(t.rotateDeg.x), glm::vec3(1, 0, 0));
  return glm::scale(m, t.scale);
}

namespace {

// assimp's matrices are row-major (a1..a4 is the first row); glm's are column-major.
glm::mat4 toGlm(const aiMatrix4x4& a) {
  return glm::mat4(a.a1, a.b1, a.c1, a.d1, a.a2, a.b2, a.c2, a.d2, a.a3, a.b3, a.c3, a.d3, a.a4, a.b4, a.c4, a.d4);
}

// "mesh 3 \"Cube\"": the position in the file (from 1) and the name, if any.
std::string meshLabel(const aiMesh& mesh, unsigned index) {
  std::string name = mesh.mName.length ? std::string(" \"") + mesh.mName.C_Str() + "\"" : "";
  return "mesh " + std::to_string(index + 1) + name;
}

std::string materialLabel(const std::string& name, int index) {
  return "material " + std::to_string(index + 1) + (name.empty() ? std::string() : " \"" + name + "\"");
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The triangles of one mesh under `toWorld`, uv set `uvSet`.
bool appendMesh(MeshFilePart& part, const aiMesh& mesh, unsigned index, int uvSet, const glm::mat4& toWorld,
                std::string& error) {
  if (!mesh.HasTextureCoords(unsigned(uvSet))) {
    error = meshLabel(mesh, index) + " has no uv set " + std::to_string(uvSet) +
            " (texture coordinates are needed to texture it; uv_set chooses the set)";
    return false;
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue; // points and lines
    for (unsigned k = 0; k < 3; ++k) {
      unsigned i = face.mIndices[k];
      const aiVector3D& p = mesh.mVertices[i];
      const aiVector3D& t = mesh.mTextureCoords[uvSet][i];
      Vertex v = {};
      v.position = glm::vec3(toWorld * glm::vec4(p.x, p.y, p.z, 1.0f));
      v.uv = glm::vec2(t.x, t.y);
      if (!finite(v.position) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) {
        error = meshLabel(mesh, index) + ": vertex " + std::to_string(i) + " has a non-finite position or uv";
        return false;
      }
      part.triangles.push_back(v);
    }
  }
  return true;
}

// Node hierarchy walk: every mesh instance under its accumulated transform, in file order.
bool appendNode(MeshFile& out, const aiScene& scene, const aiNode& node, const glm::mat4& parent, int uvSet,
                std::string& error) {
  glm::mat4 toWorld = parent * toGlm(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    unsigned index = node.mMeshes[k];
    const aiMesh& mesh = *scene.mMeshes[index];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    MeshFilePart part;
    part.name = meshLabel(mesh, index);
    part.material = int(mesh.mMaterialIndex);
    if (!appendMesh(part, mesh, index, uvSet, toWorld, error)) return false;
    if (!part.triangles.empty()) out.parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (!appendNode(out, scene, *node.mChildren[c], toWorld, uvSet, error)) return false;
  return true;
}

WrapMode wrapOf(const aiMaterial& material, aiTextureType type) {
  int mode = aiTextureMapMode_Wrap;
  material.Get(AI_MATKEY_MAPPINGMODE_U(type, 0), mode);
  if (mode == aiTextureMapMode_Clamp || mode == aiTextureMapMode_Decal) return WrapMode::Clamp;
  if (mode == aiTextureMapMode_Mirror) return WrapMode::Mirror;
  return WrapMode::Repeat;
}

// An embedded texture: an image file's bytes (mHeight 0: mWidth bytes, as PNG or JPEG are stored
// in a .glb) are kept for OpenImageIO to decode; raw texels (mHeight > 0) are refused.
bool keepEmbedded(MeshFileMaterial& out, const aiTexture& texture, const std::string& name, const std::string& label,
                  std::string& error) {
  if (texture.mHeight != 0 || texture.mWidth == 0) {
    error = label + ": its base-colour texture is embedded as raw texels, which texfilter does not read; "
            "use a variant with image files";
    return false;
  }
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(texture.pcData);
  out.embedded.assign(bytes, bytes + texture.mWidth);
  out.embeddedFormat = texture.achFormatHint;
  out.texturePath = name;
  return true;
}

// The base-colour texture of a material: its path resolved to an existing file, the bytes of an
// embedded one, or "" for none.
bool resolveTexture(MeshFileMaterial& out, const aiScene& scene, const aiMaterial& material, int index,
                    const fs::path& folder, const std::string& modelPath, std::string& error) {
  aiString raw;
  aiTextureType type = aiTextureType_BASE_COLOR;
  if (material.GetTexture(type, 0, &raw) != AI_SUCCESS) {
    type = aiTextureType_DIFFUSE;
    if (material.GetTexture(type, 0, &raw) != AI_SUCCESS) return true; // no texture
  }
  std::string label = materialLabel(out.name, index);
  std::string text = raw.C_Str();
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(raw.C_Str()))
    return keepEmbedded(out, *embedded, modelPath + "#" + text, label, error);
  if (!text.empty() && text[0] == '*') {
    error = label + ": its base-colour texture \"" + text + "\" names an embedded image the file does not hold";
    return false;
  }
  std::replace(text.begin(), text.end(), '\\', '/'); // Windows separators, as in many .mtl files
  fs::path asWritten = folder / fs::path(text);
  fs::path besideModel = folder / fs::path(text).filename();
  std::error_code ec;
  for (const fs::path& candidate : {asWritten, besideModel}) {
    if (fs::is_regular_file(candidate, ec)) {
      out.texturePath = fs::absolute(candidate, ec).lexically_normal().string();
      out.wrap = wrapOf(material, type);
      return true;
    }
  }
  error = label + ": base-colour texture \"" + raw.C_Str() + "\" not found (looked for " + asWritten.string() +
          (besideModel != asWritten ? " and " + besideModel.string() : "") + ")";
  return false;
}

} // namespace

bool loadMeshFile(MeshFile& out, const std::string& path, int uvSet, const glm::mat4& model, std::string& error) {
  out = MeshFile();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    error = "cannot read model file " + path + (fs::exists(path, ec) ? " (not a regular file)" : " (no such file)");
    return false;
  }
  Assimp::Importer importer;
  // SortByPType splits meshes of mixed primitives; appendNode skips points and lines (not
  // surfaces), so a file of only those has no triangles.
  unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_FlipUVs | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    error = "cannot read model file " + path + ": " + importer.GetErrorString();
    return false;
  }
  if (!appendNode(out, *scene, *scene->mRootNode, model, uvSet, error)) {
    error = path + ": " + error;
    return false;
  }
  if (out.parts.empty()) {
    error = path + ": the file has no triangles (no mesh, or only points and lines)";
    return false;
  }
  std::set<int> used;
  for (const MeshFilePart& part : out.parts) used.insert(part.material);
  fs::path folder = fs::path(path).parent_path();
  out.materials.resize(scene->mNumMaterials);
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    out.materials[m].name = scene->mMaterials[m]->GetName().C_Str();
    if (used.count(int(m)) && !resolveTexture(out.materials[m], *scene, *scene->mMaterials[m], int(m), folder, path, error)) {
      error = path + ": " + error;
      return false;
    }
  }
  return true;
}

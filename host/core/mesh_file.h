// mesh_file.h — triangle meshes from model files (glTF 2.0, OBJ + .mtl and whatever else the Open
// Asset Import Library reads): positions, one uv set and each material's base-colour texture.
#pragma once

#include "core/scene.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

/// One material of a model file: its name and its base-colour texture (glTF baseColorTexture,
/// OBJ map_Kd), resolved to an existing file.
struct MeshFileMaterial {
  std::string name;        // as the file names it ("" when unnamed)
  std::string texturePath; // absolute; "" when the material has no base-colour texture; embedded: "model.glb#*0"
  std::vector<unsigned char> embedded; // the image file's bytes when the texture is embedded (.glb, data URI)
  std::string embeddedFormat;          // their format (assimp's achFormatHint: "png", "jpg")
  WrapMode wrap = WrapMode::Repeat; // the texture's u mapping mode (glTF sampler wrapS)
};

/// The triangles of one mesh of the file, drawn with one material.
struct MeshFilePart {
  std::string name;               // the mesh's name in the file, for messages
  int material = 0;               // index into MeshFile::materials
  std::vector<Vertex> triangles;  // 3 vertices per triangle, transformed, uv from the chosen set
};

struct MeshFile {
  std::vector<MeshFilePart> parts;        // only meshes with triangles
  std::vector<MeshFileMaterial> materials; // every material of the file (parts index it)
};

/// The model matrix of a [[mesh]] transform: T * Rz * Ry * Rx * S (scale first, then the
/// rotations about x, y, z in that order, then the translation).
glm::mat4 meshTransformMatrix(const MeshTransform& transform);

/// Loads every triangle mesh of a model file (the node hierarchy's transforms applied, then
/// `model`), with uv set `uvSet` (v flipped to the top-left origin of the texture rows) and the
/// base-colour texture of each material a part uses. A texture path is taken relative to the
/// model file's folder with Windows '\' separators read as '/'; when that file does not exist, the
/// file of the same name next to the model (paths written on another machine). Returns false with
/// a message naming the file and the mesh or material when the file cannot be read or is not a
/// model, has no triangles, a mesh lacks that uv set, a position or uv is not finite, a texture
/// does not exist or is embedded uncompressed. An embedded image file (.glb, data URI: PNG, JPEG)
/// is kept as its bytes.
bool loadMeshFile(MeshFile& out, const std::string& path, int uvSet, const glm::mat4& model, std::string& error);

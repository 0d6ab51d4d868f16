// scene_file_mesh.h — the [[mesh]] kind = "file" table of a scene (core/scene.cpp reads the rest):
// its keys, its model file (core/mesh_file.h) and the textures of the file's materials.
#pragma once

#include "core/scene.h"
#include "core/toml_read.h"

/// The keys a file mesh table may have.
#define TF_FILE_MESH_KEYS {"kind", "path", "transform", "uv_set", "texture", "repeat"}

/// Reads a file mesh's keys (path, transform, uv_set; repeat is read by the caller into
/// mesh.repeat), loads the model file and gives each part its texture: `textureOverride` (an index
/// into scene.textures, from texture = "name") or else its material's base-colour texture, added to
/// scene.textures once per distinct file and wrap. Errors are "scene:line: [[mesh]] #n ...".
bool parseFileMesh(toml_read::ParseContext& ctx, const toml::table& t, const std::string& name, int textureOverride,
                   MeshDesc& mesh, Scene& scene);

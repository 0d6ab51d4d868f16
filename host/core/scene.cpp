// scene.cpp — scene files (TOML via toml++): the schema of each table, read with file:line errors
// (core/toml_read.h); the triangles and the camera matrix are core/geometry.cpp's.
#include "core/scene.h"

#include "core/files.h"
#include "core/camera_path.h"
#include "core/scene_file_mesh.h"
#include "core/toml_read.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

using namespace toml_read;

namespace {

constexpr int kMinSegments = 3;
constexpr int kMaxSegments = 4096;

bool parseOutput(ParseContext& ctx, const toml::table& t, Scene& scene) {
  if (!checkKeys(ctx, t, "[output]", {"width", "height"}))
    return false;
  if (auto n = t.get("width"); n && !readInt(ctx, *n, "[output] width", 1, kMaxOutputSize, scene.width))
    return false;
  if (auto n = t.get("height"); n && !readInt(ctx, *n, "[output] height", 1, kMaxOutputSize, scene.height))
    return false;
  return true;
}

// "reaches 7.07e+06 from the origin: ..." for positions beyond kMaxCoordinate.
std::string tooFarMessage(double distance) {
  char text[200];
  std::snprintf(text, sizeof text,
                "reaches %.3g from the origin; positions must lie within %.0f (2^20), where float still "
                "resolves them finely enough for the rasteriser's clipping",
                distance, double(kMaxCoordinate));
  return text;
}

bool parseCamera(ParseContext& ctx, const toml::table& t, CameraDesc& cam, float aspect) {
  if (!checkKeys(ctx, t, "[camera]",
                 {"eye", "target", "up", "projection", "fov_y_deg", "ortho_height", "near", "far"}))
    return false;
  int tableLine = lineOf(t, 1);
  const toml::node* eye = t.get("eye");
  const toml::node* target = t.get("target");
  if (!eye)
    return fail(ctx, tableLine, "[camera]: missing required key eye (an array of 3 numbers)");
  if (!target)
    return fail(ctx, tableLine, "[camera]: missing required key target (an array of 3 numbers)");
  if (!readVec3(ctx, *eye, "[camera] eye", cam.eye) || !readVec3(ctx, *target, "[camera] target", cam.target))
    return false;
  if (cam.eye == cam.target)
    return fail(ctx, lineOf(*target, tableLine), keyValue("[camera] target", *target) + ": must differ from eye");
  if (glm::length(cam.eye) > kMaxCoordinate)
    return fail(ctx, lineOf(*eye, tableLine), keyValue("[camera] eye", *eye) + ": " + tooFarMessage(glm::length(cam.eye)));

  const toml::node* up = t.get("up");
  if (up && !readVec3(ctx, *up, "[camera] up", cam.up))
    return false;
  if (auto n = t.get("projection")) {
    int index = 0;
    if (!readEnum(ctx, *n, "[camera] projection", {"perspective", "orthographic"}, index))
      return false;
    cam.projection = index == 0 ? Projection::Perspective : Projection::Orthographic;
  }
  if (auto n = t.get("fov_y_deg")) {
    if (!readFloat(ctx, *n, "[camera] fov_y_deg", cam.fovYDeg))
      return false;
    if (!(cam.fovYDeg > 0.0f && cam.fovYDeg < 180.0f))
      return fail(ctx, lineOf(*n, tableLine), keyValue("[camera] fov_y_deg", *n) + ": must be in (0, 180)");
  }
  if (auto n = t.get("ortho_height");
      n && (!readFloat(ctx, *n, "[camera] ortho_height", cam.orthoHeight) ||
            !requirePositive(ctx, *n, "[camera] ortho_height", cam.orthoHeight)))
    return false;
  const toml::node* nearNode = t.get("near");
  const toml::node* farNode = t.get("far");
  if (nearNode && (!readFloat(ctx, *nearNode, "[camera] near", cam.nearPlane) ||
                   !requirePositive(ctx, *nearNode, "[camera] near", cam.nearPlane)))
    return false;
  if (farNode && !readFloat(ctx, *farNode, "[camera] far", cam.farPlane))
    return false;
  if (!(cam.farPlane > cam.nearPlane)) {
    const toml::node* at = farNode ? farNode : nearNode;
    return fail(ctx, lineOf(*at, tableLine), keyValue(farNode ? "[camera] far" : "[camera] near", *at) +
                                                 ": must satisfy 0 < near < far");
  }
  // What the renderer computes from these, in float: a direction, a roll, a projection.
  const char* key = "";
  std::string problem = cameraProblem(cam, aspect, key);
  if (!problem.empty()) {
    const toml::node* n = t.get(key);
    std::string what = std::string("[camera] ") + key;
    return fail(ctx, n ? lineOf(*n, tableLine) : tableLine, (n ? keyValue(what, *n) : what) + ": " + problem);
  }
  return true;
}

// One [texture] table, or one of the [[texture]] tables (`table` names it in messages; named: the
// name key is required).
bool parseTexture(ParseContext& ctx, const toml::table& t, const std::string& table, bool named, TextureDesc& tex) {
  if (!checkKeys(ctx, t, table, {"name", "kind", "size", "squares", "path", "srgb", "wrap"}))
    return false;
  int tableLine = lineOf(t, 1);
  tex.name = "default";
  tex.label = table;
  if (const toml::node* n = t.get("name")) {
    if (!readString(ctx, *n, table + " name", tex.name))
      return false;
    if (tex.name.empty())
      return fail(ctx, lineOf(*n, tableLine), table + " name = \"\": must not be empty");
    tex.label = table + " \"" + tex.name + "\"";
  } else if (named) {
    return fail(ctx, tableLine, table + ": missing required key name (a string meshes refer to with texture = \"...\")");
  }
  const toml::node* kindNode = t.get("kind");
  if (!kindNode)
    return fail(ctx, tableLine,
                table + ": missing required key kind (\"checker\" | \"zoneplate\" | \"miplevels\" | \"file\")");
  int kind = 0;
  if (!readEnum(ctx, *kindNode, table + " kind", {"checker", "zoneplate", "miplevels", "file"}, kind))
    return false;
  tex.kind = TextureKind(kind);

  // Keys that only one kind uses are errors elsewhere, as for meshes.
  auto onlyFor = [&](const char* key, bool allowed, const char* kinds) {
    const toml::node* n = t.get(key);
    if (!n || allowed)
      return true;
    return fail(ctx, lineOf(*n, tableLine), keyValue(table + " " + key, *n) +
                                                ": only valid for kind " + kinds + ", not " +
                                                showValue(*kindNode));
  };
  bool isFile = tex.kind == TextureKind::File;
  if (!onlyFor("size", !isFile, "\"checker\" | \"zoneplate\" | \"miplevels\"") ||
      !onlyFor("squares", tex.kind == TextureKind::Checker, "\"checker\"") ||
      !onlyFor("path", isFile, "\"file\""))
    return false;

  if (auto n = t.get("size"); n && !readInt(ctx, *n, table + " size", 1, kMaxTextureSize, tex.size))
    return false;
  if (auto n = t.get("squares")) {
    if (!readInt(ctx, *n, table + " squares", 1, kMaxTextureSize, tex.squares))
      return false;
    if (tex.squares > tex.size)
      return fail(ctx, lineOf(*n, tableLine), keyValue(table + " squares", *n) + ": must be <= size (" +
                                                  std::to_string(tex.size) + ")");
  }
  if (auto n = t.get("srgb")) {
    if (!readBool(ctx, *n, table + " srgb", tex.srgb))
      return false;
    tex.srgbFromFile = false;
  }
  if (auto n = t.get("wrap")) {
    int wrap = 0;
    if (!readEnum(ctx, *n, table + " wrap", {"repeat", "clamp", "mirror"}, wrap))
      return false;
    tex.wrap = WrapMode(wrap);
  }
  if (isFile) {
    const toml::node* n = t.get("path");
    if (!n)
      return fail(ctx, tableLine, table + ": missing required key path (kind \"file\")");
    std::string relative;
    if (!readString(ctx, *n, table + " path", relative))
      return false;
    // Relative paths are taken from the scene file's folder, not the working directory.
    std::filesystem::path resolved = std::filesystem::path(ctx.source).parent_path() / relative;
    std::error_code ec;
    resolved = std::filesystem::absolute(resolved, ec).lexically_normal();
    std::string problem;
    if (relative.empty())
      problem = "an empty path";
    else
      checkInputFile(resolved.string(), "texture file", problem); // a FIFO is refused, not opened
    if (!problem.empty())
      return fail(ctx, lineOf(*n, tableLine), keyValue(table + " path", *n) + ": " + problem);
    tex.path = resolved.string();
  }
  return true;
}

// [texture] (one table) or [[texture]] (named tables, each with a unique name), or neither when
// every mesh is a file mesh with its materials' textures.
bool parseTextures(ParseContext& ctx, const toml::table& doc, Scene& scene) {
  const toml::node* node = doc.get("texture");
  if (!node)
    return true;
  if (const toml::table* table = node->as_table()) {
    scene.textures.emplace_back();
    return parseTexture(ctx, *table, "[texture]", false, scene.textures.back());
  }
  const toml::array* array = node->as_array();
  if (!array || array->empty() || !array->is_array_of_tables())
    return fail(ctx, lineOf(*node, 1), std::string("texture: expected a [texture] table or [[texture]] tables, got ") +
                                           typeName(*node));
  for (size_t i = 0; i < array->size(); ++i) {
    const toml::table& table = *(*array)[i].as_table();
    TextureDesc tex;
    if (!parseTexture(ctx, table, "[[texture]] #" + std::to_string(i + 1), true, tex))
      return false;
    for (const TextureDesc& other : scene.textures)
      if (other.name == tex.name)
        return fail(ctx, lineOf(*table.get("name"), lineOf(table, 1)),
                    "[[texture]] #" + std::to_string(i + 1) + " name = \"" + tex.name + "\": used by an earlier [[texture]]");
    scene.textures.push_back(tex);
  }
  return true;
}

bool parseRender(ParseContext& ctx, const toml::table& t, Scene& scene) {
  if (!checkKeys(ctx, t, "[render]", {"affine_uv"}))
    return false;
  if (auto n = t.get("affine_uv"); n && !readBool(ctx, *n, "[render] affine_uv", scene.affineUv))
    return false;
  return true;
}

bool readRepeat(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec2& out) {
  if (node.is_array()) {
    if (!readVec2(ctx, node, what, out))
      return false;
  } else {
    float r = 0.0f;
    if (!readFloat(ctx, node, what, r))
      return false;
    out = {r, r};
  }
  if (!(out.x > 0.0f && out.y > 0.0f))
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be > 0");
  return true;
}

// texture = "name": the index of that named texture in scene.textures.
bool readTextureName(ParseContext& ctx, const toml::node& node, const std::string& what, const Scene& scene, int& out) {
  std::string wanted;
  if (!readString(ctx, node, what, wanted))
    return false;
  for (size_t i = 0; i < scene.textures.size(); ++i)
    if (!scene.textures[i].name.empty() && scene.textures[i].name == wanted) {
      out = int(i);
      return true;
    }
  std::string names;
  for (const TextureDesc& t : scene.textures)
    if (!t.name.empty()) names += (names.empty() ? "\"" : ", \"") + t.name + "\"";
  return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": no texture of that name (the scene has " +
                                        (names.empty() ? std::string("none") : names) + ")");
}

// The keys of a plane, quad or cylinder (checkKeys has refused the others' keys), and the check
// that its geometry stays within what float holds for the rasteriser.
bool parsePrimitiveKeys(ParseContext& ctx, const toml::table& table, const std::string& name, const std::string& prefix,
                        int tableLine, MeshDesc& mesh) {
  const toml::table* t = &table;
  auto key = [&](const char* k) { return name + " " + k; };

  if (auto n = t->get("size");
      n && (!readFloat(ctx, *n, key("size"), mesh.size) || !requirePositive(ctx, *n, key("size"), mesh.size)))
    return false;
  if (auto n = t->get("rotate_deg")) {
    if (!readFloat(ctx, *n, key("rotate_deg"), mesh.rotateDeg))
      return false;
    if (!(std::fabs(mesh.rotateDeg) <= 360.0f))
      return fail(ctx, lineOf(*n, tableLine), keyValue(key("rotate_deg"), *n) + ": must be in [-360, 360]");
  }
  if (auto n = t->get("center"); n && !readVec3(ctx, *n, key("center"), mesh.center))
    return false;
  if (auto n = t->get("extent")) {
    if (!readVec2(ctx, *n, key("extent"), mesh.extent))
      return false;
    if (!(mesh.extent.x > 0.0f && mesh.extent.y > 0.0f))
      return fail(ctx, lineOf(*n, tableLine), keyValue(key("extent"), *n) + ": must be > 0");
  }
  const toml::node* axisU = t->get("axis_u");
  const toml::node* axisV = t->get("axis_v");
  if (axisU && !readVec3(ctx, *axisU, key("axis_u"), mesh.axisU))
    return false;
  if (axisV && !readVec3(ctx, *axisV, key("axis_v"), mesh.axisV))
    return false;
  if (mesh.kind == MeshKind::Quad) {
    float lu = glm::length(mesh.axisU), lv = glm::length(mesh.axisV);
    if (!(lu > 0.0f && lv > 0.0f) ||
        glm::length(glm::cross(mesh.axisU / lu, mesh.axisV / lv)) < 1e-4f) {
      const toml::node* at = axisV ? axisV : axisU;
      return fail(ctx, at ? lineOf(*at, tableLine) : tableLine,
                  name + " axis_u, axis_v: must be non-zero and not parallel");
    }
  }
  if (auto n = t->get("radius"); n && (!readFloat(ctx, *n, key("radius"), mesh.radius) ||
                                       !requirePositive(ctx, *n, key("radius"), mesh.radius)))
    return false;
  if (auto n = t->get("length"); n && (!readFloat(ctx, *n, key("length"), mesh.length) ||
                                       !requirePositive(ctx, *n, key("length"), mesh.length)))
    return false;
  if (auto n = t->get("start"); n && !readFloat(ctx, *n, key("start"), mesh.start))
    return false;
  if (auto n = t->get("segments"); n && !readInt(ctx, *n, key("segments"), kMinSegments, kMaxSegments, mesh.segments))
    return false;
  // Geometry that float can hold for the rasteriser (measured on lavapipe: a plane of size 2e6
  // seen with far = 1000 draws over the sky, one of 3e6 draws nothing).
  std::vector<Vertex> triangles;
  appendMeshTriangles(triangles, mesh);
  double reach = 0.0;
  for (const Vertex& v : triangles) reach = std::max(reach, double(glm::length(glm::dvec3(v.position))));
  if (!(reach <= double(kMaxCoordinate)))
    return fail(ctx, tableLine, prefix + ": " + tooFarMessage(reach));
  return true;
}

bool parseMesh(ParseContext& ctx, const toml::node& node, int index, MeshDesc& mesh, Scene& scene) {
  std::string name = "[[mesh]] #" + std::to_string(index + 1);
  const toml::table* t = node.as_table();
  if (!t)
    return fail(ctx, lineOf(node, 1), name + ": expected a table, got " + typeName(node));
  int tableLine = lineOf(*t, 1);
  const toml::node* kindNode = t->get("kind");
  if (!kindNode)
    return fail(ctx, tableLine, name + ": missing required key kind (\"plane\" | \"quad\" | \"cylinder\" | \"file\")");
  int kind = 0;
  if (!readEnum(ctx, *kindNode, name + " kind", {"plane", "quad", "cylinder", "file"}, kind))
    return false;
  mesh.kind = MeshKind(kind);
  std::string prefix = name + " (" + showValue(*kindNode) + ")";
  bool keysOk =
      mesh.kind == MeshKind::Plane ? checkKeys(ctx, *t, prefix, {"kind", "size", "repeat", "rotate_deg", "texture"})
      : mesh.kind == MeshKind::Quad
          ? checkKeys(ctx, *t, prefix, {"kind", "repeat", "center", "extent", "axis_u", "axis_v", "texture"})
      : mesh.kind == MeshKind::Cylinder
          ? checkKeys(ctx, *t, prefix, {"kind", "repeat", "radius", "length", "start", "segments", "texture"})
          : checkKeys(ctx, *t, prefix, TF_FILE_MESH_KEYS);
  if (!keysOk)
    return false;
  // The mesh's texture: texture = "name", else (primitives) the scene's first texture; a file
  // mesh without it draws each material with the material's own texture.
  int texture = -1;
  if (auto n = t->get("texture"); n && !readTextureName(ctx, *n, name + " texture", scene, texture))
    return false;
  if (auto n = t->get("repeat"); n && !readRepeat(ctx, *n, name + " repeat", mesh.repeat))
    return false;
  if (mesh.kind == MeshKind::File)
    return parseFileMesh(ctx, *t, name, texture, mesh, scene);
  if (texture < 0 && scene.textures.empty())
    return fail(ctx, tableLine, prefix + ": has no texture: add a [texture] table (or [[texture]] tables and "
                                         "texture = \"name\")");
  mesh.texture = std::max(texture, 0);
  return parsePrimitiveKeys(ctx, *t, name, prefix, tableLine, mesh);
}

bool parseDocument(ParseContext& ctx, const toml::table& doc, Scene& scene) {
  if (!checkKeys(ctx, doc, "", {"name", "description", "output", "camera", "texture", "render", "mesh", "path"}))
    return false;
  const toml::node* name = doc.get("name");
  if (!name)
    return fail(ctx, 1, "missing required key name (a string)");
  if (!readString(ctx, *name, "name", scene.name))
    return false;
  if (scene.name.empty())
    return fail(ctx, lineOf(*name, 1), "name = \"\": must not be empty");
  if (auto n = doc.get("description"); n && !readString(ctx, *n, "description", scene.description))
    return false;

  const toml::table *output, *camera, *render, *path;
  if (!getTable(ctx, doc, "output", output) || !getTable(ctx, doc, "camera", camera) ||
      !getTable(ctx, doc, "render", render) || !getTable(ctx, doc, "path", path))
    return false;
  if (output && !parseOutput(ctx, *output, scene))
    return false;
  if (!camera)
    return fail(ctx, 1, "missing required table [camera]");
  if (!parseCamera(ctx, *camera, scene.camera, float(scene.width) / float(scene.height)))
    return false;
  if (path && !parsePath(ctx, *path, scene))
    return false;
  if (!parseTextures(ctx, doc, scene))
    return false;
  if (render && !parseRender(ctx, *render, scene))
    return false;

  const toml::node* meshes = doc.get("mesh");
  if (!meshes)
    return fail(ctx, 1, "missing required table [[mesh]] (at least one mesh)");
  const toml::array* array = meshes->as_array();
  if (!array || array->empty())
    return fail(ctx, lineOf(*meshes, 1), std::string("mesh: expected one or more [[mesh]] tables, got ") + typeName(*meshes));
  for (size_t i = 0; i < array->size(); ++i) {
    MeshDesc mesh;
    if (!parseMesh(ctx, (*array)[i], int(i), mesh, scene))
      return false;
    scene.meshes.push_back(std::move(mesh));
  }
  scene.texture = scene.textures.at(0); // every mesh has one (parseMesh), so there is a first
  return true;
}

} // namespace

bool parseScene(Scene& scene, const std::string& text, const std::string& sourceName, std::string& error) {
  ParseContext ctx = {sourceName, error};
  Scene parsed;
  parsed.path = sourceName;
  try {
    toml::table doc = toml::parse(text, std::string_view(sourceName));
    if (!parseDocument(ctx, doc, parsed))
      return false;
  } catch (const toml::parse_error& e) {
    return fail(ctx, int(e.source().begin.line), "TOML syntax error: " + std::string(e.description()));
  } catch (const std::exception& e) {
    return fail(ctx, 1, std::string("cannot parse scene: ") + e.what());
  }
  scene = std::move(parsed);
  return true;
}

bool loadScene(Scene& scene, const std::string& path, std::string& error) {
  std::string text; // bounded: /dev/zero or a FIFO is refused, a huge file is not read in full
  if (!readFileBounded(path, "scene file", kMaxSceneBytes, text, error)) return false;
  return parseScene(scene, text, path, error);
}

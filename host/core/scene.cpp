// scene.cpp — scene files (TOML via toml++): parsing with file:line errors, mesh triangles, camera.
#include "core/scene.h"

#include <toml++/toml.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace {

constexpr float kPi = 3.14159265358979323846f;
constexpr int kMaxOutputSize = 16384;
constexpr int kMaxTextureSize = 8192;
constexpr int kMinSegments = 3;
constexpr int kMaxSegments = 4096;
constexpr size_t kMaxShownValue = 40; // longer values are cut in messages

// Where errors go: every message is "source:line: text".
struct ParseContext {
  const std::string& source;
  std::string& error;
};

bool fail(ParseContext& ctx, int line, const std::string& message) {
  ctx.error = ctx.source + ":" + std::to_string(line < 1 ? 1 : line) + ": " + message;
  return false;
}

int lineOf(const toml::node& node, int fallback) {
  int line = int(node.source().begin.line);
  return line > 0 ? line : fallback;
}

const char* typeName(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::string: return "a string";
  case toml::node_type::integer: return "an integer";
  case toml::node_type::floating_point: return "a float";
  case toml::node_type::boolean: return "a boolean";
  case toml::node_type::array: return "an array";
  case toml::node_type::table: return "a table";
  default: return "a date/time";
  }
}

// A string in double quotes, as the scene files write it (toml++ would print a 'literal' string).
std::string quoteString(const std::string& value) {
  std::string text = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\')
      text += '\\';
    text += (unsigned char)c < 0x20 ? '?' : c; // control characters would break the one-line message
  }
  return text + "\"";
}

// The value as TOML text, cut to a readable length.
std::string showValue(const toml::node& node) {
  std::string text;
  if (auto s = node.as_string()) {
    text = quoteString(s->get());
  } else {
    std::ostringstream out;
    node.visit([&](const auto& n) { out << n; });
    text = out.str();
  }
  if (text.size() > kMaxShownValue)
    text = text.substr(0, kMaxShownValue) + "...";
  return text;
}

// "[camera] fov_y_deg = 190" — the key and its value, as error messages start.
std::string keyValue(const std::string& what, const toml::node& node) {
  return what + " = " + showValue(node);
}

std::string joinNames(std::initializer_list<const char*> names) {
  std::string text;
  for (const char* name : names)
    text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

// Rejects any key of `table` not in `allowed`: "unknown table" for sub-tables, "unknown key" otherwise.
bool checkKeys(ParseContext& ctx, const toml::table& table, const std::string& tableName,
               std::initializer_list<const char*> allowed) {
  for (auto&& [key, node] : table) {
    bool known = false;
    for (const char* name : allowed)
      known = known || key.str() == name;
    if (known)
      continue;
    int line = lineOf(node, int(key.source().begin.line));
    std::string prefix = tableName.empty() ? "" : tableName + " ";
    const char* what = node.is_table() || node.is_array_of_tables() ? "unknown table" : "unknown key";
    return fail(ctx, line, prefix + std::string(key.str()) + ": " + what + " (expected one of " +
                               joinNames(allowed) + ")");
  }
  return true;
}

bool readFloat(ParseContext& ctx, const toml::node& node, const std::string& what, float& out) {
  double value = 0.0;
  if (auto i = node.as_integer())
    value = double(i->get());
  else if (auto f = node.as_floating_point())
    value = f->get();
  else
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected a number, got " + typeName(node));
  // Values beyond float range would become inf after the conversion.
  if (!std::isfinite(value) || std::fabs(value) > double(std::numeric_limits<float>::max()))
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be a finite number");
  out = float(value);
  return true;
}

bool readInt(ParseContext& ctx, const toml::node& node, const std::string& what, int lo, int hi, int& out) {
  auto i = node.as_integer();
  if (!i)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected an integer, got " + typeName(node));
  int64_t value = i->get();
  if (value < lo || value > hi)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be in [" + std::to_string(lo) + ", " +
                                          std::to_string(hi) + "]");
  out = int(value);
  return true;
}

bool readBool(ParseContext& ctx, const toml::node& node, const std::string& what, bool& out) {
  auto b = node.as_boolean();
  if (!b)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected true or false, got " + typeName(node));
  out = b->get();
  return true;
}

bool readString(ParseContext& ctx, const toml::node& node, const std::string& what, std::string& out) {
  auto s = node.as_string();
  if (!s)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected a string, got " + typeName(node));
  out = s->get();
  return true;
}

// Reads a string that must be one of `names`; index is its position in the list.
bool readEnum(ParseContext& ctx, const toml::node& node, const std::string& what,
              std::initializer_list<const char*> names, int& index) {
  std::string value;
  if (!readString(ctx, node, what, value))
    return false;
  int i = 0;
  for (const char* name : names) {
    if (value == name) {
      index = i;
      return true;
    }
    ++i;
  }
  std::string expected;
  for (const char* name : names)
    expected += (expected.empty() ? "\"" : " | \"") + std::string(name) + "\"";
  return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected " + expected);
}

// Reads an array of exactly n numbers.
bool readFloats(ParseContext& ctx, const toml::node& node, const std::string& what, int n, float* out) {
  auto array = node.as_array();
  if (!array || int(array->size()) != n)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected an array of " + std::to_string(n) +
                                          " numbers");
  for (int i = 0; i < n; ++i)
    if (!readFloat(ctx, (*array)[size_t(i)], what + "[" + std::to_string(i) + "]", out[i]))
      return false;
  return true;
}

bool readVec3(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec3& out) {
  return readFloats(ctx, node, what, 3, &out.x);
}

bool readVec2(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec2& out) {
  return readFloats(ctx, node, what, 2, &out.x);
}

bool requirePositive(ParseContext& ctx, const toml::node& node, const std::string& what, float value) {
  if (value > 0.0f)
    return true;
  return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be > 0");
}

// The table under `key` of the document, or nullptr when absent; a non-table is an error.
bool getTable(ParseContext& ctx, const toml::table& doc, const char* key, const toml::table*& out) {
  out = nullptr;
  const toml::node* node = doc.get(key);
  if (!node)
    return true;
  out = node->as_table();
  if (!out)
    return fail(ctx, lineOf(*node, 1), keyValue(key, *node) + ": expected a table [" + key + "]");
  return true;
}

bool parseOutput(ParseContext& ctx, const toml::table& t, Scene& scene) {
  if (!checkKeys(ctx, t, "[output]", {"width", "height"}))
    return false;
  if (auto n = t.get("width"); n && !readInt(ctx, *n, "[output] width", 1, kMaxOutputSize, scene.width))
    return false;
  if (auto n = t.get("height"); n && !readInt(ctx, *n, "[output] height", 1, kMaxOutputSize, scene.height))
    return false;
  return true;
}

bool parseCamera(ParseContext& ctx, const toml::table& t, CameraDesc& cam) {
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

  const toml::node* up = t.get("up");
  if (up && !readVec3(ctx, *up, "[camera] up", cam.up))
    return false;
  // up must have a component across the view direction, or lookAt has no defined roll.
  glm::vec3 dir = glm::normalize(cam.target - cam.eye);
  float upLength = glm::length(cam.up);
  if (!(upLength > 0.0f) || glm::length(glm::cross(dir, cam.up / upLength)) < 1e-4f) {
    int line = up ? lineOf(*up, tableLine) : tableLine;
    return fail(ctx, line, "[camera] up: must be non-zero and not parallel to the view direction (target - eye)");
  }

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
  return true;
}

bool parseTexture(ParseContext& ctx, const toml::table& t, TextureDesc& tex) {
  if (!checkKeys(ctx, t, "[texture]", {"kind", "size", "squares", "path", "srgb", "wrap"}))
    return false;
  int tableLine = lineOf(t, 1);
  const toml::node* kindNode = t.get("kind");
  if (!kindNode)
    return fail(ctx, tableLine,
                "[texture]: missing required key kind (\"checker\" | \"zoneplate\" | \"miplevels\" | \"file\")");
  int kind = 0;
  if (!readEnum(ctx, *kindNode, "[texture] kind", {"checker", "zoneplate", "miplevels", "file"}, kind))
    return false;
  tex.kind = TextureKind(kind);

  // Keys that only one kind uses are errors elsewhere, as for meshes.
  auto onlyFor = [&](const char* key, bool allowed, const char* kinds) {
    const toml::node* n = t.get(key);
    if (!n || allowed)
      return true;
    return fail(ctx, lineOf(*n, tableLine), keyValue(std::string("[texture] ") + key, *n) +
                                                ": only valid for kind " + kinds + ", not " +
                                                showValue(*kindNode));
  };
  bool isFile = tex.kind == TextureKind::File;
  if (!onlyFor("size", !isFile, "\"checker\" | \"zoneplate\" | \"miplevels\"") ||
      !onlyFor("squares", tex.kind == TextureKind::Checker, "\"checker\"") ||
      !onlyFor("path", isFile, "\"file\""))
    return false;

  if (auto n = t.get("size"); n && !readInt(ctx, *n, "[texture] size", 1, kMaxTextureSize, tex.size))
    return false;
  if (auto n = t.get("squares")) {
    if (!readInt(ctx, *n, "[texture] squares", 1, kMaxTextureSize, tex.squares))
      return false;
    if (tex.squares > tex.size)
      return fail(ctx, lineOf(*n, tableLine), keyValue("[texture] squares", *n) + ": must be <= size (" +
                                                  std::to_string(tex.size) + ")");
  }
  if (auto n = t.get("srgb"); n && !readBool(ctx, *n, "[texture] srgb", tex.srgb))
    return false;
  if (auto n = t.get("wrap")) {
    int wrap = 0;
    if (!readEnum(ctx, *n, "[texture] wrap", {"repeat", "clamp", "mirror"}, wrap))
      return false;
    tex.wrap = WrapMode(wrap);
  }
  if (isFile) {
    const toml::node* n = t.get("path");
    if (!n)
      return fail(ctx, tableLine, "[texture]: missing required key path (kind \"file\")");
    std::string relative;
    if (!readString(ctx, *n, "[texture] path", relative))
      return false;
    // Relative paths are taken from the scene file's folder, not the working directory.
    std::filesystem::path resolved = std::filesystem::path(ctx.source).parent_path() / relative;
    std::error_code ec;
    resolved = std::filesystem::absolute(resolved, ec).lexically_normal();
    std::ifstream probe(resolved, std::ios::binary);
    if (relative.empty() || !std::filesystem::is_regular_file(resolved, ec) || !probe)
      return fail(ctx, lineOf(*n, tableLine), keyValue("[texture] path", *n) + ": cannot read texture file " +
                                                  resolved.string());
    tex.path = resolved.string();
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

bool parseMesh(ParseContext& ctx, const toml::node& node, int index, MeshDesc& mesh) {
  std::string name = "[[mesh]] #" + std::to_string(index + 1);
  const toml::table* t = node.as_table();
  if (!t)
    return fail(ctx, lineOf(node, 1), name + ": expected a table, got " + typeName(node));
  int tableLine = lineOf(*t, 1);
  const toml::node* kindNode = t->get("kind");
  if (!kindNode)
    return fail(ctx, tableLine, name + ": missing required key kind (\"plane\" | \"quad\" | \"cylinder\")");
  int kind = 0;
  if (!readEnum(ctx, *kindNode, name + " kind", {"plane", "quad", "cylinder"}, kind))
    return false;
  mesh.kind = MeshKind(kind);
  std::string prefix = name + " (" + showValue(*kindNode) + ")";
  bool keysOk = mesh.kind == MeshKind::Plane ? checkKeys(ctx, *t, prefix, {"kind", "size", "repeat", "rotate_deg"})
                : mesh.kind == MeshKind::Quad
                    ? checkKeys(ctx, *t, prefix, {"kind", "repeat", "center", "extent", "axis_u", "axis_v"})
                    : checkKeys(ctx, *t, prefix, {"kind", "repeat", "radius", "length", "start", "segments"});
  if (!keysOk)
    return false;
  auto key = [&](const char* k) { return name + " " + k; };

  if (auto n = t->get("repeat"); n && !readRepeat(ctx, *n, key("repeat"), mesh.repeat))
    return false;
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
  return true;
}

bool parseDocument(ParseContext& ctx, const toml::table& doc, Scene& scene) {
  if (!checkKeys(ctx, doc, "", {"name", "description", "output", "camera", "texture", "render", "mesh"}))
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

  const toml::table *output, *camera, *texture, *render;
  if (!getTable(ctx, doc, "output", output) || !getTable(ctx, doc, "camera", camera) ||
      !getTable(ctx, doc, "texture", texture) || !getTable(ctx, doc, "render", render))
    return false;
  if (output && !parseOutput(ctx, *output, scene))
    return false;
  if (!camera)
    return fail(ctx, 1, "missing required table [camera]");
  if (!parseCamera(ctx, *camera, scene.camera))
    return false;
  if (!texture)
    return fail(ctx, 1, "missing required table [texture]");
  if (!parseTexture(ctx, *texture, scene.texture))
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
    if (!parseMesh(ctx, (*array)[i], int(i), mesh))
      return false;
    scene.meshes.push_back(mesh);
  }
  return true;
}

void pushVertex(std::vector<Vertex>& out, glm::vec3 position, glm::vec2 uv) {
  Vertex v = {};
  v.position = position;
  v.uv = uv;
  out.push_back(v);
}

// Two triangles a-b-c and a-c-d of a quad given counter-clockwise.
void pushQuad(std::vector<Vertex>& out, const glm::vec3 p[4], const glm::vec2 uv[4]) {
  const int order[6] = {0, 1, 2, 0, 2, 3};
  for (int i : order)
    pushVertex(out, p[i], uv[i]);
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
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    error = path + ": cannot read scene file";
    return false;
  }
  std::stringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    error = path + ": cannot read scene file";
    return false;
  }
  return parseScene(scene, text.str(), path, error);
}

void appendMeshTriangles(std::vector<Vertex>& triangles, const MeshDesc& mesh) {
  switch (mesh.kind) {
  case MeshKind::Plane: {
    // y = 0, counter-clockwise seen from above (+y); uv = (x/size + 1/2, z/size + 1/2) * repeat.
    float h = mesh.size * 0.5f;
    const glm::vec3 p[4] = {{-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}};
    glm::vec2 uv[4];
    for (int i = 0; i < 4; ++i)
      uv[i] = glm::vec2(p[i].x / mesh.size + 0.5f, p[i].z / mesh.size + 0.5f) * mesh.repeat;
    // rotate_deg turns the plane (and so its texture) about y: texture axes diagonal to the view.
    float c = std::cos(glm::radians(mesh.rotateDeg)), s = std::sin(glm::radians(mesh.rotateDeg));
    glm::vec3 turned[4];
    for (int i = 0; i < 4; ++i) turned[i] = {c * p[i].x + s * p[i].z, 0.0f, -s * p[i].x + c * p[i].z};
    pushQuad(triangles, turned, uv);
    break;
  }
  case MeshKind::Quad: {
    // Corner (s, t) in [0,1]^2 sits at center + (s - 1/2) w U - (t - 1/2) h V with uv = (s, t) * repeat,
    // so uv (0,0) is at centre - U/2 + V/2; listed bottom-left, bottom-right, top-right, top-left:
    // counter-clockwise seen from the side U x V points to.
    glm::vec3 u = glm::normalize(mesh.axisU) * mesh.extent.x;
    glm::vec3 v = glm::normalize(mesh.axisV) * mesh.extent.y;
    const glm::vec2 st[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    glm::vec3 p[4];
    glm::vec2 uv[4];
    for (int i = 0; i < 4; ++i) {
      p[i] = mesh.center + (st[i].x - 0.5f) * u - (st[i].y - 0.5f) * v;
      uv[i] = st[i] * mesh.repeat;
    }
    pushQuad(triangles, p, uv);
    break;
  }
  case MeshKind::Cylinder: {
    // Around the z axis from z = start to z = start - length; each segment's quad is listed so that
    // its normal points to the axis (counter-clockwise seen from inside).
    for (int i = 0; i < mesh.segments; ++i) {
      float s0 = float(i) / float(mesh.segments), s1 = float(i + 1) / float(mesh.segments);
      float a0 = 2.0f * kPi * s0, a1 = 2.0f * kPi * s1;
      glm::vec2 r0 = mesh.radius * glm::vec2(std::cos(a0), std::sin(a0));
      glm::vec2 r1 = mesh.radius * glm::vec2(std::cos(a1), std::sin(a1));
      float z0 = mesh.start, z1 = mesh.start - mesh.length;
      const glm::vec3 p[4] = {{r0, z0}, {r1, z0}, {r1, z1}, {r0, z1}};
      const glm::vec2 uv[4] = {glm::vec2(s0, 0) * mesh.repeat, glm::vec2(s1, 0) * mesh.repeat,
                               glm::vec2(s1, 1) * mesh.repeat, glm::vec2(s0, 1) * mesh.repeat};
      pushQuad(triangles, p, uv);
    }
    break;
  }
  }
}

glm::mat4 cameraViewProj(const CameraDesc& camera, float aspect) {
  glm::mat4 view = glm::lookAtRH(camera.eye, camera.target, camera.up);
  glm::mat4 proj;
  if (camera.projection == Projection::Perspective) {
    proj = glm::perspectiveRH_ZO(glm::radians(camera.fovYDeg), aspect, camera.nearPlane, camera.farPlane);
  } else {
    float halfH = camera.orthoHeight * 0.5f, halfW = halfH * aspect;
    proj = glm::orthoRH_ZO(-halfW, halfW, -halfH, halfH, camera.nearPlane, camera.farPlane);
  }
  // Vulkan's clip y points down: flip so that the image is upright with row 0 at the top.
  proj[1][1] *= -1.0f;
  return proj * view;
}

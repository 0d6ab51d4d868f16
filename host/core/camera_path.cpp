// camera_path.cpp — camera paths: [path] of scene files (dolly, orbit, keyframes) and the camera at
// each frame, at constant speed.
#include "core/camera_path.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

using namespace toml_read;

namespace {

constexpr int kMaxPathFrames = 100000;
constexpr float kMaxOrbitDegrees = 36000.0f; // a hundred turns

// Length of a keyframes segment in (eye, target) space: the measure that gets constant speed.
float segmentLength(const PathKey& a, const PathKey& b) {
  glm::vec3 de = b.eye - a.eye, dt = b.target - a.target;
  return std::sqrt(glm::dot(de, de) + glm::dot(dt, dt));
}

// The point at arc length fraction s in [0, 1] along the polyline start, keys...
PathKey keyframesAt(const PathKey& start, const std::vector<PathKey>& keys, float s) {
  float total = 0.0f;
  PathKey previous = start;
  for (const PathKey& key : keys) {
    total += segmentLength(previous, key);
    previous = key;
  }
  float remaining = s * total;
  previous = start;
  for (size_t i = 0; i < keys.size(); ++i) {
    float length = segmentLength(previous, keys[i]);
    if (remaining <= length || i + 1 == keys.size()) {
      float u = length > 0.0f ? std::clamp(remaining / length, 0.0f, 1.0f) : 1.0f;
      return {glm::mix(previous.eye, keys[i].eye, u), glm::mix(previous.target, keys[i].target, u)};
    }
    remaining -= length;
    previous = keys[i];
  }
  return start;
}

bool parseKeys(ParseContext& ctx, const toml::node& node, CameraPath& path) {
  const toml::array* array = node.as_array();
  if (!array || array->empty() || !array->is_array_of_tables())
    return fail(ctx, lineOf(node, 1), std::string("[path] key: expected one or more [[path.key]] tables, got ") +
                                          typeName(node));
  for (size_t i = 0; i < array->size(); ++i) {
    const toml::table& t = *(*array)[i].as_table();
    std::string name = "[[path.key]] #" + std::to_string(i + 1);
    if (!checkKeys(ctx, t, name, {"eye", "target"}))
      return false;
    const toml::node* eye = t.get("eye");
    const toml::node* target = t.get("target");
    if (!eye || !target)
      return fail(ctx, lineOf(t, 1), name + ": missing required key " + (eye ? "target" : "eye") +
                                         " (an array of 3 numbers)");
    PathKey key;
    if (!readVec3(ctx, *eye, name + " eye", key.eye) || !readVec3(ctx, *target, name + " target", key.target))
      return false;
    const PathKey previous = path.keys.empty() ? PathKey{} : path.keys.back();
    path.keys.push_back(key);
    if (i > 0 && segmentLength(previous, key) == 0.0f)
      return fail(ctx, lineOf(t, 1), name + ": the same eye and target as the key before (the camera would stop)");
  }
  return true;
}

bool parseDolly(ParseContext& ctx, const toml::table& t, CameraPath& path) {
  const toml::node* move = t.get("move");
  if (!move)
    return fail(ctx, lineOf(t, 1), "[path] (\"dolly\"): missing required key move (an array of 3 numbers)");
  if (!readVec3(ctx, *move, "[path] move", path.move))
    return false;
  if (path.move == glm::vec3(0.0f))
    return fail(ctx, lineOf(*move, 1), keyValue("[path] move", *move) +
                                           ": must be non-zero (a scene without [path] is a still camera)");
  return true;
}

bool parseOrbit(ParseContext& ctx, const toml::table& t, const CameraDesc& camera, CameraPath& path) {
  const toml::node* degrees = t.get("degrees");
  if (!degrees)
    return fail(ctx, lineOf(t, 1), "[path] (\"orbit\"): missing required key degrees (the angle turned over the path)");
  if (!readFloat(ctx, *degrees, "[path] degrees", path.degrees))
    return false;
  if (!(path.degrees != 0.0f && std::fabs(path.degrees) <= kMaxOrbitDegrees))
    return fail(ctx, lineOf(*degrees, 1), keyValue("[path] degrees", *degrees) + ": must be non-zero and in [-36000, 36000]");
  const toml::node* axis = t.get("axis");
  glm::vec3 direction = camera.up;
  if (axis && !readVec3(ctx, *axis, "[path] axis", direction))
    return false;
  float length = glm::length(direction);
  int line = axis ? lineOf(*axis, 1) : lineOf(t, 1);
  if (!(length > 0.0f))
    return fail(ctx, line, "[path] axis: must be non-zero");
  path.axis = direction / length;
  glm::vec3 arm = camera.eye - camera.target;
  if (glm::length(glm::cross(arm, path.axis)) <= 1e-6f * glm::length(arm))
    return fail(ctx, line, "[path] axis: [camera] eye lies on the orbit's axis through target (the eye would not move)");
  return true;
}

} // namespace

bool parsePath(ParseContext& ctx, const toml::table& t, Scene& scene) {
  CameraPath& path = scene.cameraPath;
  int tableLine = lineOf(t, 1);
  const toml::node* kindNode = t.get("kind");
  if (!kindNode)
    return fail(ctx, tableLine, "[path]: missing required key kind (\"dolly\" | \"orbit\" | \"keyframes\")");
  int kind = 0;
  if (!readEnum(ctx, *kindNode, "[path] kind", {"dolly", "orbit", "keyframes"}, kind))
    return false;
  path.kind = PathKind(kind + 1);
  std::string prefix = "[path] (" + showValue(*kindNode) + ")";
  bool keysOk = path.kind == PathKind::Dolly   ? checkKeys(ctx, t, prefix, {"kind", "frames", "move"})
                : path.kind == PathKind::Orbit ? checkKeys(ctx, t, prefix, {"kind", "frames", "degrees", "axis"})
                                               : checkKeys(ctx, t, prefix, {"kind", "frames", "key"});
  if (!keysOk)
    return false;
  const toml::node* frames = t.get("frames");
  if (!frames)
    return fail(ctx, tableLine, "[path]: missing required key frames (an integer >= 2)");
  if (!readInt(ctx, *frames, "[path] frames", 2, kMaxPathFrames, path.frames))
    return false;

  bool ok = false;
  if (path.kind == PathKind::Dolly) {
    ok = parseDolly(ctx, t, path);
  } else if (path.kind == PathKind::Orbit) {
    ok = parseOrbit(ctx, t, scene.camera, path);
  } else {
    const toml::node* keys = t.get("key");
    ok = keys ? parseKeys(ctx, *keys, path)
              : fail(ctx, tableLine, "[path] (\"keyframes\"): missing required [[path.key]] tables (eye, target)");
    if (ok && segmentLength({scene.camera.eye, scene.camera.target}, path.keys.front()) == 0.0f)
      ok = fail(ctx, lineOf(*keys, tableLine), "[[path.key]] #1: the same eye and target as [camera] (the camera would stop)");
  }
  if (!ok)
    return false;
  std::string problem = pathProblem(scene, path.frames);
  return problem.empty() || fail(ctx, tableLine, "[path]: " + problem);
}

CameraDesc cameraAtFrame(const Scene& scene, int frame, int frames) {
  CameraDesc camera = scene.camera;
  const CameraPath& path = scene.cameraPath;
  if (path.kind == PathKind::None || frames < 2)
    return camera;
  float s = float(std::clamp(frame, 0, frames - 1)) / float(frames - 1);
  switch (path.kind) {
  case PathKind::Dolly:
    camera.eye += s * path.move;
    camera.target += s * path.move;
    break;
  case PathKind::Orbit: {
    glm::quat turn = glm::angleAxis(glm::radians(s * path.degrees), path.axis);
    camera.eye = camera.target + turn * (camera.eye - camera.target);
    break;
  }
  case PathKind::Keyframes: {
    PathKey at = keyframesAt({camera.eye, camera.target}, path.keys, s);
    camera.eye = at.eye;
    camera.target = at.target;
    break;
  }
  case PathKind::None: break;
  }
  return camera;
}

std::string cameraViewProblem(const CameraDesc& camera) {
  if (camera.eye == camera.target)
    return "eye and target coincide";
  // up must have a component across the view direction, or lookAt has no defined roll.
  glm::vec3 dir = glm::normalize(camera.target - camera.eye);
  float upLength = glm::length(camera.up);
  if (!(upLength > 0.0f) || glm::length(glm::cross(dir, camera.up / upLength)) < 1e-4f)
    return "up is zero or parallel to the view direction (target - eye)";
  return "";
}

std::string pathProblem(const Scene& scene, int frames) {
  for (int frame = 0; frame < frames; ++frame) {
    std::string problem = cameraViewProblem(cameraAtFrame(scene, frame, frames));
    if (!problem.empty())
      return "at frame " + std::to_string(frame) + " of " + std::to_string(frames) + ": " + problem;
  }
  return "";
}

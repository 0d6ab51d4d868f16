// geometry.cpp — what the renderer draws from a scene: the meshes' triangles and the camera matrix.
#include "core/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace {

constexpr float kPi = 3.14159265358979323846f;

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
  case MeshKind::File: // loaded with the scene: its parts hold the triangles
    break;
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

std::vector<TextureDesc> sceneTextures(const Scene& scene) {
  if (!scene.textures.empty()) return scene.textures;
  TextureDesc only = scene.texture;
  if (only.label.empty()) only.label = "[texture]";
  return {only};
}

void buildDrawList(const Scene& scene, std::vector<Vertex>& triangles, std::vector<DrawBatch>& batches) {
  triangles.clear();
  batches.clear();
  int textures = int(std::max<size_t>(scene.textures.size(), 1)); // sceneTextures(scene).size()
  for (int t = 0; t < textures; ++t) {
    DrawBatch batch = {uint32_t(triangles.size()), 0, t};
    for (const MeshDesc& mesh : scene.meshes) {
      if (mesh.kind != MeshKind::File && mesh.texture == t) appendMeshTriangles(triangles, mesh);
      for (const MeshPart& part : mesh.parts)
        if (part.texture == t) triangles.insert(triangles.end(), part.triangles.begin(), part.triangles.end());
    }
    batch.vertexCount = uint32_t(triangles.size()) - batch.firstVertex;
    if (batch.vertexCount > 0) batches.push_back(batch);
  }
}

static glm::mat4 cameraProjection(const CameraDesc& camera, float aspect) {
  glm::mat4 proj;
  if (camera.projection == Projection::Perspective) {
    proj = glm::perspectiveRH_ZO(glm::radians(camera.fovYDeg), aspect, camera.nearPlane, camera.farPlane);
  } else {
    float halfH = camera.orthoHeight * 0.5f, halfW = halfH * aspect;
    proj = glm::orthoRH_ZO(-halfW, halfW, -halfH, halfH, camera.nearPlane, camera.farPlane);
  }
  // Vulkan's clip y points down: flip so that the image is upright with row 0 at the top.
  proj[1][1] *= -1.0f;
  return proj;
}

glm::mat4 cameraViewProj(const CameraDesc& camera, float aspect) {
  return cameraProjection(camera, aspect) * glm::lookAtRH(camera.eye, camera.target, camera.up);
}

static bool allFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

static bool allFinite(const glm::mat4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

// The same float operations as glm::lookAtRH and the projections, so that what passes here is what
// the renderer gets (eye and target 1e-30 apart differ, yet their difference does not normalise).
std::string cameraProblem(const CameraDesc& camera, float aspect, const char*& key) {
  key = "target";
  if (camera.eye == camera.target) return "must differ from eye";
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  if (!allFinite(forward))
    return "the view direction target - eye does not normalise in float (eye and target too close together or too "
           "far apart)";
  key = "up";
  const glm::vec3 up = glm::normalize(camera.up);
  if (!allFinite(up)) return "must be a non-zero direction that normalises in float";
  if (!(glm::length(glm::cross(forward, up)) >= 1e-4f))
    return "must be non-zero and not parallel to the view direction (target - eye): the camera's roll would be "
           "undefined";
  const glm::mat4 proj = cameraProjection(camera, aspect);
  const bool perspective = camera.projection == Projection::Perspective;
  key = perspective ? "fov_y_deg" : "ortho_height";
  const float scaleX = proj[0][0], scaleY = proj[1][1];
  if (!std::isfinite(scaleX) || !std::isfinite(scaleY) || scaleX == 0.0f || scaleY == 0.0f)
    return perspective ? "the projection's scale 1 / tan(fov_y_deg / 2) is not a finite, non-zero float"
                       : "the projection's scale 2 / ortho_height (and its width at this aspect ratio) is not a "
                         "finite, non-zero float";
  key = "far";
  if (!allFinite(proj) || !(camera.farPlane - camera.nearPlane > 0.0f))
    return "near and far do not give a finite depth mapping in float";
  key = "eye";
  if (!allFinite(cameraViewProj(camera, aspect))) return "the camera matrix overflows float";
  return "";
}

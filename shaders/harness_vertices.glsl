// harness_vertices.glsl — the triangle list as a storage buffer (layout matches Vertex in scene.h).
#ifndef HARNESS_VERTICES_GLSL
#define HARNESS_VERTICES_GLSL
struct SceneVertex {
  vec3 position;
  float pad0;
  vec2 uv;
  vec2 pad1;
};
layout(std430, set = 0, binding = kBindingVertices) readonly buffer SceneVertices {
  SceneVertex sceneVertices[];
};
#endif

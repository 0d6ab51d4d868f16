#version 460
// scene.vert — the harness's one vertex shader: pulls the flattened triangle list from a storage
// buffer (so the fragment shaders can fetch their triangle's vertices by gl_PrimitiveID) and
// passes uv both perspective-correct and affine (noperspective) for the comparison.
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "harness_vertices.glsl"

layout(location = 0) out vec2 vUv;
layout(location = 1) noperspective out vec2 vUvAffine;
layout(location = 2) flat out uint vTriangle; // index into the triangle list (3 vertices each)

void main() {
  SceneVertex v = sceneVertices[gl_VertexIndex];
  vUv = v.uv;
  vUvAffine = v.uv;
  vTriangle = uint(gl_VertexIndex) / 3u;
  gl_Position = pc.viewProj * vec4(v.position, 1.0);
}

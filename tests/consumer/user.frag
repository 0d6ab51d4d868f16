#version 460
// A user's own fragment shader with two texfilter snippets: trilinear up close, EWA where the
// footprint is anisotropic (a ground plane towards the horizon).
#extension GL_GOOGLE_include_directive : require
#include "texfilter/trilinear.glsl"
#include "texfilter/ewa.glsl"

layout(set = 0, binding = 0) uniform sampler2D albedo;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  vec2 dx = dFdx(uv), dy = dFdy(uv);
  float aniso = tf_anisotropy(dx, dy, vec2(textureSize(albedo, 0)));
  color = aniso > 2.0 ? tf_ewa(albedo, uv, dx, dy, 16.0) : tf_trilinear(albedo, uv, dx, dy);
}

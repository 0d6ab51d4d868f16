#version 460
// A minimal user shader: includes only texfilter/lod.glsl and calls each entry point.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_quad : require // tf_derivs_quad_coarse
#include "texfilter/lod.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 size = vec2(textureSize(tex, 0));
  vec2 dx, dy, cx, cy;
  tf_derivs_fine(uv, dx, dy);
  tf_derivs_coarse(uv, cx, cy);
  float eta;
  float a = tf_lod(dx, dy, size);
  float b = tf_lod_max_component(dx, dy, size);
  float c = tf_lod_aniso(dx, dy, size, 16.0, eta) + tf_lod_aniso(cx, cy, size, 8.0);
  float d = tf_lod_lavapipe(dx, dy, size) + tf_anisotropy(dx, dy, size) + tf_fast_log2(2.0);
  float e = tf_lod_quantize(tf_lod_bias_clamp(a, 0.5, 0.0, 8.0), 4);
  vec2 qx, qy;
  tf_derivs_quad_coarse(uv, qx, qy);
  e += tf_lod(qx, qy, size);
  outColor = vec4(a + eta, b, c + d, e);
}

#version 460
// A minimal user shader: texfilter/stf.glsl with its numbers from texfilter/noise.glsl, each entry
// point called (stochastic trilinear, accumulated by the user's own temporal filter).
#extension GL_GOOGLE_include_directive : require
#include "texfilter/noise.glsl"
#include "texfilter/stf.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(set = 0, binding = 1) uniform sampler2D blueTile; // RGBA blue-noise ranks in [0, 1)
layout(push_constant) uniform Frame { uint index; int kind; } frame;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 dx = dFdx(uv), dy = dFdy(uv);
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  float u = tf_noise(frame.kind, blueTile, pixel, frame.index, 1).x;
  float lambda = tf_lod(dx, dy, vec2(textureSize(tex, 0)));
  vec4 c = tf_stf_trilinear(tex, uv, dx, dy, TF_WRAP_REPEAT, u)
         + tf_stf_trilinear_lambda(tex, uv, lambda, TF_WRAP_CLAMP, u)
         + tf_stf_bilinear(tex, uv, 0, TF_WRAP_MIRROR, tf_noise_white(pixel, frame.index).x)
         + tf_stf_bilinear(tex, uv, 1, TF_WRAP_REPEAT, tf_noise_r2(pixel, frame.index, 2).y)
         + tf_noise_blue(blueTile, pixel, frame.index, 4)
         + vec4(tf_noise_unit(uvec4(tf_pcg3d(uvec3(pixel, frame.index)), 0u)));
  float v = u;
  outColor = c + vec4(float(tf_stf_level(lambda, textureQueryLevels(tex), v)) + tf_stf_choose(0.5, v));
}

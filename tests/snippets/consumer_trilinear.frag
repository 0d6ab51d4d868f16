#version 460
// A minimal user shader: includes only texfilter/trilinear.glsl and calls each entry point.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/trilinear.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 dx = dFdx(uv), dy = dFdy(uv);
  float lambda = tf_lod(dx, dy, vec2(textureSize(tex, 0))) + 0.25;
  vec4 c = tf_mip_nearest(tex, uv, dx, dy) + tf_mip_nearest(tex, uv, dx, dy, TF_WRAP_CLAMP)
         + tf_mip_nearest_lambda(tex, uv, lambda) + tf_mip_nearest_lambda(tex, uv, lambda, TF_WRAP_MIRROR)
         + tf_trilinear(tex, uv, dx, dy) + tf_trilinear(tex, uv, dx, dy, TF_WRAP_CLAMP)
         + tf_trilinear_lambda(tex, uv, lambda) + tf_trilinear_lambda(tex, uv, lambda, TF_WRAP_MIRROR)
         + tf_trilinear_lod(tex, uv, dx, dy) + tf_trilinear_lod_lambda(tex, uv, lambda)
         + tf_trilinear_lod2(tex, uv, dx, dy) + tf_trilinear_lod2_lambda(tex, uv, lambda);
  outColor = c + vec4(float(tf_mip_level_nearest(lambda, textureQueryLevels(tex))));
}

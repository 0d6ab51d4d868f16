#version 460
// A minimal user shader: includes only texfilter/bicubic.glsl and calls each entry point.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/bicubic.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 dx = dFdx(uv), dy = dFdy(uv), size = vec2(textureSize(tex, 0));
  vec4 c = tf_bicubic_exact(tex, uv, 0) + tf_bicubic_exact(tex, uv, 1, TF_WRAP_CLAMP)
         + tf_catmull_rom_exact(tex, uv, 0) + tf_catmull_rom_exact(tex, uv, 0, TF_WRAP_MIRROR)
         + tf_bicubic_bspline(tex, uv) + tf_bicubic_bspline(tex, uv, size, 0.0)
         + tf_catmull_rom_bilinear(tex, uv) + tf_catmull_rom_bilinear(tex, uv, size * 0.5, 1.0)
         + tf_smart_bicubic(tex, uv, dx, dy) + tf_smart_bicubic_lambda(tex, uv, 0.5)
         + tf_cubic_weights(0.25, 1.0 / 3.0, 1.0 / 3.0) + tf_bspline_weights(0.5) + tf_catmull_rom_weights(0.5);
  outColor = c;
}

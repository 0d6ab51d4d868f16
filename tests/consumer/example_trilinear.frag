#version 460
#extension GL_GOOGLE_include_directive : require
#include "texfilter/trilinear.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;      // any sampler: the texelFetch path
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  // D = log2 L from the uv derivatives, bilinear on floor(D) and floor(D) + 1, blended by fract(D);
  // the wrap mode is applied in the shader, so the sampler's own settings do not matter.
  color = tf_trilinear(tex, uv, dFdx(uv), dFdy(uv), TF_WRAP_REPEAT);
}

#version 460
// A minimal user shader: includes only texfilter/bilinear.glsl and calls each entry point.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/bilinear.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  int i = tf_wrap(int(gl_FragCoord.x) - 8, 4, TF_WRAP_MIRROR);
  outColor = tf_bilinear(tex, uv, 0) + tf_bilinear(tex, uv, 1, TF_WRAP_CLAMP)
           + tf_nearest(tex, uv, 0) + tf_nearest(tex, uv, 0, TF_WRAP_REPEAT) + vec4(float(i));
}

#version 460
// A minimal user shader: includes only texfilter/barycentric.glsl and calls each entry point.
#extension GL_GOOGLE_include_directive : require
#include "texfilter/barycentric.glsl"

layout(location = 0) in vec2 p;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 a = vec2(0.0), b = vec2(4.0, 0.0), c = vec2(0.0, 2.0);
  vec3 bary = tf_barycentric(p, a, b, c);
  vec3 inv_w = vec3(1.0, 0.5, 0.25);
  vec3 w = tf_perspective_weights(bary, inv_w);
  float area = tf_signed_area(a, b, c);
  float f = tf_interpolate(w, 1.0, 2.0, 3.0) + tf_interpolate_perspective(bary, inv_w, 1.0, 2.0, 3.0);
  vec2 uv = tf_interpolate(w, a, b, c) + tf_interpolate_perspective(bary, inv_w, a, b, c);
  vec3 v3 = tf_interpolate(w, vec3(1.0), vec3(2.0), vec3(3.0))
          + tf_interpolate_perspective(bary, inv_w, vec3(1.0), vec3(2.0), vec3(3.0));
  vec4 v4 = tf_interpolate(w, vec4(1.0), vec4(2.0), vec4(3.0))
          + tf_interpolate_perspective(bary, inv_w, vec4(1.0), vec4(2.0), vec4(3.0));
  outColor = v4 + vec4(v3, f + area) + vec4(uv, 0.0, 0.0);
}

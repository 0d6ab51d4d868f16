#version 460
#extension GL_GOOGLE_include_directive : require
#define TF_EWA_MAX_TEXELS 256   // options go before the #include
#include "texfilter/ewa.glsl"

layout(set = 0, binding = 0) uniform sampler2D tex;      // with its mip chain; read with texelFetch
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;

void main() {
  // Elliptical footprint from the uv derivatives, Gaussian weights, eccentricity clamped to 16:1,
  // two mip levels blended. The out-parameter overload also returns texels read and the level.
  int texels;
  float lod;
  color = tf_ewa(tex, uv, dFdx(uv), dFdy(uv), 16.0, TF_WRAP_REPEAT, texels, lod);
}

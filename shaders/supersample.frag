#version 460
// placeholder: being written
#extension GL_GOOGLE_include_directive : require
#include "harness.glsl"
void main() { outColor = vec4(1, 0, 1, 1); outStats = vec2(0.0, kNoLod); }

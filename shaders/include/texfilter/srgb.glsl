// texfilter/srgb.glsl: sRGB-encoded values to linear in the shader (the sRGB EOTF).
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// For texels read through a UNORM format (or view) that holds sRGB-encoded bytes, so a manual
// filter blends in linear space as the sampler of an sRGB format would (the spec decodes before
// filtering). A GPU's sampler decodes for free: use this where it does not, or is slow.
//
// use: vec3 tf_srgb_to_linear(vec3 c)   // c in [0, 1]: the sRGB code / 255 of a UNORM8 read
// use: vec4 tf_srgb_to_linear(vec4 c)   // rgb decoded, alpha (linear in sRGB formats) unchanged
//
// formula: linear = c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4; the power
//   segment is a degree-6 minimax polynomial in Horner form (tools/fit-srgb.py), at most 5.7e-6
//   off the curve on [0.04045, 1] and on every 8-bit code.
//
// requires: GLSL 130, GLSL ES 300 (mix with a bvec3)
//
// cite: IEC 61966-2-1; Khronos Data Format Specification, "sRGB EOTF". More: docs/snippets.md.
#ifndef TF_SRGB_GLSL
#define TF_SRGB_GLSL

/// The sRGB EOTF per channel (see the header): exact linear segment, polynomial power segment.
vec3 tf_srgb_to_linear(vec3 c) {
  vec3 p = -0.0556247594 * c + 0.229899776;
  p = p * c - 0.438630503;
  p = p * c + 0.71951475;
  p = p * c + 0.510679077;
  p = p * c + 0.0332464766;
  p = p * c + 0.000909557775;
  return mix(c * (1.0 / 12.92), p, greaterThan(c, vec3(0.04045)));
}

vec4 tf_srgb_to_linear(vec4 c) {
  return vec4(tf_srgb_to_linear(c.rgb), c.a);
}

#endif // TF_SRGB_GLSL

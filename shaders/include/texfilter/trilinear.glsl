// texfilter/trilinear.glsl: mip-nearest and trilinear minification by hand, with a manual D.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// D from texfilter/lod.glsl, then bilinear on the rounded level (mip-nearest) or on the two
// levels around D blended by its fraction (trilinear). Two paths: exact (texelFetch, wrap in the
// shader, any sampler) and fast (textureLod / textureGrad through t's sampler, which must be
// LINEAR / LINEAR, mipmap LINEAR for tf_trilinear_lod: texture atlases, virtual textures).
//
// use: vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy [, int wrap])
// use: vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda [, int wrap])
// use: vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy [, int wrap])
// use: vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda [, int wrap])
// use: vec4 tf_trilinear_lod(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy)    // 1 textureLod
// use: vec4 tf_trilinear_lod_lambda(sampler2D t, vec2 uv, float lambda)
// use: vec4 tf_trilinear_lod2(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy)   // 2 textureLod
// use: vec4 tf_trilinear_lod2_lambda(sampler2D t, vec2 uv, float lambda)
// use: vec4 tf_trilinear_grad_lambda(sampler2D t, vec2 uv, float lambda)         // 1 textureGrad
// use: int tf_mip_level_nearest(float lambda, int level_count)
//
// duv_dx, duv_dy: uv derivatives per pixel; lambda: a D relative to level 0 (tf_lod plus any
// bias: tf_lod_bias_clamp); wrap: TF_WRAP_* (texfilter/bilinear.glsl), default TF_DEFAULT_WRAP.
//
// options (#define before the first texfilter #include):
//   TF_MIP_FRACTION_BITS = 0    > 0: the exact path's blend fraction truncated to this many bits
//        (tf_lod_quantize), as a sampler does: 8 is lavapipe's UNORM8 path, 4 Vulkan's minimum
//   and those of texfilter/lod.glsl and texfilter/bilinear.glsl, which this file includes.
//
// formula: q = levels - 1; D <= 0: bilinear on level 0. mip-nearest: level ceil(D + 0.5) - 1
//   for D > 0.5, else 0 (the spec's rounding), clamped to q. trilinear: d0 = floor(D),
//   lerp(bilinear(d0), bilinear(d0 + 1), fract(D)), bilinear(q) past the last level.
//   lod2: the same blend of two textureLod taps at integer levels (exact fraction); grad:
//   textureGrad with an isotropic axis-aligned footprint of 2^D texels, which every rho the spec
//   allows maps to D.
//
// requires: GLSL 430, GLSL ES none (textureQueryLevels)
//
// cite: Vulkan spec, "LOD Operation", "Scale Factor Operation", "Texel Filtering";
//   L. Williams, "Pyramidal Parametrics" (SIGGRAPH 1983). More: docs/snippets.md.
#ifndef TF_TRILINEAR_GLSL
#define TF_TRILINEAR_GLSL

#include "texfilter/lod.glsl"
#include "texfilter/bilinear.glsl"

#ifndef TF_MIP_FRACTION_BITS
#define TF_MIP_FRACTION_BITS 0
#endif

/// Spec nearest-level rounding: 0 for lambda <= 0.5, else ceil(lambda + 0.5) - 1, clamped to
/// level_count - 1.
int tf_mip_level_nearest(float lambda, int level_count) {
  int q = max(level_count - 1, 0);
  if (!(lambda > 0.5)) return 0; // also catches NaN
  float d = ceil(min(lambda, float(q)) + 0.5) - 1.0;
  return clamp(int(d), 0, q);
}

/// Mip-nearest (GL's LINEAR_MIPMAP_NEAREST): bilinear on the level nearest to lambda. 4 texels.
vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda, int wrap) {
  return tf_bilinear(t, uv, tf_mip_level_nearest(lambda, textureQueryLevels(t)), wrap);
}

vec4 tf_mip_nearest_lambda(sampler2D t, vec2 uv, float lambda) {
  return tf_mip_nearest_lambda(t, uv, lambda, TF_DEFAULT_WRAP);
}

/// Mip-nearest with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  return tf_mip_nearest_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap);
}

vec4 tf_mip_nearest(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_mip_nearest(t, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

/// Trilinear on the exact path: bilinear (texelFetch) on floor(lambda) and floor(lambda) + 1,
/// lerped by fract(lambda); lambda <= 0 -> bilinear level 0; clamped at the last level.
/// Reads 8 texels (4 when magnified, at the last level or when the fraction is 0).
vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap) {
  int q = textureQueryLevels(t) - 1;
  if (!(lambda > 0.0)) return tf_bilinear(t, uv, 0, wrap); // magnification (and NaN)
  float l = tf_lod_quantize(min(lambda, float(q)), TF_MIP_FRACTION_BITS);
  float d0 = floor(l);
  float f = l - d0;
  int level0 = int(d0);
  if (level0 >= q) return tf_bilinear(t, uv, q, wrap);
  vec4 c0 = tf_bilinear(t, uv, level0, wrap);
  if (f <= 0.0) return c0;
  vec4 c1 = tf_bilinear(t, uv, level0 + 1, wrap);
  return mix(c0, c1, f);
}

vec4 tf_trilinear_lambda(sampler2D t, vec2 uv, float lambda) {
  return tf_trilinear_lambda(t, uv, lambda, TF_DEFAULT_WRAP);
}

/// Trilinear with D = tf_lod(duv_dx, duv_dy, level-0 size) on the exact path.
vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  return tf_trilinear_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap);
}

vec4 tf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear(t, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

/// The fast path: one textureLod at lambda; the sampler (LINEAR, mipmapMode LINEAR) does the
/// bilinear taps and the level blend, and applies its wrap mode. 1 sample instruction.
vec4 tf_trilinear_lod_lambda(sampler2D t, vec2 uv, float lambda) {
  return textureLod(t, uv, lambda);
}

/// The fast path through textureGrad: the sampler filters at LOD lambda, given as an isotropic
/// axis-aligned footprint of 2^lambda texels (see the header). Use with anisotropy off.
vec4 tf_trilinear_grad_lambda(sampler2D t, vec2 uv, float lambda) {
  vec2 footprint = exp2(clamp(lambda, -32.0, 32.0)) / vec2(textureSize(t, 0));
  return textureGrad(t, uv, vec2(footprint.x, 0.0), vec2(0.0, footprint.y));
}

/// The fast path with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_trilinear_lod(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear_lod_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))));
}

/// The fast path with an exact blend: two textureLod taps at the integer levels floor(lambda) and
/// floor(lambda) + 1 (the sampler's LINEAR filter does the bilinear), lerped by fract(lambda) in
/// the shader, so the sampler's mip-fraction precision does not matter (mipmapMode may be NEAREST
/// or LINEAR). 2 sample instructions (1 when magnified or at the last level).
vec4 tf_trilinear_lod2_lambda(sampler2D t, vec2 uv, float lambda) {
  float q = float(textureQueryLevels(t) - 1);
  if (!(lambda > 0.0)) return textureLod(t, uv, 0.0);
  float l = min(lambda, q);
  float d0 = floor(l);
  float f = l - d0;
  if (d0 >= q) return textureLod(t, uv, q);
  return mix(textureLod(t, uv, d0), textureLod(t, uv, d0 + 1.0), f);
}

/// The two-tap fast path with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_trilinear_lod2(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_trilinear_lod2_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))));
}

#endif // TF_TRILINEAR_GLSL

// texfilter/stf.glsl: stochastic texture filtering: one texel per pixel, drawn with its weight.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// Instead of weighting 4 (bilinear) or 8 (trilinear) texels, read ONE, chosen at random with
// probability equal to its filter weight: the expected value is the deterministic filter, the
// error is noise that a temporal accumulation (TAA, a mean of frames) averages away. The random
// number u comes from texfilter/noise.glsl.
//
// use: float tf_stf_choose(float p, inout float u)                  // 1.0 with probability p
// use: vec4 tf_stf_bilinear(sampler2D t, vec2 uv, int level, int wrap, float u)  // 1 texel
// use: int tf_stf_level(float lambda, int level_count, inout float u)
// use: vec4 tf_stf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap, float u)
// use: vec4 tf_stf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, float u)
//
// u: ONE number in [0, 1) per pixel and frame (tf_noise(..., 1).x). Each decision (a level, then
// a column, then a row) takes it by inverse-CDF sampling with remapping (tf_stf_choose), so the
// texel is the inverse CDF of u over the 4 or 8 weights and a low-discrepancy u over frames
// averages them with an error of about 1 / N. lambda: D with any bias; wrap: TF_WRAP_*.
//
// formula: choose: 1 if u < p, and u becomes u / p, else (u - p) / (1 - p). bilinear: st =
//   uv * size - 0.5, i0 = floor(st), w = fract(st); per axis i0 + 1 with probability w (the
//   bilinear weight), so each of the 4 texels is drawn with its weight. trilinear: lambda <= 0:
//   level 0; else d0 + 1 with probability fract(lambda) (clamped to the chain), else d0; then
//   bilinear there. E[texel] = tf_bilinear, tf_trilinear_lambda: unbiased.
//
// requires: GLSL 430, GLSL ES none (textureQueryLevels)
//
// cite: M. Pharr, B. Wronski, M. Salvi, M. Fajardo, "Filtering After Shading With Stochastic
//   Texture Filtering" (HPG 2024); M. Pharr, W. Jakob, G. Humphreys, "Physically Based
//   Rendering" 4th ed. (SampleDiscrete's remapped sample). More: docs/stochastic.md.
#ifndef TF_STF_GLSL
#define TF_STF_GLSL

#include "texfilter/bilinear.glsl"
#include "texfilter/lod.glsl"

/// Returns 1.0 with probability p (u < p), else 0.0, and remaps u to a fresh number in [0, 1)
/// within the piece it fell in (inverse-CDF sampling with remapping). p is clamped to [0, 1].
float tf_stf_choose(float p, inout float u) {
  p = clamp(p, 0.0, 1.0);
  float pick = u < p ? 1.0 : 0.0;
  u = pick > 0.0 ? u / p : (u - p) / (1.0 - p);
  u = clamp(u, 0.0, 0.99999994); // rounding must not reach 1
  return pick;
}

/// One texel of `level`, drawn with probability equal to its bilinear weight at uv. Reads 1 texel.
vec4 tf_stf_bilinear(sampler2D t, vec2 uv, int level, int wrap, float u) {
  ivec2 size = tf_level_size(t, level);
  vec2 st = tf_texel_coord(uv * vec2(size) - 0.5);
  vec2 base = floor(st);
  vec2 w = st - base;
  float column = tf_stf_choose(w.x, u);
  float row = tf_stf_choose(w.y, u);
  ivec2 i = ivec2(base + vec2(column, row));
  return texelFetch(t, ivec2(tf_wrap(i.x, size.x, wrap), tf_wrap(i.y, size.y, wrap)), level);
}

/// The level trilinear filtering at lambda would blend, drawn with its blend weight: floor(lambda)
/// + 1 with probability fract(lambda), floor(lambda) otherwise (u remapped); 0 when magnified (and
/// for NaN), the last level at and past the end of the chain.
int tf_stf_level(float lambda, int level_count, inout float u) {
  int q = max(level_count - 1, 0);
  if (!(lambda > 0.0)) return 0;
  float l = min(lambda, float(q));
  float d0 = floor(l);
  int level = int(d0) + int(tf_stf_choose(l - d0, u));
  return min(level, q);
}

/// Stochastic trilinear at lambda: a level with its blend weight, then stf-bilinear in it, all
/// from the one number u. Reads 1 texel.
vec4 tf_stf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap, float u) {
  int level = tf_stf_level(lambda, textureQueryLevels(t), u);
  return tf_stf_bilinear(t, uv, level, wrap, u);
}

/// Stochastic trilinear with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_stf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, float u) {
  return tf_stf_trilinear_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap, u);
}

#endif // TF_STF_GLSL

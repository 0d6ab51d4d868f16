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
// use: int tf_stf_choose4(vec4 w, inout float u)                    // one of 4 with weights w
// use: vec4 tf_stf_bspline_weights(float t)                         // cubic B-spline at t
// use: vec4 tf_stf_bicubic(sampler2D t, vec2 uv, int level, int wrap, float u)   // 1 texel
// use: vec2 tf_stf_ewa_offset(vec4 conic, vec2 u)                   // a point of EWA's Gaussian
// use: vec4 tf_stf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso, int wrap,
//            vec2 u, out float lod)                                 // 1 texel
//
// u: ONE number in [0, 1) per pixel and frame (tf_noise(..., 1).x); two for stf-ewa's 2D point. Each decision (a level, then
// a column, then a row) takes it by inverse-CDF sampling with remapping (tf_stf_choose), so the
// texel is the inverse CDF of u over the 4 or 8 weights and a low-discrepancy u over frames
// averages them with an error of about 1 / N. lambda: D with any bias; wrap: TF_WRAP_*.
//
// options (#define before the first texfilter #include):
//   those of texfilter/ewa.glsl (TF_EWA_ALPHA, TF_EWA_RADIUS: the ellipse stf-ewa samples).
//
// formula: choose: 1 if u < p, and u becomes u / p, else (u - p) / (1 - p). bilinear: st =
//   uv * size - 0.5, i0 = floor(st), w = fract(st); per axis i0 + 1 with probability w (the
//   bilinear weight), so each of the 4 texels is drawn with its weight. trilinear: lambda <= 0:
//   level 0; else d0 + 1 with probability fract(lambda) (clamped to the chain), else d0; then
//   bilinear there. bicubic: per axis texel i0 - 1 .. i0 + 2 with its cubic B-spline weight
//   ((1-t)^3, 3t^3 - 6t^2 + 4, -3t^3 + 3t^2 + 3t + 1, t^3) / 6, t = fract(st) (magnification).
//   ewa: texfilter/ewa.glsl's clamped ellipse, level log2(minor) (one of the two with its blend
//   weight) and level conic (A, B, C, F); EWA's weight exp(-alpha Q / F), Q <= F, is the normal
//   of covariance [[C, -B/2], [-B/2, A]] / (2 alpha) cut at Mahalanobis radius^2 2 alpha: d = L z,
//   L L^T = that covariance minus 1/12 per axis (the nearest texel's box adds it back),
//   |z|^2 = -2 ln(1 - u (1 - e^-alpha)), angle 2 pi u'; then the nearest texel of uv * size + d.
//   E[texel] = tf_bilinear, tf_trilinear_lambda, the B-spline: unbiased; stf-ewa's is the
//   Gaussian's mass per texel cell, close to tf_ewa's weights at texel centres, not equal.
//
// requires: GLSL 430, GLSL ES none (textureQueryLevels)
//
// cite: M. Pharr, B. Wronski, M. Salvi, M. Fajardo, "Filtering After Shading With Stochastic
//   Texture Filtering" (HPG 2024); M. Pharr, W. Jakob, G. Humphreys, "Physically Based
//   Rendering" 4th ed. (SampleDiscrete's remapped sample); P. Heckbert, "Fundamentals of Texture
//   Mapping and Image Warping" (MS thesis, UC Berkeley 1989). More: docs/stochastic.md.
#ifndef TF_STF_GLSL
#define TF_STF_GLSL

#include "texfilter/bilinear.glsl"
#include "texfilter/lod.glsl"
#include "texfilter/ewa.glsl" // stf-ewa: the ellipse, its clamp, level conics, TF_EWA_* options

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

/// Picks one of four outcomes with probabilities w (summing to 1) by inverse CDF, remapping u.
int tf_stf_choose4(vec4 w, inout float u) {
  if (tf_stf_choose(w.x, u) > 0.0) return 0;
  float rest = 1.0 - w.x;
  if (tf_stf_choose(rest > 0.0 ? w.y / rest : 1.0, u) > 0.0) return 1;
  rest -= w.y;
  return tf_stf_choose(rest > 0.0 ? w.z / rest : 1.0, u) > 0.0 ? 2 : 3;
}

/// The uniform cubic B-spline weights of the 4 texels around a point at fraction t in [0, 1)
/// past texel i0 (texels i0 - 1 .. i0 + 2).
vec4 tf_stf_bspline_weights(float t) {
  float t2 = t * t, t3 = t2 * t;
  return vec4((1.0 - t) * (1.0 - t) * (1.0 - t), 3.0 * t3 - 6.0 * t2 + 4.0, -3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0, t3) / 6.0;
}

/// Stochastic cubic B-spline on `level`: per axis one of the 4 texels with its B-spline weight,
/// all from u. Reads 1 texel.
vec4 tf_stf_bicubic(sampler2D t, vec2 uv, int level, int wrap, float u) {
  ivec2 size = tf_level_size(t, level);
  vec2 st = tf_texel_coord(uv * vec2(size) - 0.5);
  vec2 base = floor(st);
  vec2 f = st - base;
  int column = tf_stf_choose4(tf_stf_bspline_weights(f.x), u);
  int row = tf_stf_choose4(tf_stf_bspline_weights(f.y), u);
  ivec2 i = ivec2(base) + ivec2(column, row) - 1;
  return texelFetch(t, ivec2(tf_wrap(i.x, size.x, wrap), tf_wrap(i.y, size.y, wrap)), level);
}

/// A point of the EWA Gaussian of a level's conic (A, B, C, F) (texfilter/ewa.glsl), as an offset
/// in that level's texels: covariance Sigma = [[C, -B/2], [-B/2, A]] / (2 alpha) minus the
/// nearest-texel box's 1/12 texel^2 per axis, truncated where EWA's weight ends (r^2 = Q / F = 1).
/// u: two numbers in [0, 1).
vec2 tf_stf_ewa_offset(vec4 conic, vec2 u) {
  float alpha = float(TF_EWA_ALPHA);
  // A standard 2D normal z cut at |z|^2 = 2 alpha: |z|^2 by its inverse CDF, a uniform angle.
  float s = -2.0 * log(1.0 - u.x * (1.0 - exp(-alpha)));
  float angle = 6.28318530718 * u.y;
  vec2 z = sqrt(s) * vec2(cos(angle), sin(angle));
  // Cholesky factor of Sigma: d = L z has d^T Sigma^-1 d = |z|^2.
  float sxx = max(conic.z / (2.0 * alpha) - 1.0 / 12.0, 1e-6);
  float sxy = -0.25 * conic.y / alpha;
  float syy = max(conic.x / (2.0 * alpha) - 1.0 / 12.0, 1e-6);
  float l11 = sqrt(sxx);
  float l21 = sxy / l11;
  float l22 = sqrt(max(syy - l21 * l21, 0.0));
  return vec2(l11 * z.x, l21 * z.x + l22 * z.y);
}

/// Stochastic EWA: a level of the two around log2(minor axis) with its blend weight (u.x, then
/// remapped), a point from that level's EWA Gaussian (u.x, u.y), the nearest texel there. Reads 1
/// texel; lod = the (fractional) level EWA would blend at.
vec4 tf_stf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso, int wrap, vec2 u, out float lod) {
  uv = tf_reduce_uv(uv, wrap);
  vec2 base = vec2(textureSize(t, 0));
  vec4 axes = tf_ewa_footprint(duv_dx, duv_dy, base, max_aniso); // tf_ewa's ellipse
  int last = textureQueryLevels(t) - 1;
  lod = min(axes.w > 1.0 ? log2(axes.w) : 0.0, float(last));
  int l0 = int(floor(lod));
  int level = min(l0 + int(tf_stf_choose(lod - float(l0), u.x)), last);
  ivec2 size = tf_level_size(t, level);
  vec2 p = uv * vec2(size) + tf_stf_ewa_offset(tf_ewa_level_conic(axes, vec2(size) / base), u);
  ivec2 i = ivec2(floor(tf_texel_coord(p)));
  return texelFetch(t, ivec2(tf_wrap(i.x, size.x, wrap), tf_wrap(i.y, size.y, wrap)), level);
}

#endif // TF_STF_GLSL

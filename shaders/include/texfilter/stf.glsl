// texfilter/stf.glsl — stochastic texture filtering: instead of weighting several texels, read ONE
// texel per pixel, chosen at random with probability equal to its filter weight. The expected
// value is the deterministic filter; the noise is averaged away over frames (temporal
// accumulation, TAA) or over samples. Random numbers: texfilter/noise.glsl.
//
// use: float tf_stf_choose(float p, inout float u)                                // 1 with probability p
// use: vec4  tf_stf_bilinear(sampler2D t, vec2 uv, int level, int wrap, float u)    // 1 texel
// use: int   tf_stf_level(float lambda, int level_count, inout float u)              // level pick
// use: vec4  tf_stf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap, float u)
// use: vec4  tf_stf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, float u)
//
// uv normalized; level a valid level of t; wrap TF_WRAP_* (texfilter/bilinear.glsl); lambda the
// level of detail (texfilter/lod.glsl, bias added); u ONE number in [0, 1) per pixel and frame
// (white, R_d or blue noise: tf_noise(..., 1).x of texfilter/noise.glsl).
//
// One number is enough: each decision (a level, then a texel column, then a row) takes the next
// piece of u by inverse-CDF sampling with remapping (pbrt-v4, M. Pharr, W. Jakob, G. Humphreys,
// "Physically Based Rendering", 4th ed., SampleDiscrete's remapped sample): pick 1 if u < p and
// rescale u to [0, 1) within the piece chosen (u / p, or (u - p) / (1 - p)). The texel is then the
// inverse CDF of u over the filter's 4 or 8 weights, so a low-discrepancy u over frames (R1: the
// golden ratio sequence) averages the texels with an error of about 1 / N, not the ~ N^-2/3 of
// three separate numbers.
//
// Formulas (M. Pharr, B. Wronski, M. Salvi, M. Fajardo, "Filtering After Shading With Stochastic
// Texture Filtering", HPG 2024, sections 3 and 5; texel space as texfilter/bilinear.glsl):
//   stf-bilinear: st = uv * size - 0.5 (texel centres at integers), i0 = floor(st), w = fract(st);
//     per axis texel i0 + 1 with probability w (its bilinear weight), i0 otherwise; the axes are
//     independent, so each of the four texels is drawn with exactly its bilinear weight.
//   stf-trilinear: lambda <= 0: level 0; else d0 = floor(lambda), f = fract(lambda) (clamped to
//     the chain), level d0 + 1 with probability f, else d0: each level with its trilinear blend
//     weight; then stf-bilinear in that level.
//   E[texel] = the deterministic filter (tf_bilinear, tf_trilinear_lambda): unbiased.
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

// texfilter/stf.glsl — stochastic texture filtering: instead of weighting several texels, read ONE
// texel per pixel, chosen at random with probability equal to its filter weight. The expected
// value is the deterministic filter; the noise is averaged away over frames (temporal
// accumulation, TAA) or over samples. Random numbers: texfilter/noise.glsl.
//
// use: vec4 tf_stf_bilinear(sampler2D t, vec2 uv, int level, int wrap, vec2 u)       // 1 texel
// use: int  tf_stf_level(float lambda, int level_count, float u)                     // level pick
// use: vec4 tf_stf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap, vec3 u)
// use: vec4 tf_stf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, vec3 u)
//
// uv normalized; level a valid level of t; wrap TF_WRAP_* (texfilter/bilinear.glsl); lambda the
// level of detail (texfilter/lod.glsl, bias added); u independent numbers in [0, 1) (white, R_d or
// blue noise: tf_noise with dims 2 for bilinear, 3 for trilinear).
//
// Formulas (M. Pharr, B. Wronski, M. Salvi, M. Fajardo, "Filtering After Shading With Stochastic
// Texture Filtering", HPG 2024, sections 3 and 5; texel space as texfilter/bilinear.glsl):
//   stf-bilinear: st = uv * size - 0.5 (texel centres at integers), texel floor(st + u): per axis
//     texel i0 + 1 with probability P(u >= 1 - fract(st)) = fract(st) = its bilinear weight, i0
//     otherwise; the axes are independent, so each of the four texels is drawn with exactly its
//     bilinear weight (the jitter form of section 5: a uniform box jitter before nearest).
//   stf-trilinear: lambda <= 0: level 0; else d0 = floor(lambda), f = fract(lambda) (clamped to
//     the chain), level d0 + 1 if u.z < f else d0: each level with its trilinear blend weight;
//     then stf-bilinear in that level with u.xy.
//   E[texel] = the deterministic filter (tf_bilinear, tf_trilinear_lambda): unbiased.
#ifndef TF_STF_GLSL
#define TF_STF_GLSL

#include "texfilter/bilinear.glsl"
#include "texfilter/lod.glsl"

/// One texel of `level`, drawn with probability equal to its bilinear weight at uv. Reads 1 texel.
vec4 tf_stf_bilinear(sampler2D t, vec2 uv, int level, int wrap, vec2 u) {
  ivec2 size = tf_level_size(t, level);
  vec2 st = tf_texel_coord(uv * vec2(size) - 0.5);
  ivec2 i = ivec2(floor(st + u));
  return texelFetch(t, ivec2(tf_wrap(i.x, size.x, wrap), tf_wrap(i.y, size.y, wrap)), level);
}

/// The level trilinear filtering at lambda would blend, drawn with its blend weight: floor(lambda)
/// + 1 when u < fract(lambda), floor(lambda) otherwise; 0 when magnified (and for NaN), the last
/// level at and past the end of the chain.
int tf_stf_level(float lambda, int level_count, float u) {
  int q = max(level_count - 1, 0);
  if (!(lambda > 0.0)) return 0;
  float l = min(lambda, float(q));
  float d0 = floor(l);
  int level = int(d0) + (u < l - d0 ? 1 : 0);
  return min(level, q);
}

/// Stochastic trilinear at lambda: a level with its blend weight (u.z), then stf-bilinear in it
/// (u.xy). Reads 1 texel.
vec4 tf_stf_trilinear_lambda(sampler2D t, vec2 uv, float lambda, int wrap, vec3 u) {
  int level = tf_stf_level(lambda, textureQueryLevels(t), u.z);
  return tf_stf_bilinear(t, uv, level, wrap, u.xy);
}

/// Stochastic trilinear with D = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_stf_trilinear(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, vec3 u) {
  return tf_stf_trilinear_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))), wrap, u);
}

#endif // TF_STF_GLSL

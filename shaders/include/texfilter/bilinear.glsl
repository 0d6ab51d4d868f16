// texfilter/bilinear.glsl: nearest and bilinear reconstruction of one mip level by hand.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// texelFetch on one level, with the wrap modes applied in the shader (no sampler state), and
// the wrap and uv helpers the footprint filters (trilinear, ripmap, ewa) share.
//
// use: vec4 tf_nearest(sampler2D t, vec2 uv, int level [, int wrap])        // 1 texel
// use: vec4 tf_bilinear(sampler2D t, vec2 uv, int level [, int wrap])       // 4 texels
// use: int tf_wrap(int i, int n, int mode)                                  // mode: TF_WRAP_*
// use: ivec2 tf_wrap_pair(int i, int n, int mode)                      // (wrap(i), wrap(i + 1))
// use: int tf_wrap_next(int wrapped, int next, int n, int mode)             // row scans: no modulo
// use: ivec2 tf_level_size(sampler2D t, int level)                     // max(1, size0 >> level)
// use: vec2 tf_finite_clamp(vec2 v, float limit)                            // NaN -> 0, +-limit
// use: vec2 tf_reduce_uv(vec2 uv, int wrap)                            // finite, period-reduced
//
// uv is normalized (0..1 across the level); level must lie in [0, textureQueryLevels(t)).
// wrap: TF_WRAP_REPEAT (0), TF_WRAP_CLAMP (1) or TF_WRAP_MIRROR (2); without it TF_DEFAULT_WRAP.
// NaN or huge uv are made safe, so texelFetch never gets an out-of-range coordinate.
//
// options (#define before the first texfilter #include):
//   TF_DEFAULT_WRAP = TF_WRAP_REPEAT     wrap mode of every overload without a wrap argument
//
// formula: texel i covers [i, i + 1), centre i + 0.5; nearest: i = floor(u), u = uv.x * width;
//   bilinear: i0 = floor(u - 0.5), alpha = fract(u - 0.5), lerp(lerp(T00, T10, alpha),
//   lerp(T01, T11, alpha), beta); repeat: i mod n; clamp: clamp(i, 0, n - 1); mirror:
//   (n - 1) - mirror((i mod 2n) - n), mirror(a) = a >= 0 ? a : -(1 + a).
//
// requires: GLSL 130, GLSL ES 300 (texelFetch, integer operations)
//
// cite: Vulkan spec, "Texel Filtering" and "Wrapping Operation"; the lecture's "lerp twice
//   horizontally, once vertically". More: docs/snippets.md.
#ifndef TF_BILINEAR_GLSL
#define TF_BILINEAR_GLSL

#define TF_WRAP_REPEAT 0
#define TF_WRAP_CLAMP 1
#define TF_WRAP_MIRROR 2

#ifndef TF_DEFAULT_WRAP
#define TF_DEFAULT_WRAP TF_WRAP_REPEAT
#endif

/// i mod n in [0, n) for any sign of i, n > 0 (GLSL's % is undefined for negative operands).
/// The quotient comes from a float division (fast everywhere; integer division is not, e.g. on
/// CPUs' SIMD units) and one correction step makes the result exact for |i| < 2^24.
int tf_imod(int i, int n) {
  int r = i - n * int(floor(float(i) / float(n)));
  r += r < 0 ? n : 0;
  r -= r >= n ? n : 0;
  return r;
}

/// Spec "Wrapping Operation": maps texel index i into [0, n) for the given TF_WRAP_* mode.
/// Precondition: n > 0.
int tf_wrap(int i, int n, int mode) {
  if (mode == TF_WRAP_CLAMP) return clamp(i, 0, n - 1);
  if (mode == TF_WRAP_MIRROR) {
    int a = tf_imod(i, 2 * n) - n;
    return (n - 1) - (a >= 0 ? a : -(1 + a));
  }
  return tf_imod(i, n);
}

/// The wrapped pair (wrap(i), wrap(i + 1)) that a bilinear footprint needs, with one modulo for
/// repeat instead of two.
ivec2 tf_wrap_pair(int i, int n, int mode) {
  if (mode == TF_WRAP_REPEAT) {
    int i0 = tf_imod(i, n);
    return ivec2(i0, i0 + 1 == n ? 0 : i0 + 1);
  }
  if (mode == TF_WRAP_CLAMP) return clamp(ivec2(i, i + 1), 0, n - 1);
  return ivec2(tf_wrap(i, n, mode), tf_wrap(i + 1, n, mode));
}

/// Steps a scan along a row: given wrapped = tf_wrap(next - 1, n, mode), returns
/// tf_wrap(next, n, mode) without a modulo for repeat (what a loop over a footprint needs).
int tf_wrap_next(int wrapped, int next, int n, int mode) {
  if (mode == TF_WRAP_REPEAT) return wrapped + 1 == n ? 0 : wrapped + 1;
  return tf_wrap(next, n, mode);
}

/// Size of mip level `level` of a 2D texture: max(1, size0 >> level) (spec "Image Mip Level
/// Sizing"). Computed from level 0 rather than with textureSize(t, level): some implementations
/// evaluate a size query once per 2x2 quad, which is wrong when neighbouring pixels use
/// different levels (lavapipe 22.3 does: the manual filters then fetched wrong texels near
/// integer D with per-pixel derivatives).
ivec2 tf_level_size(sampler2D t, int level) {
  return max(textureSize(t, 0) >> level, ivec2(1));
}

/// v made finite and bounded: NaN components -> 0, the rest (+-Inf included) clamped to
/// [-limit, limit].
vec2 tf_finite_clamp(vec2 v, float limit) {
  v = mix(v, vec2(0.0), isnan(v));
  return clamp(v, vec2(-limit), vec2(limit));
}

/// Texel-space coordinate made safe for int conversion: NaN -> 0, clamped to +-2^24.
vec2 tf_texel_coord(vec2 st) {
  return tf_finite_clamp(st, 16777216.0);
}

/// uv made finite (NaN -> 0, clamped to +-16384) and reduced by the wrap mode's period: fract for
/// TF_WRAP_REPEAT, mod 2 for TF_WRAP_MIRROR, clamped to [-1, 2] for TF_WRAP_CLAMP (which needs no
/// more). Exact in the texel indices; keeps float precision for large uv.
vec2 tf_reduce_uv(vec2 uv, int wrap) {
  uv = tf_finite_clamp(uv, 16384.0);
  if (wrap == TF_WRAP_REPEAT) return fract(uv);
  if (wrap == TF_WRAP_MIRROR) return uv - 2.0 * floor(0.5 * uv);
  return clamp(uv, vec2(-1.0), vec2(2.0));
}

/// Nearest texel of `level` at uv: texel floor(uv * size), wrapped. Reads 1 texel.
vec4 tf_nearest(sampler2D t, vec2 uv, int level, int wrap) {
  ivec2 size = tf_level_size(t, level);
  ivec2 i = ivec2(floor(tf_texel_coord(uv * vec2(size))));
  return texelFetch(t, ivec2(tf_wrap(i.x, size.x, wrap), tf_wrap(i.y, size.y, wrap)), level);
}

vec4 tf_nearest(sampler2D t, vec2 uv, int level) {
  return tf_nearest(t, uv, level, TF_DEFAULT_WRAP);
}

/// Bilinear reconstruction of `level` at uv from its 4 nearest texel centres (i + 0.5): lerp twice
/// horizontally, once vertically. Reads 4 texels.
vec4 tf_bilinear(sampler2D t, vec2 uv, int level, int wrap) {
  ivec2 size = tf_level_size(t, level);
  // Texel space with centres at integers: st = uv * size - 0.5.
  vec2 st = tf_texel_coord(uv * vec2(size) - 0.5);
  vec2 base = floor(st);
  vec2 w = st - base; // alpha, beta
  ivec2 i0 = ivec2(base);
  ivec2 x = tf_wrap_pair(i0.x, size.x, wrap);
  ivec2 y = tf_wrap_pair(i0.y, size.y, wrap);
  vec4 t00 = texelFetch(t, ivec2(x.x, y.x), level);
  vec4 t10 = texelFetch(t, ivec2(x.y, y.x), level);
  vec4 t01 = texelFetch(t, ivec2(x.x, y.y), level);
  vec4 t11 = texelFetch(t, ivec2(x.y, y.y), level);
  // Lerp twice horizontally, once vertically.
  vec4 top = mix(t00, t10, w.x);
  vec4 bottom = mix(t01, t11, w.x);
  return mix(top, bottom, w.y);
}

vec4 tf_bilinear(sampler2D t, vec2 uv, int level) {
  return tf_bilinear(t, uv, level, TF_DEFAULT_WRAP);
}

#endif // TF_BILINEAR_GLSL

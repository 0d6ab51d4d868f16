// texfilter/ripmap.glsl: ripmap sampling by hand, separate x and y levels, quadrilinear.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// A ripmap stores every level (i, j) of size max(1, w >> i) x max(1, h >> j): a footprint long
// along u and short along v takes a coarse x level and a fine y level, so it does not overblur
// along v. Axis-aligned anisotropy only (4x the base image's memory); read with texelFetch from
// the classic atlas, level (i, j) at x = sum over i' < i of max(1, w >> i') (likewise y).
//
// use: vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size
//            [, int wrap [, out int texels, out vec2 level]])     // texels weighed, (x, y) level
// use: vec2 tf_ripmap_level(vec2 duv_dx, vec2 duv_dy, ivec2 base_size)      // the (x, y) level
// use: ivec2 tf_ripmap_offset(ivec2 base_size, ivec2 ij)               // atlas origin of (i, j)
//
// atlas: level 0 of a sampler2D holding the atlas, (2w - bitCount(w)) x (2h - bitCount(h))
// texels; base_size: (w, h), the image's size; wrap: TF_WRAP_* (texfilter/bilinear.glsl),
// default TF_DEFAULT_WRAP. Degenerate derivatives give level 0 or the last: a finite colour.
//
// options (#define before the first texfilter #include):
//   TF_RIPMAP_SRGB_BYTES = false    a bool expression (a specialization constant works): true
//        when the atlas holds sRGB-encoded bytes in a UNORM format; each texel is then decoded
//        with tf_srgb_to_linear (texfilter/srgb.glsl) before the blend
//
// formula: x level lx = clamp(log2(max(|du/dx|, |du/dy|) * w), 0, floor(log2 w)), y level
//   likewise from v and h; result = sum over i in {floor(lx), +1}, j in {floor(ly), +1} of
//   wx(i) wy(j) bilinear_ij(uv), wx = (1 - fract(lx), fract(lx)); each bilinear_ij wraps in its
//   level's own size, so no level bleeds into its neighbours. Atlas origin along x of level i:
//   2 (w - (w >> i)) - bitCount(w) + bitCount(w >> i).
//
// requires: GLSL 400, GLSL ES 310 (bitCount, findMSB)
//
// cite: L. Williams, "Pyramidal Parametrics" (SIGGRAPH 1983), per axis; J. McCormack et al.,
//   "Feline: Fast Elliptical Lines for Anisotropic Texture Mapping" (SIGGRAPH 1999) on its
//   limits. More: docs/snippets.md.
#ifndef TF_RIPMAP_GLSL
#define TF_RIPMAP_GLSL

#include "texfilter/bilinear.glsl" // tf_wrap_pair, TF_WRAP_*, tf_reduce_uv
#include "texfilter/srgb.glsl"     // tf_srgb_to_linear (TF_RIPMAP_SRGB_BYTES)

#ifndef TF_RIPMAP_SRGB_BYTES
#define TF_RIPMAP_SRGB_BYTES false
#endif

/// Atlas origin along one axis of level i of a base size n (i in [0, floor(log2 n)], see the
/// header): the sum of max(1, n >> i') over i' < i.
int tf_ripmap_origin(int n, int i) {
  return 2 * (n - (n >> i)) - bitCount(n) + bitCount(n >> i);
}

/// Atlas origin of level (i, j); i and j must lie in [0, floor(log2 size)] (see the header).
ivec2 tf_ripmap_offset(ivec2 base_size, ivec2 ij) {
  ivec2 n = max(base_size, ivec2(1));
  return ivec2(tf_ripmap_origin(n.x, ij.x), tf_ripmap_origin(n.y, ij.y));
}

/// The (x, y) ripmap level of a footprint: log2 of its texel extent along u and along v, clamped
/// to [0, last level] per axis. NaN / Inf / 0 derivatives give a finite level.
vec2 tf_ripmap_level(vec2 duv_dx, vec2 duv_dy, ivec2 base_size) {
  ivec2 n = max(base_size, ivec2(1));
  vec2 last = vec2(findMSB(n));
  // Compute the footprint's texel extent along each axis
  vec2 extent = max(abs(duv_dx), abs(duv_dy)) * vec2(n);
  // log2 of the extent; the comparisons are false for NaN, so NaN becomes level 0
  vec2 level;
  level.x = extent.x > 1.0 ? log2(min(extent.x, 1e30)) : 0.0;
  level.y = extent.y > 1.0 ? log2(min(extent.y, 1e30)) : 0.0;
  return min(level, last);
}

/// One axis of a level's bilinear footprint: the two wrapped atlas coordinates along that axis
/// (the level's own size, plus the level's atlas origin) in xy and the lerp fraction in z.
/// n: the base size along the axis, i: the level, c: uv along the axis (in [0, 1) for repeat).
vec3 tf_ripmap_axis(float c, int n, int i, int wrap) {
  int size = max(n >> i, 1);
  int origin = tf_ripmap_origin(n, i);
  float st = c * float(size) - 0.5;
  float fl = floor(st);
  int i0 = int(fl);
  ivec2 pair;
  if (wrap == TF_WRAP_REPEAT) // c is in [0, 1) here, so i0 is in [-1, size - 1]: no modulo needed
    pair = ivec2(i0 < 0 ? size - 1 : i0, i0 + 1 >= size ? 0 : i0 + 1);
  else
    pair = tf_wrap_pair(i0, size, wrap);
  return vec3(vec2(pair + origin), st - fl);
}

/// One atlas texel in linear space (decoded here when the atlas holds sRGB bytes).
vec4 tf_ripmap_texel(sampler2D atlas, ivec2 p) {
  vec4 c = texelFetch(atlas, p, 0);
  return TF_RIPMAP_SRGB_BYTES ? tf_srgb_to_linear(c) : c;
}

/// Bilinear filtering of one level from its two axes (tf_ripmap_axis): 4 texelFetch.
vec4 tf_ripmap_fetch(sampler2D atlas, vec3 ax, vec3 ay) {
  ivec2 x = ivec2(ax.xy), y = ivec2(ay.xy);
  vec4 t00 = tf_ripmap_texel(atlas, ivec2(x.x, y.x));
  vec4 t10 = tf_ripmap_texel(atlas, ivec2(x.y, y.x));
  vec4 t01 = tf_ripmap_texel(atlas, ivec2(x.x, y.y));
  vec4 t11 = tf_ripmap_texel(atlas, ivec2(x.y, y.y));
  return mix(mix(t00, t10, ax.z), mix(t01, t11, ax.z), ay.z);
}

/// Ripmap sampling of the atlas at uv (see the header): quadrilinear over the four levels around
/// the footprint's (x, y) level. texels: those of non-zero weight (all 16 are fetched); level:
/// the (x, y) level.
vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap,
               out int texels, out vec2 level) {
  ivec2 n = max(base_size, ivec2(1));
  ivec2 last = findMSB(n);
  // Keep uv finite and small: NaN -> 0; repeat / mirror reduced by their period (exact in the
  // texel indices, and it keeps float precision for large uv); clamp needs no more than [-1, 2].
  uv = tf_reduce_uv(uv, wrap);

  // Choose the x level from the extent along u and the y level from the extent along v
  level = tf_ripmap_level(duv_dx, duv_dy, n);
  ivec2 i0 = ivec2(floor(level));
  vec2 f = level - vec2(i0);
  ivec2 i1 = min(i0 + 1, last);

  // Blend the four neighbouring levels (quadrilinear). Each axis's coordinates are shared by the
  // two levels that use it; all four fetched in uniform control flow (a zero weight adds nothing,
  // and only levels of non-zero weight are counted).
  vec3 x0 = tf_ripmap_axis(uv.x, n.x, i0.x, wrap), x1 = tf_ripmap_axis(uv.x, n.x, i1.x, wrap);
  vec3 y0 = tf_ripmap_axis(uv.y, n.y, i0.y, wrap), y1 = tf_ripmap_axis(uv.y, n.y, i1.y, wrap);
  vec4 w = vec4((1.0 - f.x) * (1.0 - f.y), f.x * (1.0 - f.y), (1.0 - f.x) * f.y, f.x * f.y);
  vec4 sum = w.x * tf_ripmap_fetch(atlas, x0, y0) + w.y * tf_ripmap_fetch(atlas, x1, y0) +
             w.z * tf_ripmap_fetch(atlas, x0, y1) + w.w * tf_ripmap_fetch(atlas, x1, y1);
  texels = 4 * ((w.x > 0.0 ? 1 : 0) + (w.y > 0.0 ? 1 : 0) + (w.z > 0.0 ? 1 : 0) + (w.w > 0.0 ? 1 : 0));
  return sum;
}

vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size, int wrap) {
  int texels;
  vec2 level;
  return tf_ripmap(atlas, uv, duv_dx, duv_dy, base_size, wrap, texels, level);
}

vec4 tf_ripmap(sampler2D atlas, vec2 uv, vec2 duv_dx, vec2 duv_dy, ivec2 base_size) {
  return tf_ripmap(atlas, uv, duv_dx, duv_dy, base_size, TF_DEFAULT_WRAP);
}

#endif // TF_RIPMAP_GLSL

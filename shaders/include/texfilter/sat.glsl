// texfilter/sat.glsl: box filtering from a summed-area table, the footprint's bounding box.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// A summed-area table S holds at (x, y) the sum of every texel left of x and above y, so the sum
// over any axis-aligned rectangle is four reads, whatever its size: the box filter over the
// bounding rectangle of the pixel's footprint. Exact for axis-aligned rectangular footprints (a
// plane seen straight on or toward a horizon along an axis); a rotated footprint's bounding box
// is larger than the footprint, so it over-blurs there. The table is integer: the sums are exact.
//
// use: vec4 tf_sat(usampler2D table, vec2 uv, vec2 duv_dx, vec2 duv_dy [, int wrap [, out int texels]])
// use: vec4 tf_sat_box(usampler2D table, vec2 lo, vec2 hi, int wrap [, out int pieces]) // derivative-free
// use: uint tf_sat_scale(ivec2 size)                      // the table's quantisation scale
//
// table: level 0 of a usampler2D, (w + 1) x (h + 1) texels (RGBA32UI) for a w x h texture:
// S(x, y) = sum over x' < x, y' < y of q(x', y'), q = round(clamp(linear, 0, 1) * tf_sat_scale),
// row 0 and column 0 zero. Build it with prefix sums over rows, then columns (texfilter's own:
// shaders/sat_build.comp). lo, hi: the box in texels (texel i covers [i, i + 1)); wrap: TF_WRAP_*
// (texfilter/bilinear.glsl), default TF_DEFAULT_WRAP. Degenerate derivatives give the 1-texel box:
// a finite colour.
//
// options (#define before the first texfilter #include):
//   those of texfilter/bilinear.glsl, which this file includes.
//
// formula: half-extent e = clamp(0.5 (|du/dx| + |du/dy|) w, 0.5, w / 2) texels (likewise v, h);
//   the box [uv w - e, uv w + e] (at least 1 texel: under magnification it is bilinear; at most one
//   period). S is read at fractional corners bilinearly (the box moves smoothly): along one axis
//   S(p) = S(X) + f (S(X + 1) - S(X)), X = clamp(floor(p), 0, w - 1), f = p - X, so
//   S(q) - S(p) = [X0, X1) + f1 [X1, X1 + 1) - f0 [X0, X0 + 1): three integer ranges per axis, nine
//   integer rectangles in all, each summed in uint from four of the 16 texels S(X0 .. X0 + 1,
//   X1 .. X1 + 1 ; Y0 .. Y0 + 1, Y1 .. Y1 + 1) before it becomes float. Average = sum / (scale
//   * area).
//   Wrap: repeat splits the box at the seam into the pieces on each side (up to 2 x 2 pieces, 16
//   reads each); mirror likewise, the mirrored piece reflected; clamp extrapolates the edge cells
//   (f outside [0, 1]), which is the edge texels repeated (CLAMP_TO_EDGE).
//   Exactness: tf_sat_scale = min(65535, floor((2^32 - 1) / (w h))), so S <= 2^32 - 1: no sum
//   overflows, every integer rectangle's sum is exact; 8-bit precision (scale >= 255) up to
//   (2^32 - 1) / 255 = 16843009 texels (4104 x 4104). The only rounding is the quantisation of
//   each linear texel (<= 0.5 / scale) and the final float weighting (a few 2^-24 relative).
//
// requires: GLSL 130, GLSL ES 300 (usampler2D, texelFetch, unsigned integers)
//
// cite: F. Crow, "Summed-Area Tables for Texture Mapping" (SIGGRAPH 1984), sec. 3; J. Hensley et
//   al., "Fast Summed-Area Table Generation and its Applications" (Eurographics 2005) on building
//   it on the GPU and on precision. More: docs/snippets.md.
#ifndef TF_SAT_GLSL
#define TF_SAT_GLSL

#include "texfilter/bilinear.glsl" // TF_WRAP_*, tf_reduce_uv, tf_finite_clamp

#ifdef GL_ES
precision highp usampler2D; // GLSL ES has no default precision for it (the table needs 32 bits)
#endif

/// The quantisation scale of a w x h texture's table: min(65535, floor((2^32 - 1) / (w h))).
uint tf_sat_scale(ivec2 size) {
  uint texels = uint(max(size.x, 1)) * uint(max(size.y, 1));
  return min(65535u, 0xFFFFFFFFu / texels);
}

/// The texture's size: the table's less its zero row and column.
ivec2 tf_sat_size(usampler2D table) {
  return max(textureSize(table, 0) - 1, ivec2(1));
}

/// Row y of the table over the three x ranges of a piece whose corners lie in the cells x.x and
/// x.y (see the header): S(x.y) - S(x.x), S(x.y + 1) - S(x.y), S(x.x + 1) - S(x.x). 4 texelFetch;
/// the differences are exact in uint (they wrap, and what they stand for is < 2^32).
void tf_sat_row(usampler2D table, ivec2 x, int y, out uvec4 r0, out uvec4 r1, out uvec4 r2) {
  uvec4 a = texelFetch(table, ivec2(x.x, y), 0), b = texelFetch(table, ivec2(x.x + 1, y), 0);
  uvec4 c = texelFetch(table, ivec2(x.y, y), 0), d = texelFetch(table, ivec2(x.y + 1, y), 0);
  r0 = c - a;
  r1 = d - c;
  r2 = b - a;
}

/// The three x ranges between two rows (hi - lo: integer rectangles, exact in uint), then float,
/// weighted by wx.
vec4 tf_sat_span(vec3 wx, uvec4 lo0, uvec4 lo1, uvec4 lo2, uvec4 hi0, uvec4 hi1, uvec4 hi2) {
  return wx.x * vec4(hi0 - lo0) + wx.y * vec4(hi1 - lo1) + wx.z * vec4(hi2 - lo2);
}

/// The sum over the piece [p, q] (texels; q >= p) of the table's bilinearly interpolated texture:
/// the nine integer rectangles of the header, from 16 texelFetch (rows Y0, Y0 + 1, Y1, Y1 + 1).
/// n: the texture's size.
vec4 tf_sat_piece(usampler2D table, vec2 p, vec2 q, ivec2 n) {
  ivec2 c0 = clamp(ivec2(floor(p)), ivec2(0), n - 1), c1 = clamp(ivec2(floor(q)), ivec2(0), n - 1);
  vec2 f0 = p - vec2(c0), f1 = q - vec2(c1);
  vec3 wx = vec3(1.0, f1.x, -f0.x);
  ivec2 x = ivec2(c0.x, c1.x);
  uvec4 u0, u1, u2, v0, v1, v2, s0, s1, s2, t0, t1, t2; // rows Y0, Y0 + 1, Y1, Y1 + 1
  tf_sat_row(table, x, c0.y, u0, u1, u2);
  tf_sat_row(table, x, c0.y + 1, v0, v1, v2);
  tf_sat_row(table, x, c1.y, s0, s1, s2);
  tf_sat_row(table, x, c1.y + 1, t0, t1, t2);
  vec4 rows = tf_sat_span(wx, u0, u1, u2, s0, s1, s2);  // [Y0, Y1)
  vec4 last = tf_sat_span(wx, s0, s1, s2, t0, t1, t2);  // [Y1, Y1 + 1), weight f1.y
  vec4 first = tf_sat_span(wx, u0, u1, u2, v0, v1, v2); // [Y0, Y0 + 1), weight -f0.y
  return rows + f1.y * last - f0.y * first;
}

/// One axis of a box [a, a + w] (texels, 0 < w <= n) cut into its pieces inside one period:
/// xy the first piece, zw the second (zw = (0, 0): none). Repeat: cut at the seam; mirror: cut
/// at the reflection, the reflected part mapped back; clamp: one piece as it is.
vec4 tf_sat_split(float a, float w, int n, int wrap) {
  float fn = float(n);
  if (wrap == TF_WRAP_REPEAT) {
    float s = a - fn * floor(a / fn), e = s + w;
    return e <= fn ? vec4(s, e, 0.0, 0.0) : vec4(s, fn, 0.0, e - fn);
  }
  if (wrap == TF_WRAP_MIRROR) {
    float s = a - 2.0 * fn * floor(a / (2.0 * fn)), e = s + w;
    if (s < fn) return e <= fn ? vec4(s, e, 0.0, 0.0) : vec4(s, fn, 2.0 * fn - e, fn);
    return e <= 2.0 * fn ? vec4(2.0 * fn - e, 2.0 * fn - s, 0.0, 0.0) : vec4(0.0, 2.0 * fn - s, 0.0, e - 2.0 * fn);
  }
  return vec4(a, a + w, 0.0, 0.0);
}

/// The average over the box [lo, hi] (texels, hi > lo, at most one period wide) with the wrap
/// mode's pieces (see the header); pieces: how many (1..4, 16 texels each).
vec4 tf_sat_box(usampler2D table, vec2 lo, vec2 hi, int wrap, out int pieces) {
  ivec2 n = tf_sat_size(table);
  vec2 w = min(hi - lo, vec2(n));
  vec4 sx = tf_sat_split(lo.x, w.x, n.x, wrap), sy = tf_sat_split(lo.y, w.y, n.y, wrap);
  bool x2 = sx.w > sx.z, y2 = sy.w > sy.z;
  vec4 sum = tf_sat_piece(table, vec2(sx.x, sy.x), vec2(sx.y, sy.y), n);
  if (x2) sum += tf_sat_piece(table, vec2(sx.z, sy.x), vec2(sx.w, sy.y), n);
  if (y2) sum += tf_sat_piece(table, vec2(sx.x, sy.z), vec2(sx.y, sy.w), n);
  if (x2 && y2) sum += tf_sat_piece(table, vec2(sx.z, sy.z), vec2(sx.w, sy.w), n);
  pieces = 1 + (x2 ? 1 : 0) + (y2 ? 1 : 0) + (x2 && y2 ? 1 : 0);
  return sum / (float(tf_sat_scale(n)) * w.x * w.y);
}

vec4 tf_sat_box(usampler2D table, vec2 lo, vec2 hi, int wrap) {
  int pieces;
  return tf_sat_box(table, lo, hi, wrap, pieces);
}

/// The box filter over the bounding rectangle of the pixel's footprint (see the header).
/// texels: those read (16 per piece).
vec4 tf_sat(usampler2D table, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, out int texels) {
  ivec2 n = tf_sat_size(table);
  uv = tf_reduce_uv(uv, wrap);
  // Half-extent in texels; NaN / Inf derivatives become the smallest box, a huge one one period.
  vec2 e = tf_finite_clamp(0.5 * (abs(duv_dx) + abs(duv_dy)) * vec2(n), 1e30);
  e = clamp(e, vec2(0.5), 0.5 * vec2(n));
  vec2 c = uv * vec2(n);
  int pieces;
  vec4 color = tf_sat_box(table, c - e, c + e, wrap, pieces);
  texels = 16 * pieces;
  return color;
}

vec4 tf_sat(usampler2D table, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  int texels;
  return tf_sat(table, uv, duv_dx, duv_dy, wrap, texels);
}

vec4 tf_sat(usampler2D table, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_sat(table, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

#endif // TF_SAT_GLSL

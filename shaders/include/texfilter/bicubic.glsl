// texfilter/bicubic.glsl: bicubic magnification, cubic B-spline and Catmull-Rom.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// The two cubic filters of Mitchell and Netravali's family that matter for magnification: the
// B-spline (smooth, never overshoots, blurs; what OpenImageIO's InterpBicubic uses) and
// Catmull-Rom (interpolates the texels, overshoots at edges). Exact from 16 texelFetch with the
// wrap in the shader, or fast from bilinear taps through t's LINEAR sampler (4 for the B-spline,
// 9 for Catmull-Rom); smart-bicubic blends into trilinear over D in [0, 1] (one filter for both).
//
// use: vec4 tf_bicubic_exact(sampler2D t, vec2 uv, int level [, int wrap])          // 16 texelFetch
// use: vec4 tf_catmull_rom_exact(sampler2D t, vec2 uv, int level [, int wrap])      // 16 texelFetch
// use: vec4 tf_bicubic_bspline(sampler2D t, vec2 uv [, vec2 size, float level])     // 4 textureLod
// use: vec4 tf_catmull_rom_bilinear(sampler2D t, vec2 uv [, vec2 size, float level]) // 9 textureLod
// use: vec4 tf_smart_bicubic(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy)
// use: vec4 tf_smart_bicubic_lambda(sampler2D t, vec2 uv, float lambda)
// use: vec4 tf_cubic_weights(float a, float b, float c)        // Mitchell-Netravali (B, C) weights
// use: vec4 tf_bspline_weights(float a)                        // B = 1, C = 0
// use: vec4 tf_catmull_rom_weights(float a)                    // B = 0, C = 1/2
//
// level: a level of t (exact forms: int; tap forms: an integer-valued LOD, default 0) and size
// its size in texels (default textureSize(t, 0)); wrap: TF_WRAP_* (texfilter/bilinear.glsl),
// default TF_DEFAULT_WRAP; the tap forms use the sampler's address mode and need LINEAR filters,
// smart-bicubic also mipmapMode LINEAR. Only explicit LODs: all of it works in compute shaders.
//
// options (#define before the first texfilter #include):
//   those of texfilter/lod.glsl and texfilter/bilinear.glsl, which this file includes.
//
// formula: s = uv * size - 0.5, i = floor(s), a = s - i; texels i-1 .. i+2 weighted by the kernel
//   at distances 1 + a, a, 1 - a, 2 - a, separably. 6 k(d) = (12 - 9B - 6C) d^3 +
//   (-18 + 12B + 6C) d^2 + (6 - 2B) for d < 1, (-B - 6C) d^3 + (6B + 30C) d^2 + (-12B - 48C) d +
//   (8B + 24C) for 1 <= d < 2. 4 taps: per axis g0 = w0 + w1 at i - 1 + w1 / g0, g1 = w2 + w3 at
//   i + 1 + w3 / g1. 9 taps: w0 at i - 1, w1 + w2 at i + w2 / (w1 + w2), w3 at i + 2.
//   smart: lerp(bicubic, textureLod(t, uv, lambda), clamp(lambda, 0, 1)).
//
// requires: GLSL 330, GLSL ES 300 (floatBitsToInt, through texfilter/lod.glsl)
//
// cite: D. Mitchell, A. Netravali, "Reconstruction Filters in Computer Graphics" (SIGGRAPH 1988),
//   eq. 8; C. Sigg, M. Hadwiger, "Fast Third-Order Texture Filtering" (GPU Gems 2, ch. 20);
//   E. Catmull, R. Rom, "A Class of Local Interpolating Splines" (1974). More: docs/snippets.md.
#ifndef TF_BICUBIC_GLSL
#define TF_BICUBIC_GLSL

#include "texfilter/lod.glsl"
#include "texfilter/bilinear.glsl"

/// Mitchell-Netravali weights (B, C) of the texels at distances 1 + a, a, 1 - a, 2 - a from the
/// sample (a = fract of the texel-space coordinate, see the header); they sum to 1.
vec4 tf_cubic_weights(float a, float b, float c) {
  vec4 d = vec4(1.0 + a, a, 1.0 - a, 2.0 - a);
  // Inner piece (d < 1) for the middle pair, outer piece (1 <= d < 2) for the outer pair.
  vec4 inner = ((12.0 - 9.0 * b - 6.0 * c) * d + (-18.0 + 12.0 * b + 6.0 * c)) * d * d + (6.0 - 2.0 * b);
  vec4 outer = (((-b - 6.0 * c) * d + (6.0 * b + 30.0 * c)) * d + (-12.0 * b - 48.0 * c)) * d + (8.0 * b + 24.0 * c);
  return vec4(outer.x, inner.y, inner.z, outer.w) * (1.0 / 6.0);
}

/// Cubic B-spline weights (B = 1, C = 0): (1 - a)^3 / 6, (3a^3 - 6a^2 + 4) / 6,
/// (-3a^3 + 3a^2 + 3a + 1) / 6, a^3 / 6.
vec4 tf_bspline_weights(float a) {
  return tf_cubic_weights(a, 1.0, 0.0);
}

/// Catmull-Rom weights (B = 0, C = 1/2): (-a^3 + 2a^2 - a) / 2, (3a^3 - 5a^2 + 2) / 2,
/// (-3a^3 + 4a^2 + a) / 2, (a^3 - a^2) / 2.
vec4 tf_catmull_rom_weights(float a) {
  return tf_cubic_weights(a, 0.0, 0.5);
}

/// The 4 x 4 texels around uv on `level` weighted by wx (columns i-1..i+2) and wy (rows), wrap in
/// the shader. base: i, j (floor of the texel-space coordinate). 16 texelFetch.
vec4 tf_cubic_fetch16(sampler2D t, ivec2 base, ivec2 size, int level, int wrap, vec4 wx, vec4 wy) {
  ivec4 xs = ivec4(tf_wrap(base.x - 1, size.x, wrap), tf_wrap(base.x, size.x, wrap),
                   tf_wrap(base.x + 1, size.x, wrap), tf_wrap(base.x + 2, size.x, wrap));
  vec4 sum = vec4(0.0);
  for (int r = 0; r < 4; ++r) {
    int y = tf_wrap(base.y - 1 + r, size.y, wrap);
    vec4 row = wx.x * texelFetch(t, ivec2(xs.x, y), level) + wx.y * texelFetch(t, ivec2(xs.y, y), level)
             + wx.z * texelFetch(t, ivec2(xs.z, y), level) + wx.w * texelFetch(t, ivec2(xs.w, y), level);
    sum += wy[r] * row;
  }
  return sum;
}

/// Texel-space coordinate of uv with centres at integers, split into floor and fraction.
void tf_cubic_split(vec2 uv, vec2 size, out vec2 base, out vec2 a) {
  vec2 s = tf_texel_coord(uv * size - 0.5);
  base = floor(s);
  a = s - base;
}

/// Cubic B-spline on `level` from 16 texelFetch (the reference form).
vec4 tf_bicubic_exact(sampler2D t, vec2 uv, int level, int wrap) {
  ivec2 size = tf_level_size(t, level);
  vec2 base, a;
  tf_cubic_split(uv, vec2(size), base, a);
  return tf_cubic_fetch16(t, ivec2(base), size, level, wrap, tf_bspline_weights(a.x), tf_bspline_weights(a.y));
}

vec4 tf_bicubic_exact(sampler2D t, vec2 uv, int level) {
  return tf_bicubic_exact(t, uv, level, TF_DEFAULT_WRAP);
}

/// Catmull-Rom on `level` from 16 texelFetch.
vec4 tf_catmull_rom_exact(sampler2D t, vec2 uv, int level, int wrap) {
  ivec2 size = tf_level_size(t, level);
  vec2 base, a;
  tf_cubic_split(uv, vec2(size), base, a);
  return tf_cubic_fetch16(t, ivec2(base), size, level, wrap, tf_catmull_rom_weights(a.x),
                          tf_catmull_rom_weights(a.y));
}

vec4 tf_catmull_rom_exact(sampler2D t, vec2 uv, int level) {
  return tf_catmull_rom_exact(t, uv, level, TF_DEFAULT_WRAP);
}

/// Cubic B-spline from 4 bilinear taps (Sigg and Hadwiger; see the header). The sampler must
/// filter LINEAR; it applies its own wrap mode.
vec4 tf_bicubic_bspline(sampler2D t, vec2 uv, vec2 size, float level) {
  vec2 base, a;
  tf_cubic_split(uv, size, base, a);
  vec4 wx = tf_bspline_weights(a.x), wy = tf_bspline_weights(a.y);
  vec2 g0 = vec2(wx.x + wx.y, wy.x + wy.y);
  vec2 g1 = vec2(wx.z + wx.w, wy.z + wy.w);
  // Tap positions in texel space (centres at integers), back to uv: + 0.5, / size.
  vec2 inv = 1.0 / size;
  vec2 p0 = (base - 0.5 + vec2(wx.y, wy.y) / g0) * inv;
  vec2 p1 = (base + 1.5 + vec2(wx.w, wy.w) / g1) * inv;
  return g0.y * (g0.x * textureLod(t, p0, level) + g1.x * textureLod(t, vec2(p1.x, p0.y), level))
       + g1.y * (g0.x * textureLod(t, vec2(p0.x, p1.y), level) + g1.x * textureLod(t, p1, level));
}

vec4 tf_bicubic_bspline(sampler2D t, vec2 uv) {
  return tf_bicubic_bspline(t, uv, vec2(textureSize(t, 0)), 0.0);
}

/// Catmull-Rom from 9 bilinear taps (see the header). The sampler must filter LINEAR.
vec4 tf_catmull_rom_bilinear(sampler2D t, vec2 uv, vec2 size, float level) {
  vec2 base, a;
  tf_cubic_split(uv, size, base, a);
  vec4 wx = tf_catmull_rom_weights(a.x), wy = tf_catmull_rom_weights(a.y);
  vec2 inv = 1.0 / size;
  // Per axis: weights (w0, w1 + w2, w3) at texel-space positions (i - 1, i + w2 / (w1 + w2), i + 2).
  vec3 gx = vec3(wx.x, wx.y + wx.z, wx.w), gy = vec3(wy.x, wy.y + wy.z, wy.w);
  vec3 px = (base.x + vec3(-0.5, 0.5 + wx.z / gx.y, 2.5)) * inv.x;
  vec3 py = (base.y + vec3(-0.5, 0.5 + wy.z / gy.y, 2.5)) * inv.y;
  vec4 sum = vec4(0.0);
  for (int r = 0; r < 3; ++r) {
    vec4 row = gx.x * textureLod(t, vec2(px.x, py[r]), level) + gx.y * textureLod(t, vec2(px.y, py[r]), level)
             + gx.z * textureLod(t, vec2(px.z, py[r]), level);
    sum += gy[r] * row;
  }
  return sum;
}

vec4 tf_catmull_rom_bilinear(sampler2D t, vec2 uv) {
  return tf_catmull_rom_bilinear(t, uv, vec2(textureSize(t, 0)), 0.0);
}

/// smart-bicubic at level of detail lambda (see the header): the B-spline of level 0 when
/// magnifying, trilinear (textureLod) from lambda = 1 on, lerped in between. The sampler must be
/// LINEAR with mipmapMode LINEAR. 4 taps, 5 while blending, 1 beyond.
vec4 tf_smart_bicubic_lambda(sampler2D t, vec2 uv, float lambda) {
  if (lambda >= 1.0) return textureLod(t, uv, lambda);
  vec4 cubic = tf_bicubic_bspline(t, uv);
  if (!(lambda > 0.0)) return cubic; // magnification (and NaN)
  return mix(cubic, textureLod(t, uv, lambda), lambda);
}

/// smart-bicubic with lambda = tf_lod(duv_dx, duv_dy, level-0 size).
vec4 tf_smart_bicubic(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_smart_bicubic_lambda(t, uv, tf_lod(duv_dx, duv_dy, vec2(textureSize(t, 0))));
}

#endif // TF_BICUBIC_GLSL

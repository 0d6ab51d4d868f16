// texfilter/noise.glsl: per-pixel random numbers for stochastic filtering: white, R_d, blue.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// Up to four numbers in [0, 1) per pixel and frame for texfilter/stf.glsl. white: a hash,
// independent everywhere (an average over N frames errs as 1 / sqrt(N)). r2: Roberts' R_d
// sequence over frames from a hashed offset per pixel (R1, the golden ratio sequence, for one
// number; about 1 / N). blue: a blue-noise tile's value per pixel, offset over frames by the van
// der Corput sequence for one number (stratified at every power-of-two frame count) and by R_d for
// more, so every frame is blue noise in space (the tile is the caller's: one number per channel).
//
// use: vec4 tf_noise_unit(uvec4 bits)                                // top 24 bits / 2^24
// use: vec4 tf_noise_sequence(uvec4 start, uint frame, int dims)     // R_dims from start
// use: vec4 tf_noise_white(uvec2 pixel, uint frame)
// use: vec4 tf_noise_r2(uvec2 pixel, uint frame, int dims)           // dims: 1..4
// use: uint tf_noise_radical_inverse(uint i)                        // van der Corput, 0.32
// use: vec4 tf_noise_blue(sampler2D tile, uvec2 pixel, uint frame, int dims)
// use: vec4 tf_noise(int kind, sampler2D tile, uvec2 pixel, uint frame, int dims) // TF_NOISE_*
//
// pixel: integer pixel coordinates (uvec2(gl_FragCoord.xy)); frame: 0, 1, ...; tile: values in
// [0, 1), read with texelFetch at pixel mod its size; components past dims are 0 (r2, blue).
//
// formula: pcg3d (tf_pcg3d, uvec3 -> uvec3): v = v * 1664525 + 1013904223; v.x += v.y v.z; v.y += v.z v.x; v.z += v.x v.y;
//   v ^= v >> 16; the three additions again (mod 2^32). R_d: phi_d the positive root of
//   x^(d+1) = x + 1, alpha_i = phi_d^-i, x_n = fract(s + n alpha) in 0.32 fixed point (exact for
//   every n); van der Corput: i's 32 bits reversed (0.32 fixed point); numbers in [0, 1) are the
//   top 24 bits times 2^-24.
//
// requires: GLSL 130, GLSL ES 300 (uint arithmetic)
//
// cite: M. Jarzynski, M. Olano, "Hash Functions for GPU Rendering" (JCGT 9(3), 2020); M. Roberts,
//   "The Unreasonable Effectiveness of Quasirandom Sequences" (2018); J. G. van der Corput,
//   "Verteilungsfunktionen" (Proc. Akad. Amsterdam 38, 1935); R. Ulichney, "The
//   void-and-cluster method for dither array generation" (SPIE 1913, 1993). More: docs/stochastic.md.
#ifndef TF_NOISE_GLSL
#define TF_NOISE_GLSL

#define TF_NOISE_WHITE 0
#define TF_NOISE_R2 1
#define TF_NOISE_BLUE 2

// alpha_i * 2^32 of R_d for d = 1..4 (d = 1: the golden ratio sequence).
const uvec4 TF_R_ALPHA[4] = uvec4[4](uvec4(2654435769u, 0u, 0u, 0u),
                                     uvec4(3242174889u, 2447445414u, 0u, 0u),
                                     uvec4(3518319155u, 2882110345u, 2360945575u, 0u),
                                     uvec4(3679390609u, 3152041523u, 2700274806u, 2313257605u));

/// pcg3d: a 3 x 32-bit hash of three 32-bit values (see the header).
uvec3 tf_pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

/// 32-bit values to numbers in [0, 1): the top 24 bits times 2^-24.
vec4 tf_noise_unit(uvec4 bits) {
  return vec4(bits >> 8u) * (1.0 / 16777216.0);
}

/// Four independent numbers per (pixel, frame): two pcg3d hashes (frame in z; the second with the
/// frame's top bit flipped, which no realistic frame index reaches).
vec4 tf_noise_white(uvec2 pixel, uint frame) {
  uvec3 a = tf_pcg3d(uvec3(pixel, frame));
  uvec3 b = tf_pcg3d(uvec3(pixel, frame ^ 0x80000000u));
  return tf_noise_unit(uvec4(a, b.x));
}

/// R_dims over frames from the offset `start` (0.32 fixed point per dimension).
vec4 tf_noise_sequence(uvec4 start, uint frame, int dims) {
  int d = clamp(dims, 1, 4);
  uvec4 x = start + frame * TF_R_ALPHA[d - 1];
  return tf_noise_unit(x) * vec4(greaterThan(uvec4(d), uvec4(0u, 1u, 2u, 3u)));
}

/// R_dims over frames from a hash of the pixel (Cranley-Patterson rotation): white in space.
vec4 tf_noise_r2(uvec2 pixel, uint frame, int dims) {
  uvec3 a = tf_pcg3d(uvec3(pixel, 0x7fffffffu)); // the offset: a hash of the pixel alone
  uvec3 b = tf_pcg3d(uvec3(pixel, 0xffffffffu));
  return tf_noise_sequence(uvec4(a, b.x), frame, dims);
}

/// The base-2 radical inverse of i (van der Corput) in 0.32 fixed point: i's bits reversed
/// (bitfieldReverse, spelled out for GLSL 130).
uint tf_noise_radical_inverse(uint i) {
  i = (i << 16u) | (i >> 16u);
  i = ((i & 0x00ff00ffu) << 8u) | ((i & 0xff00ff00u) >> 8u);
  i = ((i & 0x0f0f0f0fu) << 4u) | ((i & 0xf0f0f0f0u) >> 4u);
  i = ((i & 0x33333333u) << 2u) | ((i & 0xccccccccu) >> 2u);
  return ((i & 0x55555555u) << 1u) | ((i & 0xaaaaaaaau) >> 1u);
}

/// From the tile's value at the pixel (blue in space), over frames: for one number the van der
/// Corput sequence (stratified at every power-of-two count: frames 0..2^k-1 put one number in each
/// 1/2^k of [0, 1)), for two to four R_dims; each offset by the tile's value (mod 1).
vec4 tf_noise_blue(sampler2D tile, uvec2 pixel, uint frame, int dims) {
  uvec2 size = uvec2(textureSize(tile, 0));
  vec4 b = texelFetch(tile, ivec2(pixel % size), 0);
  uvec4 start = uvec4(clamp(b, 0.0, 1.0) * 16777215.0) << 8u; // 24 bits, as tf_noise_unit keeps
  if (dims > 1) return tf_noise_sequence(start, frame, dims);
  return vec4(tf_noise_unit(uvec4(start.x + tf_noise_radical_inverse(frame))).x, 0.0, 0.0, 0.0);
}

/// The numbers of noise kind TF_NOISE_WHITE, TF_NOISE_R2 or TF_NOISE_BLUE (tile unused but by blue).
vec4 tf_noise(int kind, sampler2D tile, uvec2 pixel, uint frame, int dims) {
  if (kind == TF_NOISE_WHITE) return tf_noise_white(pixel, frame);
  if (kind == TF_NOISE_R2) return tf_noise_r2(pixel, frame, dims);
  return tf_noise_blue(tile, pixel, frame, dims);
}

#endif // TF_NOISE_GLSL

// texfilter/lod.glsl: manual mip level selection, the level of detail D = log2 L.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// The lecture's D = log2 L from the screen-space uv derivatives, the Vulkan spec's bounds of it,
// the anisotropic level, bias and clamp, and the derivative helpers of a fragment shader.
//
// use: float tf_lod(vec2 duv_dx, vec2 duv_dy, vec2 tex_size)                 // D = log2 L
// use: float tf_lod_exact(vec2 duv_dx, vec2 duv_dy, vec2 tex_size)           // exact log2 always
// use: float tf_lod_lavapipe(vec2 duv_dx, vec2 duv_dy, vec2 tex_size)        // lavapipe's log2
// use: float tf_lod_max_component(vec2 duv_dx, vec2 duv_dy, vec2 tex_size)   // spec's lower bound
// use: float tf_lod_aniso(vec2 duv_dx, vec2 duv_dy, vec2 tex_size, float max_aniso
//            [, out float eta])                                // eta: probes, 1..max_aniso
// use: float tf_anisotropy(vec2 duv_dx, vec2 duv_dy, vec2 tex_size)          // rho_max / rho_min
// use: float tf_lod_bias_clamp(float lambda, float bias, float min_lod, float max_lod)
// use: float tf_lod_quantize(float lambda, int fraction_bits)
// use: float tf_fast_log2(float x)                                           // x > 0, finite
// use: void tf_derivs_fine(vec2 uv, out vec2 duv_dx, out vec2 duv_dy)         // macro: dFdxFine
// use: void tf_derivs_coarse(vec2 uv, out vec2 duv_dx, out vec2 duv_dy)       // macro: dFdxCoarse
// use: void tf_derivs_quad_coarse(vec2 uv, out vec2 duv_dx, out vec2 duv_dy)  // macro
//
// duv_dx, duv_dy: d(uv)/dx and d(uv)/dy per pixel (dFdx(uv), or a mapping's own Jacobian in a
// compute shader); tex_size: the level-0 size in texels. D is relative to level 0 and always
// finite: NaN components count as 0, +-Inf clamp to TF_LOD_FOOTPRINT_MAX, a zero footprint
// gives -32. The tf_derivs_* are macros, so that other stages (compute) can include this file.
//
// options (#define before the first texfilter #include):
//   TF_LOD_RANGE_MIN = -32.0             lower clamp of every D returned
//   TF_LOD_RANGE_MAX = 32.0              upper clamp of every D returned
//   TF_LOD_FOOTPRINT_MAX = 4294967296.0  largest footprint component in texels
//   TF_LAVAPIPE_LOD (flag)               tf_lod computes log2 as lavapipe does (tf_lod_lavapipe)
//
// formula: L = max(|duv_dx * tex_size|, |duv_dy * tex_size|) in texels, D = 0.5 log2(L^2);
//   tf_lod_max_component: rho = the largest |component|; anisotropic:
//   D = log2(max(rho_min, rho_max / max_aniso)); tf_lod_bias_clamp: clamp(D + bias, min, max).
//
// requires: GLSL 330, GLSL ES 300 (floatBitsToInt)
// requires: tf_derivs_fine, tf_derivs_coarse, tf_derivs_quad_coarse: fragment stage, GLSL 450,
//      GLSL ES none (dFdxFine)
// requires: tf_derivs_quad_coarse: Vulkan 1.1, #extension GL_KHR_shader_subgroup_quad
//      (subgroupQuadBroadcast)
//
// cite: Vulkan spec, "Scale Factor Operation" and "LOD Operation"; Mesa gallivm
//   lp_build_fast_log2 and lp_build_lod_selector (tf_lod_lavapipe). More: docs/snippets.md.
#ifndef TF_LOD_GLSL
#define TF_LOD_GLSL

#ifndef TF_LOD_RANGE_MIN
#define TF_LOD_RANGE_MIN -32.0
#endif
#ifndef TF_LOD_RANGE_MAX
#define TF_LOD_RANGE_MAX 32.0
#endif
#ifndef TF_LOD_FOOTPRINT_MAX
#define TF_LOD_FOOTPRINT_MAX 4294967296.0
#endif
// A flag: defined (to anything) before the include is on. From here on it reads 1 or 0, so a
// #define of it after this file fails as a macro redefinition instead of being ignored.
#ifdef TF_LAVAPIPE_LOD
#undef TF_LAVAPIPE_LOD
#define TF_LAVAPIPE_LOD 1
#else
#define TF_LAVAPIPE_LOD 0
#endif

// Floors of what is fed to log2 (log2(0) is undefined in GLSL), one D floor of -32 for every
// function: a footprint length (rho) of at least 2^-32 texels, an L^2 of at least its square 2^-64.
// Both are normal floats, so flushing denormals to zero cannot turn them into log2(0).
#define TF_LOD_RHO_MIN 2.3283064e-10
#define TF_LOD_L2_MIN 5.4210109e-20

/// Piecewise-linear log2 as Mesa's gallivm computes it (lp_build_fast_log2): for x = m * 2^e with
/// m in [1, 2), returns e + (m - 1). Exact at powers of two; at most 0.086 below log2(x).
/// Precondition: x > 0 and finite (normal).
float tf_fast_log2(float x) {
  int bits = floatBitsToInt(x);
  float e = float(((bits >> 23) & 255) - 128);              // floor(log2 x) - 1
  float m = intBitsToFloat((bits & 0x007fffff) | 0x3f800000); // mantissa in [1, 2)
  return e + m;
}

/// A footprint component in texels made safe: NaN -> 0, +-Inf and huge -> +-TF_LOD_FOOTPRINT_MAX.
vec2 tf_lod_sanitize(vec2 v) {
  v = mix(v, vec2(0.0), isnan(v));
  return clamp(v, vec2(-TF_LOD_FOOTPRINT_MAX), vec2(TF_LOD_FOOTPRINT_MAX));
}

/// The lecture's L^2 in texels: max(|duv_dx * size|^2, |duv_dy * size|^2), sanitized.
float tf_lod_l2(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  vec2 fx = tf_lod_sanitize(duv_dx * tex_size);
  vec2 fy = tf_lod_sanitize(duv_dy * tex_size);
  return max(dot(fx, fx), dot(fy, fy));
}

/// D = log2 L with the exact log2 (the lecture's formula, spec's Euclidean rho).
float tf_lod_exact(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  float l2 = max(tf_lod_l2(duv_dx, duv_dy, tex_size), TF_LOD_L2_MIN);
  return clamp(0.5 * log2(l2), TF_LOD_RANGE_MIN, TF_LOD_RANGE_MAX);
}

/// D = log2 L with lavapipe's piecewise-linear log2 applied to L^2 and halved, as Mesa's
/// lp_build_lod_selector does: 0.5 * tf_fast_log2(L^2). Up to 0.043 below tf_lod_exact.
float tf_lod_lavapipe(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  float l2 = max(tf_lod_l2(duv_dx, duv_dy, tex_size), TF_LOD_L2_MIN);
  return clamp(0.5 * tf_fast_log2(l2), TF_LOD_RANGE_MIN, TF_LOD_RANGE_MAX);
}

/// The level of detail D = log2 L, L = max(|duv_dx * tex_size|, |duv_dy * tex_size|) in texels.
/// With TF_LAVAPIPE_LOD defined, uses lavapipe's log2 (tf_lod_lavapipe).
float tf_lod(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
#if TF_LAVAPIPE_LOD
  return tf_lod_lavapipe(duv_dx, duv_dy, tex_size);
#else
  return tf_lod_exact(duv_dx, duv_dy, tex_size);
#endif
}

/// D from the Vulkan spec's lower bound of rho: the largest absolute derivative component in
/// texels, rho = max(|du/dx|, |dv/dx|, |du/dy|, |dv/dy|).
float tf_lod_max_component(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  vec2 fx = abs(tf_lod_sanitize(duv_dx * tex_size));
  vec2 fy = abs(tf_lod_sanitize(duv_dy * tex_size));
  float rho = max(max(fx.x, fx.y), max(fy.x, fy.y));
  return clamp(log2(max(rho, TF_LOD_RHO_MIN)), TF_LOD_RANGE_MIN, TF_LOD_RANGE_MAX);
}

/// (rho_max, rho_min): the longer and the shorter of the two derivative vectors' Euclidean
/// lengths in texels (the spec's rho_x, rho_y), sanitized.
vec2 tf_lod_rho_range(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  vec2 fx = tf_lod_sanitize(duv_dx * tex_size);
  vec2 fy = tf_lod_sanitize(duv_dy * tex_size);
  float rx = sqrt(dot(fx, fx));
  float ry = sqrt(dot(fy, fy));
  return vec2(max(rx, ry), min(rx, ry));
}

/// Anisotropic D (spec "Scale Factor Operation"): log2(rho_max / eta) with
/// eta = min(rho_max / rho_min, max_aniso); eta is returned too (1 <= eta <= max_aniso: the number
/// of probes an anisotropic filter takes along the major axis). max_aniso < 1 or NaN is taken as 1.
float tf_lod_aniso(vec2 duv_dx, vec2 duv_dy, vec2 tex_size, float max_aniso, out float eta) {
  vec2 rho_range = tf_lod_rho_range(duv_dx, duv_dy, tex_size);
  float rho_max = rho_range.x;
  float rho_min = rho_range.y;
  float a = max_aniso >= 1.0 ? max_aniso : 1.0; // false for NaN (max(NaN, 1) is undefined)
  // Clamp the eccentricity: rho_max / eta = max(rho_min, rho_max / max_aniso).
  float rho = max(rho_min, rho_max / a);
  eta = rho > 0.0 ? clamp(rho_max / rho, 1.0, a) : 1.0;
  return clamp(log2(max(rho, TF_LOD_RHO_MIN)), TF_LOD_RANGE_MIN, TF_LOD_RANGE_MAX);
}

float tf_lod_aniso(vec2 duv_dx, vec2 duv_dy, vec2 tex_size, float max_aniso) {
  float eta;
  return tf_lod_aniso(duv_dx, duv_dy, tex_size, max_aniso, eta);
}

/// The anisotropy ratio rho_max / rho_min of the footprint (spec's rho_x, rho_y as Euclidean
/// lengths), in [1, 2^32]: 1 for a zero footprint, 2^32 when rho_min is 0 and rho_max is not.
float tf_anisotropy(vec2 duv_dx, vec2 duv_dy, vec2 tex_size) {
  vec2 rho_range = tf_lod_rho_range(duv_dx, duv_dy, tex_size);
  float rho_max = rho_range.x;
  float rho_min = rho_range.y;
  if (rho_max <= 0.0) return 1.0;
  return clamp(rho_max / max(rho_min, rho_max * 2.3283064e-10), 1.0, 4294967296.0);
}

/// Spec "LOD Operation": lambda = clamp(lambda_base + bias, min_lod, max_lod).
float tf_lod_bias_clamp(float lambda, float bias, float min_lod, float max_lod) {
  return clamp(lambda + bias, min_lod, max_lod);
}

/// Truncates the fractional part of lambda to fraction_bits bits (the blend weight between the two
/// mip levels of trilinear filtering): floor(lambda) + floor(fract(lambda) * 2^bits) / 2^bits.
/// fraction_bits <= 0 returns lambda unchanged. Vulkan's minimum mipmapPrecisionBits is 4;
/// lavapipe's 8-bit UNORM (AoS) path truncates the weight to 8 bits, its float path not at all.
float tf_lod_quantize(float lambda, int fraction_bits) {
  if (fraction_bits <= 0) return lambda;
  float scale = exp2(float(min(fraction_bits, 23)));
  float base = floor(lambda);
  return base + floor((lambda - base) * scale) / scale;
}

/// Derivatives of uv in a fragment shader, per pixel (fine: dFdxFine / dFdyFine), per quad as the
/// implementation defines it (coarse: dFdxCoarse / dFdyCoarse), or the 2x2 quad's top-left
/// pixel's fine derivatives broadcast to the quad (quad-coarse: what lavapipe's sampler uses for
/// its implicit LOD; needs GL_KHR_shader_subgroup_quad). Call in uniform control flow. Macros, not
/// functions: a stage without derivatives can include this file, and only a call there fails.
#define tf_derivs_fine(uv, duv_dx, duv_dy) ((duv_dx) = dFdxFine(uv), (duv_dy) = dFdyFine(uv))
#define tf_derivs_coarse(uv, duv_dx, duv_dy) ((duv_dx) = dFdxCoarse(uv), (duv_dy) = dFdyCoarse(uv))
#define tf_derivs_quad_coarse(uv, duv_dx, duv_dy) (tf_derivs_fine(uv, duv_dx, duv_dy), (duv_dx) = subgroupQuadBroadcast(duv_dx, 0), (duv_dy) = subgroupQuadBroadcast(duv_dy, 0))

#endif // TF_LOD_GLSL

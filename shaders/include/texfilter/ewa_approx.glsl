// texfilter/ewa_approx.glsl: approximate EWA, trilinear probes along the ellipse's major axis.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// Instead of reading every texel in the ellipse (texfilter/ewa.glsl), N isotropic trilinear
// probes (textureLod, the fast path) on the major axis of the clamped footprint, each covering
// a disc of the minor axis's size, weighed by a Gaussian of their distance from the centre.
// Cost: N hardware trilinear lookups (N x 8 texels, N x 4 when magnifying).
//
// use: vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso
//            [, out int texels, out float lod])                   // texels read, probes' level
//
// t: a texture whose sampler filters trilinearly (LINEAR / LINEAR / mipmap LINEAR, no
// anisotropy); its address mode is the wrap mode. max_aniso: the largest major / minor (>= 1).
//
// options (#define before the first texfilter #include):
//   TF_EWA_APPROX_MAX_PROBES = 8       cap on N
//   TF_EWA_APPROX_ALPHA = 2.0          Gaussian falloff along the axis: exp(-alpha s^2)
//   TF_EWA_APPROX_SUBGROUP_LOOP (flag) run the probe loop to the subgroup's largest N, so the
//        lookups stay in uniform control flow (faster where a divergent loop samples per lane,
//        as on lavapipe); the shader must enable GL_KHR_shader_subgroup_arithmetic
//   and those of texfilter/ewa.glsl: TF_EWA_RADIUS scales the ellipse the probes lie on.
//
// formula: axes (major, minor) from tf_ewa_footprint (texfilter/ewa.glsl), minor >= major /
//   max_aniso; N = clamp(ceil(major / minor - 1e-3), 1, TF_EWA_APPROX_MAX_PROBES); probe radius
//   r = major / N (larger than minor only when the cap binds); lod = log2(r); probe k at
//   s_k = (2k + 1 - N) / N along the major semi-axis; weight exp(-alpha s_k^2), normalised.
//
// requires: GLSL 430, GLSL ES none (textureQueryLevels, through texfilter/ewa.glsl)
// requires: TF_EWA_APPROX_SUBGROUP_LOOP: Vulkan 1.1, #extension GL_KHR_shader_subgroup_arithmetic
//      (subgroupMax)
//
// cite: J. McCormack, R. Perry, K. Farkas, N. Jouppi, "Feline: Fast Elliptical Lines for
//   Anisotropic Texture Mapping" (SIGGRAPH 1999); P. Mavridis and G. Papaioannou, "High Quality
//   Elliptical Texture Filtering on GPU" (I3D 2011). More: docs/snippets.md.
#ifndef TF_EWA_APPROX_GLSL
#define TF_EWA_APPROX_GLSL

#include "texfilter/ewa.glsl" // tf_ewa_footprint, tf_finite_clamp

#ifndef TF_EWA_APPROX_MAX_PROBES
#define TF_EWA_APPROX_MAX_PROBES 8
#endif
#ifndef TF_EWA_APPROX_ALPHA
#define TF_EWA_APPROX_ALPHA 2.0
#endif
// A flag: defined (to anything) before the include is on. From here on it reads 1 or 0, so a
// #define of it after this file fails as a macro redefinition instead of being ignored.
#ifdef TF_EWA_APPROX_SUBGROUP_LOOP
#undef TF_EWA_APPROX_SUBGROUP_LOOP
#define TF_EWA_APPROX_SUBGROUP_LOOP 1
#else
#define TF_EWA_APPROX_SUBGROUP_LOOP 0
#endif

/// Approximate EWA of t at uv (see the header): N textureLod probes along the clamped
/// ellipse's major axis. texels: N x 8 (N x 4 when magnifying); lod: the probes' level.
vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso,
                   out int texels, out float lod) {
  uv = tf_finite_clamp(uv, 16384.0); // texfilter/bilinear.glsl (through texfilter/ewa.glsl)
  // The ellipse's axes in texels of level 0, eccentricity clamped (as tf_ewa's)
  vec2 base = vec2(textureSize(t, 0));
  vec4 axes = tf_ewa_footprint(duv_dx, duv_dy, base, max_aniso);
  float major = axes.z;
  float minor = axes.w;

  // Number of probes from the clamped eccentricity, capped
  float ratio = minor > 0.0 ? major / minor : 1.0;
  int n = clamp(int(ceil(ratio - 1e-3)), 1, TF_EWA_APPROX_MAX_PROBES);
  // Level of each probe: its radius major / N (Feline), never below the minor axis
  float radius = max(major / float(n), minor);
  lod = radius > 0.0 ? log2(radius) : -16.0;

  // Probes along the major axis with Gaussian weights
  vec2 axis = axes.xy * major / base; // major semi-axis vector in uv
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
#if TF_EWA_APPROX_SUBGROUP_LOOP
  // A loop bound uniform over the subgroup: every lane stays active in the loop, so the texture
  // lookups run in uniform control flow; lanes past their own n add zero-weight probes at the
  // centre (s = 0): no fetch far outside the lane's own footprint, whose Inf in a float texture
  // would make 0 * Inf = NaN.
  int rounds = subgroupMax(n);
#else
  int rounds = n;
#endif
  for (int k = 0; k < rounds; ++k) {
    float s = k < n ? float(2 * k + 1 - n) / float(n) : 0.0;
    float w = k < n ? exp(-float(TF_EWA_APPROX_ALPHA) * s * s) : 0.0;
    sum += w * textureLod(t, uv + s * axis, lod);
    wsum += w;
  }
  texels = n * (lod > 0.0 ? 8 : 4);
  return sum / wsum;
}

vec4 tf_ewa_approx(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso) {
  int texels;
  float lod;
  return tf_ewa_approx(t, uv, duv_dx, duv_dy, max_aniso, texels, lod);
}

#endif // TF_EWA_APPROX_GLSL

// texfilter/ewa.glsl: elliptical weighted average (EWA) filtering by hand, with texelFetch.
// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the texfilter authors; the licence text: texfilter's LICENSE file.
//
// A pixel's footprint in texture space is an ellipse, the image of its circle under the
// Jacobian J = [duv_dx duv_dy]. tf_ewa averages the texels inside it with Gaussian weights, on
// the two levels around the minor axis's size, with the eccentricity clamped so the cost is
// bounded. tf_ewa_lavapipe is the EWA that lavapipe's sampler runs (one level, no clamp).
//
// use: vec4 tf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso
//            [, int wrap [, out int texels, out float lod]])      // texels read, fractional level
// use: vec4 tf_ewa_lavapipe(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy
//            [, int wrap [, out int texels, out float lod]])
// use: vec4 tf_ewa_footprint(vec2 duv_dx, vec2 duv_dy, vec2 base_size, float max_aniso)
//            // the clamped axes, as tf_ewa_axes returns them
// use: vec4 tf_ewa_conic(vec2 jx, vec2 jy)                  // (A, B, C, F), with the +1 term
// use: vec4 tf_ewa_axes(vec2 jx, vec2 jy)                   // (major direction, major, minor)
// use: vec4 tf_ewa_clamp(vec4 axes, float max_aniso)        // eccentricity clamp
// use: vec4 tf_ewa_level_conic(vec4 axes, vec2 scale)       // (A, B, C, F) of a level
// use: float tf_ewa_weight(float r2)                        // exp(-alpha r2)
//
// t: the texture with its mip chain (any sampler: texelFetch); max_aniso: the largest major /
// minor ratio (>= 1); wrap: TF_WRAP_* (texfilter/bilinear.glsl), default TF_DEFAULT_WRAP;
// jx, jy: derivative vectors in texels; axes: the xyzw that tf_ewa_axes returns.
//
// options (#define before the first texfilter #include):
//   TF_EWA_ALPHA = 2.0                  Gaussian falloff: weight = exp(-alpha r^2)
//   TF_EWA_RADIUS = 0.70                pixel radius R whose image is the ellipse, matched to
//        the pixel filter's second moment: the prefilter (a Gaussian of sigma R / 2 cut at
//        2 sigma) has the per-axis variance (R / 2)^2 (1 - 2 e^-2 / (1 - e^-2)) = 0.1717 R^2, so
//        R = sqrt(v / 0.1717) rounded to 0.01 px: 0.70 for a one-pixel box (v = 1/12), 1.13 for
//        a Gaussian of sigma 0.5 px cut at 1.5 px (v = 0.2201); may be a run-time expression
//   TF_EWA_USE_TABLE (flag)             weights from a 33-entry table instead of exp()
//   TF_EWA_MAX_TEXELS = 512             hard cap on texels tf_ewa reads, both levels together
//   TF_EWA_LAVAPIPE_MAX_TEXELS = 16384  hard cap on texels tf_ewa_lavapipe visits (>= 4)
//
// formula: derivatives in texels of the level, (ux, vx) = duv_dx * size, (uy, vy) likewise;
//   A = vx^2 + vy^2 + 1, B = -2 (ux vx + uy vy), C = ux^2 + uy^2 + 1, F = A C - B^2 / 4;
//   r^2 = (A U^2 + B U V + C V^2) / F <= 1 inside, U, V the texel centre minus the sample point;
//   colour = sum w c / sum w, w = exp(-alpha r^2). The +1 adds a one-texel reconstruction
//   Gaussian. Axes from J J^T (eigenvalues major^2, minor^2); minor widened to
//   major / max_aniso; level log2(minor); two levels blended by its fraction; scan of the
//   ellipse's rows, per row the span U = -B V / (2A) +- sqrt(F (A - V^2)) / A.
//
// requires: GLSL 430, GLSL ES none (textureQueryLevels)
//
// cite: P. Heckbert, "Fundamentals of Texture Mapping and Image Warping" (MS thesis, UC Berkeley
//   1989), 3.5.5; N. Greene and P. Heckbert 1986; pbrt-v4 src/pbrt/util/mipmap.cpp (clamp, level,
//   blend); P. Mavridis and G. Papaioannou, "High Quality Elliptical Texture Filtering on GPU"
//   (I3D 2011); Mesa gallivm lp_bld_sample_soa.c (tf_ewa_lavapipe). More: docs/snippets.md.
#ifndef TF_EWA_GLSL
#define TF_EWA_GLSL

#include "texfilter/bilinear.glsl" // tf_wrap, TF_WRAP_*, tf_bilinear, tf_reduce_uv
#include "texfilter/lod.glsl"      // tf_fast_log2 (lavapipe-compatible mode)

#ifndef TF_EWA_ALPHA
#define TF_EWA_ALPHA 2.0
#endif
#ifndef TF_EWA_RADIUS
#define TF_EWA_RADIUS 0.70
#endif
#ifndef TF_EWA_MAX_TEXELS
#define TF_EWA_MAX_TEXELS 512
#endif
#ifndef TF_EWA_LAVAPIPE_MAX_TEXELS
#define TF_EWA_LAVAPIPE_MAX_TEXELS 16384
#endif
#if TF_EWA_LAVAPIPE_MAX_TEXELS < 4
#error "TF_EWA_LAVAPIPE_MAX_TEXELS must be at least 4 (the bilinear fallback reads 4 texels)"
#endif
// A flag: defined (to anything) before the include is on. From here on it reads 1 or 0, so a
// #define of it after this file fails as a macro redefinition instead of being ignored.
#ifdef TF_EWA_USE_TABLE
#undef TF_EWA_USE_TABLE
#define TF_EWA_USE_TABLE 1
#else
#define TF_EWA_USE_TABLE 0
#endif

/// Gaussian weight of a texel at squared elliptical radius r2 in [0, 1]: exp(-TF_EWA_ALPHA r2).
#if TF_EWA_USE_TABLE
#define TF_EWA_T(i) exp(-float(TF_EWA_ALPHA) * float(i) / 32.0)
const float TF_EWA_TABLE[33] = float[33](
    TF_EWA_T(0), TF_EWA_T(1), TF_EWA_T(2), TF_EWA_T(3), TF_EWA_T(4), TF_EWA_T(5), TF_EWA_T(6),
    TF_EWA_T(7), TF_EWA_T(8), TF_EWA_T(9), TF_EWA_T(10), TF_EWA_T(11), TF_EWA_T(12),
    TF_EWA_T(13), TF_EWA_T(14), TF_EWA_T(15), TF_EWA_T(16), TF_EWA_T(17), TF_EWA_T(18),
    TF_EWA_T(19), TF_EWA_T(20), TF_EWA_T(21), TF_EWA_T(22), TF_EWA_T(23), TF_EWA_T(24),
    TF_EWA_T(25), TF_EWA_T(26), TF_EWA_T(27), TF_EWA_T(28), TF_EWA_T(29), TF_EWA_T(30),
    TF_EWA_T(31), TF_EWA_T(32));
#undef TF_EWA_T
float tf_ewa_weight(float r2) {
  float x = clamp(r2, 0.0, 1.0) * 32.0;
  int i = min(int(x), 31);
  return mix(TF_EWA_TABLE[i], TF_EWA_TABLE[i + 1], x - float(i));
}
#else
float tf_ewa_weight(float r2) {
  return exp(-float(TF_EWA_ALPHA) * clamp(r2, 0.0, 1.0));
}
#endif

/// Derivatives as the filter accepts them, as texfilter/lod.glsl treats a footprint: a NaN
/// component is 0 (no footprint along it); +-Inf and huge ones are clamped to +-1e30, so an
/// unbounded footprint gives the blurriest result (the coarsest level), not the sharpest; then
/// footprints above 1e8 texels are scaled down to 1e8, keeping their directions, so no product
/// below overflows.
void tf_ewa_sanitize(inout vec2 jx, inout vec2 jy) {
  vec4 j = vec4(jx, jy);
  j = mix(j, vec4(0.0), isnan(j));
  j = clamp(j, vec4(-1e30), vec4(1e30));
  float m = max(max(abs(j.x), abs(j.y)), max(abs(j.z), abs(j.w)));
  if (m > 1e8) j *= 1e8 / m;
  jx = j.xy;
  jy = j.zw;
}

/// Heckbert's conic of two derivative vectors in texels, with the +1 reconstruction term:
/// returns (A, B, C, F) for A U^2 + B U V + C V^2 = F.
vec4 tf_ewa_conic(vec2 jx, vec2 jy) {
  float A = jx.y * jx.y + jy.y * jy.y + 1.0;
  float B = -2.0 * (jx.x * jx.y + jy.x * jy.y);
  float C = jx.x * jx.x + jy.x * jy.x + 1.0;
  return vec4(A, B, C, A * C - 0.25 * B * B);
}

/// Axes of the footprint's ellipse (no reconstruction term): returns (major direction (unit, in
/// texel space), major semi-axis, minor semi-axis), all in the texels jx, jy are given in.
vec4 tf_ewa_axes(vec2 jx, vec2 jy) {
  // Compute the footprint's covariance J J^T = [[suu, suv], [suv, svv]]
  float suu = jx.x * jx.x + jy.x * jy.x;
  float suv = jx.x * jx.y + jy.x * jy.y;
  float svv = jx.y * jx.y + jy.y * jy.y;
  // Compute EWA ellipse axes: its eigenvalues are major^2 and minor^2
  float mean = 0.5 * (suu + svv);
  float radius = length(vec2(0.5 * (suu - svv), suv));
  float major2 = mean + radius;
  float det = jx.x * jy.y - jy.x * jx.y;           // minor^2 = det^2 / major^2: no cancellation
  float minor2 = major2 > 0.0 ? min(det * det / major2, major2) : 0.0;
  // Major direction: the eigenvector of major^2, from the better conditioned of two formulas
  vec2 e1 = vec2(major2 - svv, suv);
  vec2 e2 = vec2(suv, major2 - suu);
  vec2 e = dot(e1, e1) >= dot(e2, e2) ? e1 : e2;
  float len = length(e);
  vec2 dir = len > 0.0 ? e / len : vec2(1.0, 0.0);
  return vec4(dir, sqrt(major2), sqrt(minor2));
}

/// Clamp ellipse eccentricity: widen the minor axis so that major / minor <= max_aniso (the
/// clamp triggers only strictly above max_aniso). max_aniso below 1 or NaN counts as 1.
vec4 tf_ewa_clamp(vec4 axes, float max_aniso) {
  float k = max_aniso >= 1.0 ? max_aniso : 1.0;
  if (axes.z > k * axes.w) axes.w = axes.z / k;
  return axes;
}

/// The footprint as tf_ewa and tf_ewa_approx (texfilter/ewa_approx.glsl) filter it: the image of
/// the radius-TF_EWA_RADIUS circle in texels of base_size (the level-0 size), sanitized, its
/// axes (tf_ewa_axes) with the eccentricity clamped to max_aniso (tf_ewa_clamp).
vec4 tf_ewa_footprint(vec2 duv_dx, vec2 duv_dy, vec2 base_size, float max_aniso) {
  vec2 jx = duv_dx * (base_size * float(TF_EWA_RADIUS));
  vec2 jy = duv_dy * (base_size * float(TF_EWA_RADIUS));
  tf_ewa_sanitize(jx, jy);
  return tf_ewa_clamp(tf_ewa_axes(jx, jy), max_aniso);
}

/// The conic (A, B, C, F) at a level: the axes scaled per axis by (level size / base size), plus
/// the +1 reconstruction term in that level's texels.
/// The semi-axis vectors are a Jacobian of the same ellipse, so this is tf_ewa_conic of them.
vec4 tf_ewa_level_conic(vec4 axes, vec2 scale) {
  return tf_ewa_conic(axes.xy * axes.z * scale,                // major semi-axis vector
                      vec2(-axes.y, axes.x) * axes.w * scale); // minor semi-axis vector
}

/// Estimated texels inside a conic: area pi sqrt(F) (sqrt(F) = product of the semi-axes), plus
/// one per row of the bounding box for the rounding of each row's span, plus slack.
float tf_ewa_estimate(vec4 conic) {
  return 3.14159265 * sqrt(conic.w) + 2.0 * sqrt(conic.x) + 2.0;
}

/// EWA over one level with the level's conic; reads at most `budget` texels; adds to `texels`.
vec4 tf_ewa_level(sampler2D t, vec2 uv, int level, vec4 conic, int wrap, int budget,
                  inout int texels) {
  ivec2 size = tf_level_size(t, level);
  vec2 c = uv * vec2(size) - 0.5; // sample point in texel-centre coordinates
  float A = conic.x, B = conic.y, C = conic.z, F = conic.w;
  // Normalised coefficients: r^2 = a U^2 + b U V + cc V^2
  float invF = 1.0 / F;
  float a = A * invF, b = B * invF, cc = C * invF;
  // Scan the rows of the ellipse's bounding box
  float halfV = sqrt(A);
  int y0 = int(ceil(c.y - halfV));
  int y1 = int(floor(c.y + halfV));
  float invA = 1.0 / A;
  vec4 sum = vec4(0.0);
  float wsum = 0.0;
  int read = 0;
  for (int y = y0; y <= y1 && read < budget; ++y) {
    float V = float(y) - c.y;
    // Span of this row inside the ellipse: Q(U, V) <= F
    float h = max(A - V * V, 0.0);
    float mid = c.x - 0.5 * B * V * invA;
    float halfU = sqrt(F * h) * invA;
    int x0 = int(ceil(mid - halfU));
    int x1 = min(int(floor(mid + halfU)), x0 + (budget - read) - 1);
    int ty = tf_wrap(y, size.y, wrap);
    float bv = b * V;
    float cv = cc * V * V;
    int tx = tf_wrap(x0, size.x, wrap);
    for (int x = x0; x <= x1; ++x) {
      float U = float(x) - c.x;
      // Compute squared elliptical radius and its Gaussian weight
      float w = tf_ewa_weight((a * U + bv) * U + cv);
      sum += w * texelFetch(t, ivec2(tx, ty), level);
      wsum += w;
      tx = tf_wrap_next(tx, x + 1, size.x, wrap);
    }
    read += max(x1 - x0 + 1, 0);
  }
  texels += read;
  if (wsum > 0.0) return sum / wsum; // weights normalised
  // No weight: unreachable with the defaults. The +1 term makes the row nearest the centre span
  // more than one texel, the budget is >= 1, and every texel read weighs >= exp(-TF_EWA_ALPHA)
  // > 0; only a TF_EWA_ALPHA so large that this underflows to 0 (above about 87) gets here.
  // Then: the nearest texel
  texels += 1;
  ivec2 n = ivec2(floor(c + 0.5));
  return texelFetch(t, ivec2(tf_wrap(n.x, size.x, wrap), tf_wrap(n.y, size.y, wrap)), level);
}

/// EWA of t at uv (see the header): the clamped ellipse on the two levels around log2(minor),
/// blended by its fraction; a footprint whose estimated cost is above TF_EWA_MAX_TEXELS moves to
/// coarser levels first, and the scan stops at the cap. texels: texels read; lod: the level.
vec4 tf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso, int wrap,
            out int texels, out float lod) {
  texels = 0;
  uv = tf_reduce_uv(uv, wrap);
  // The ellipse's axes in texels of level 0, eccentricity clamped
  vec2 base = vec2(textureSize(t, 0));
  vec4 axes = tf_ewa_footprint(duv_dx, duv_dy, base, max_aniso);

  // Choose the level from the minor axis: D = log2(minor), clamped to the chain
  int last = textureQueryLevels(t) - 1;
  lod = axes.w > 1.0 ? log2(axes.w) : 0.0;
  lod = min(lod, float(last));

  // Bound the cost: while the two levels' estimate is above the cap, go one level coarser
  int l0, l1;
  float f;
  vec4 conic0, conic1;
  for (int guard = 0; guard < 32; ++guard) {
    l0 = int(floor(lod));
    f = lod - float(l0);
    l1 = min(l0 + 1, last);
    if (l1 == l0) f = 0.0;
    conic0 = tf_ewa_level_conic(axes, vec2(tf_level_size(t, l0)) / base);
    conic1 = tf_ewa_level_conic(axes, vec2(tf_level_size(t, l1)) / base);
    float estimate = tf_ewa_estimate(conic0) + (f > 0.0 ? tf_ewa_estimate(conic1) : 0.0);
    if (estimate <= float(TF_EWA_MAX_TEXELS) || l0 >= last) break;
    lod = min(lod + 1.0, float(last));
  }

  // EWA on the two neighbouring levels, blended by the fraction like trilinear
  int budget1 = f > 0.0 ? min(int(tf_ewa_estimate(conic1)), TF_EWA_MAX_TEXELS / 2) : 0;
  vec4 c0 = tf_ewa_level(t, uv, l0, conic0, wrap, max(TF_EWA_MAX_TEXELS - budget1, 1), texels);
  if (f <= 0.0) return c0;
  vec4 c1 = tf_ewa_level(t, uv, l1, conic1, wrap, max(TF_EWA_MAX_TEXELS - texels, 1), texels);
  return mix(c0, c1, f);
}

vec4 tf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso, int wrap) {
  int texels;
  float lod;
  return tf_ewa(t, uv, duv_dx, duv_dy, max_aniso, wrap, texels, lod);
}

vec4 tf_ewa(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, float max_aniso) {
  return tf_ewa(t, uv, duv_dx, duv_dy, max_aniso, TF_DEFAULT_WRAP);
}

/// Lavapipe-compatible mode: the EWA that Mesa's llvmpipe / lavapipe sampler runs for
/// maxAnisotropy > 1 (Mesa 22.3 .. 23.x), written independently to match it: one level, from the
/// shorter derivative vector with the piecewise-linear log2 (tf_fast_log2), truncated; no
/// eccentricity clamp; the conic of the derivatives at that level with the +1 term; nearest
/// texels of the bounding box weighed by its 1024-entry table exp(-2 q / 1023), q = int(1023 r^2);
/// bilinear when no texel weighs anything. Visits at most TF_EWA_LAVAPIPE_MAX_TEXELS texels
/// (lavapipe has no bound: a pathological footprint is where the two differ). docs/snippets.md
/// has the derivation.
vec4 tf_ewa_lavapipe(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap, out int texels,
                     out float lod) {
  texels = 0;
  // uv as lavapipe takes it (no reduction by the period, which would change NPOT levels)
  uv = tf_finite_clamp(uv, 16384.0);
  vec2 size0 = vec2(textureSize(t, 0));
  vec2 jx = duv_dx * size0;
  vec2 jy = duv_dy * size0;
  tf_ewa_sanitize(jx, jy);

  // Level from the shorter derivative vector, truncated, one level
  float pmin2 = min(dot(jx, jx), dot(jy, jy));
  float d = pmin2 > 1e-30 ? 0.5 * tf_fast_log2(pmin2) : 0.0;
  int last = textureQueryLevels(t) - 1;
  int level = clamp(int(clamp(d, -64.0, 64.0)), 0, last); // int() truncates toward zero
  lod = float(level);

  // Ellipse coefficients in the level's texels (derivatives scaled by 2^-level), +1 term
  float scale = 1.0 / float(1 << level);
  vec4 conic = tf_ewa_conic(jx * scale, jy * scale);
  float A = conic.x, B = conic.y, C = conic.z, F = conic.w;
  vec2 c = uv * size0 * scale - 0.5;
  float boxU = sqrt(C), boxV = sqrt(A);
  int u0 = int(floor(c.x - boxU)), u1 = int(ceil(c.x + boxU));
  int v0 = int(floor(c.y - boxV)), v1 = int(ceil(c.y + boxV));
  // Scale the conic so that F maps to the last table entry
  float s = 1023.0 / F;
  float a = A * s, b = B * s, cc = C * s;
  float invA = 1.0 / A;
  ivec2 size = tf_level_size(t, level);

  vec4 sum = vec4(0.0);
  float wsum = 0.0;
  int visited = 0;
  for (int v = v0; v <= v1 && visited < TF_EWA_LAVAPIPE_MAX_TEXELS; ++v) {
    float V = float(v) - c.y;
    // Only the span where q < 1024 can weigh anything: Q < k F with k = 1024 / 1023; one texel
    // of slack each side, then the exact per-texel test below decides, as lavapipe's does.
    float h = max(A * (1024.0 / 1023.0) - V * V, 0.0);
    float mid = c.x - 0.5 * B * V * invA;
    float halfU = sqrt(F * h) * invA;
    int x0 = max(u0, int(floor(mid - halfU)) - 1);
    int x1 = min(u1, int(ceil(mid + halfU)) + 1);
    // The cap is a hard one: the row ends where the visits would pass it
    x1 = min(x1, x0 + (TF_EWA_LAVAPIPE_MAX_TEXELS - visited) - 1);
    int ty = tf_wrap(v, size.y, wrap);
    float bv = b * V;
    float cv = cc * V * V;
    int tx = tf_wrap(x0, size.x, wrap);
    for (int u = x0; u <= x1; ++u) {
      float U = float(u) - c.x;
      float q = (a * U + bv) * U + cv;
      int qi = int(clamp(q, 0.0, 2048.0));
      if (qi <= 1023) {
        float w = exp(-2.0 * float(qi) / 1023.0); // lavapipe's table entry qi
        sum += w * texelFetch(t, ivec2(tx, ty), level);
        wsum += w;
        texels += 1;
      }
      tx = tf_wrap_next(tx, u + 1, size.x, wrap);
    }
    visited += max(x1 - x0 + 1, 1);
  }
  if (wsum > 0.0) return sum / wsum;
  texels += 4;
  return tf_bilinear(t, uv, level, wrap);
}

vec4 tf_ewa_lavapipe(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy, int wrap) {
  int texels;
  float lod;
  return tf_ewa_lavapipe(t, uv, duv_dx, duv_dy, wrap, texels, lod);
}

vec4 tf_ewa_lavapipe(sampler2D t, vec2 uv, vec2 duv_dx, vec2 duv_dy) {
  return tf_ewa_lavapipe(t, uv, duv_dx, duv_dy, TF_DEFAULT_WRAP);
}

#endif // TF_EWA_GLSL

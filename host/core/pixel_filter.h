// pixel_filter.h — the truth's pixel filters (--pixel-filter, shaders/supersample.frag) and the
// rule that matches EWA's footprint radius to them (TF_EWA_RADIUS of texfilter/ewa.glsl, which
// the harness sets from the push constants: shaders/harness.glsl).
#pragma once

/// Per-axis variance, in px^2, of a pixel filter (tf::kPixelFilter*). The box (the pixel's
/// square): 1/12. The Gaussian (radial, w(r) = exp(-r^2 / (2 s^2)) - c for r < rho, s =
/// tf::kGaussianSigma, rho = tf::kGaussianRadius, c = exp(-a), a = rho^2 / (2 s^2)): its radial
/// moments in closed form, E[r^2] = (2 s^4 (1 - (1 + a) c) - c rho^4 / 4) / (s^2 (1 - c) - c rho^2 / 2),
/// and the per-axis variance E[r^2] / 2: 0.2201 px^2 for s = 0.5, rho = 1.5.
double pixelFilterVariance(int pixelFilter);

/// Per-axis variance, in px^2, of EWA's prefilter for footprint radius R (ewa.glsl: weight
/// exp(-2 r^2) with r = d / R, cut at r = 1: a Gaussian of sigma R / 2 cut at 2 sigma), the same
/// moments with a = 2: (R / 2)^2 (1 - 2 e^-2 / (1 - e^-2)) = 0.1717 R^2. The +1 reconstruction
/// term of the conic is the texture's reconstruction, in texels, not part of the pixel filter.
double ewaPrefilterVariance(double radius);

/// The rule (ewa.glsl's TF_EWA_RADIUS, docs/filters.md): EWA's radius for a pixel filter is the
/// one whose prefilter has the pixel filter's per-axis variance, R = sqrt(v / 0.1717), rounded to
/// 0.01 px (a moment error under 1.5%): box 0.70 px (exactly 0.697; the snippet's default,
/// kEwaRadius), Gaussian 1.13 px (exactly 1.132).
float ewaRadiusForPixelFilter(int pixelFilter);

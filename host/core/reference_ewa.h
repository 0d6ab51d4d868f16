// reference_ewa.h — CPU reference (GLM) of the EWA filter of shaders/include/texfilter/ewa.glsl:
// Heckbert's ellipse (coefficients, axes, eccentricity clamp, level), the Gaussian weights, the
// scan of the texels inside the ellipse and an EWA sampler over ImageF mip levels; and of its
// approximation texfilter/ewa_approx.glsl (trilinear probes along the major axis). The same
// steps in the same order as the shaders, so unit tests here pin the shaders' formulas.
//
// Units: derivatives "in texels" are d(uv)/dx * size and d(uv)/dy * size of level 0.
// Formula (Heckbert 1989, "Fundamentals of Texture Mapping and Image Warping", 3.5.5):
//   A = vx^2 + vy^2 + 1, B = -2 (ux vx + uy vy), C = ux^2 + uy^2 + 1, F = A C - B^2 / 4,
//   r^2 = (A U^2 + B U V + C V^2) / F, weight = exp(-alpha r^2), alpha = 2, inside r^2 <= 1.
#pragma once

#include "core/textures.h"

#include <glm/glm.hpp>

#include <vector>

/// Conic A U^2 + B U V + C V^2 = F of an EWA ellipse (U, V in texels from the sample point).
struct EwaConic {
  float a = 1.0f;
  float b = 0.0f;
  float c = 1.0f;
  float f = 1.0f;
};

/// Axes of the footprint's ellipse: unit major direction (texel space) and the semi-axes.
struct EwaAxes {
  glm::vec2 majorDir = {1.0f, 0.0f};
  float major = 0.0f;
  float minor = 0.0f;
};

/// One texel of a scan with its (normalised) weight.
struct EwaTexel {
  int x = 0;
  int y = 0;
  float weight = 0.0f;
};

/// What an EWA lookup did: texels read and the (fractional) level used.
struct EwaStats {
  int texels = 0;
  float lod = 0.0f;
};

static constexpr float kEwaAlpha = 2.0f;    // TF_EWA_ALPHA
static constexpr float kEwaRadius = 0.70f;  // TF_EWA_RADIUS: screen-space radius (px) of the footprint circle
static constexpr int kEwaMaxTexels = 512;   // TF_EWA_MAX_TEXELS: cap on texels per pixel
static constexpr int kEwaApproxMaxProbes = 8;      // TF_EWA_APPROX_MAX_PROBES
static constexpr float kEwaApproxAlpha = 2.0f;     // TF_EWA_APPROX_ALPHA

/// Heckbert's coefficients of two derivative vectors in texels, with the +1 reconstruction term
/// (`reconstruction` = 1; 0 gives the bare footprint, whose F is det(J)^2).
EwaConic ewaConic(glm::vec2 jx, glm::vec2 jy, float reconstruction = 1.0f);

/// Axes of the footprint's ellipse (no reconstruction term): the square roots of the eigenvalues
/// of J J^T, J = [jx jy]. An isotropic footprint gives equal axes; degenerate input gives finite
/// axes (NaN / Inf derivatives count as zero).
EwaAxes ewaAxes(glm::vec2 jx, glm::vec2 jy);

/// Clamps the eccentricity: widens the minor axis to major / maxAniso when major > maxAniso *
/// minor (strictly). maxAniso < 1 or NaN counts as 1.
EwaAxes ewaClampEccentricity(const EwaAxes& axes, float maxAniso);

/// The level from the minor axis: log2(minor) clamped to [0, levelCount - 1] (0 for minor <= 1).
/// Precondition: levelCount >= 1.
float ewaLevel(const EwaAxes& axes, int levelCount);

/// The conic at a level: the axes scaled per axis by `levelScale` (level size / base size), plus
/// the +1 reconstruction term in that level's texels.
EwaConic ewaLevelConic(const EwaAxes& axes, glm::vec2 levelScale);

/// Gaussian weight exp(-alpha r2) of a squared elliptical radius r2, clamped to [0, 1].
float ewaWeight(float r2);

/// The shader's estimate of the texels inside a conic (pi sqrt(F) + 2 sqrt(A) + 2).
float ewaEstimateTexels(const EwaConic& conic);

/// The texels a level scan reads: rows of the bounding box, per row the span inside the ellipse,
/// at most maxTexels; `center` is the sample point in texel-centre coordinates (uv * size - 0.5).
/// Weights are normalised to sum to 1 (unwrapped indices).
std::vector<EwaTexel> ewaScan(const EwaConic& conic, glm::vec2 center, int maxTexels = kEwaMaxTexels);

/// EWA over one level: the weighted average of ewaScan's texels, wrapped. Adds texels read.
glm::vec4 ewaSampleLevel(const ImageF& level, glm::vec2 uv, const EwaConic& conic, WrapMode wrap,
                         int maxTexels, int* texels = nullptr);

/// The full filter as tf_ewa computes it: axes, clamp, level from the minor axis, the cap, EWA
/// on the two neighbouring levels blended by the fraction. duvDx / duvDy in uv per pixel; radius:
/// TF_EWA_RADIUS, the footprint circle's in px (the harness's pc.ewaRadius, core/pixel_filter.h).
/// Precondition: levels is a non-empty mip chain (level k of size max(1, w >> k) x ...).
glm::vec4 ewaSample(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy,
                    float maxAniso, WrapMode wrap, EwaStats* stats = nullptr, float radius = kEwaRadius);

/// One trilinear probe of ewa-approx: where (uv) and how much (weight, not normalised).
struct EwaApproxProbe {
  glm::vec2 uv = {0.0f, 0.0f};
  float weight = 0.0f;
};

/// What tf_ewa_approx looks up: N probes on the major axis of the clamped ellipse, all at one
/// level of detail `lod` (relative to level 0; textureLod's argument), and the texels it reports.
struct EwaApproxPlan {
  std::vector<EwaApproxProbe> probes;
  float weightSum = 0.0f;
  float lod = 0.0f;
  int texels = 0;
};

/// The probes of tf_ewa_approx for a texture of level-0 size `base` (texels): axes of the
/// footprint of the circle of `radius` px (TF_EWA_RADIUS), eccentricity clamped at maxAniso,
/// N = clamp(ceil(major / minor - 1e-3), 1, kEwaApproxMaxProbes), lod = log2(max(major / N,
/// minor)) (-16 for a zero footprint), probe k at uv + s_k * major axis (uv), s_k = (2k + 1 - N) / N,
/// weight exp(-kEwaApproxAlpha s_k^2). duvDx / duvDy in uv per pixel.
EwaApproxPlan ewaApproxPlan(glm::vec2 base, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, float maxAniso,
                            float radius = kEwaRadius);

/// tf_ewa_approx with each probe a trilinear lookup at the plan's lod (referenceTrilinear: the
/// exact blend fraction and coordinates; a sampler may round both, see the reference checks).
/// Precondition: levels is a non-empty mip chain.
glm::vec4 ewaApproxSample(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy,
                          float maxAniso, WrapMode wrap, EwaStats* stats = nullptr, float radius = kEwaRadius);

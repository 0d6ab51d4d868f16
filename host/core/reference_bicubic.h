// reference_bicubic.h — CPU reference of shaders/include/texfilter/bicubic.glsl, formula for
// formula: the Mitchell-Netravali cubic weights, bicubic (B-spline, Catmull-Rom) on one level from
// its 4 x 4 texels, and smart-bicubic. The bilinear-tap forms of the snippet compute the same
// filters (up to the sampler's rounding), so they share these references.
#pragma once

#include "core/textures.h"

#include <glm/glm.hpp>

#include <vector>

/// The (B, C) parameters of a Mitchell-Netravali cubic (SIGGRAPH 1988).
struct CubicKernel {
  float b = 1.0f;
  float c = 0.0f;
};

constexpr CubicKernel kCubicBspline = {1.0f, 0.0f};    // smooth, approximating, weights >= 0
constexpr CubicKernel kCubicCatmullRom = {0.0f, 0.5f}; // interpolating

/// Weights of the texels at distances 1 + a, a, 1 - a, 2 - a (a = fract of the texel-space
/// coordinate with centres at integers), Mitchell-Netravali eq. 8. (tf_cubic_weights)
glm::vec4 referenceCubicWeights(float a, CubicKernel kernel);

/// The cubic filter of `image` at uv from the 4 x 4 texels around it, wrapped. (tf_bicubic_exact,
/// tf_catmull_rom_exact; tf_bicubic_bspline and tf_catmull_rom_bilinear compute the same)
glm::vec4 referenceBicubic(const ImageF& image, glm::vec2 uv, WrapMode wrap, CubicKernel kernel);

/// smart-bicubic: the B-spline of level 0 for lambda <= 0, trilinear for lambda >= 1, lerped by
/// lambda in between. Precondition: levels not empty. (tf_smart_bicubic_lambda)
glm::vec4 referenceSmartBicubic(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda, WrapMode wrap);

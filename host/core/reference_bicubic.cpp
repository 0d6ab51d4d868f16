// reference_bicubic.cpp — CPU reference of texfilter/bicubic.glsl (see its header for the
// formulas and papers).
#include "core/reference_bicubic.h"

#include "core/reference.h"

#include <algorithm>
#include <cassert>
#include <cmath>

glm::vec4 referenceCubicWeights(float a, CubicKernel kernel) {
  const float b = kernel.b, c = kernel.c;
  auto inner = [&](float d) { return ((12.0f - 9.0f * b - 6.0f * c) * d + (-18.0f + 12.0f * b + 6.0f * c)) * d * d + (6.0f - 2.0f * b); };
  auto outer = [&](float d) {
    return (((-b - 6.0f * c) * d + (6.0f * b + 30.0f * c)) * d + (-12.0f * b - 48.0f * c)) * d + (8.0f * b + 24.0f * c);
  };
  return glm::vec4(outer(1.0f + a), inner(a), inner(1.0f - a), outer(2.0f - a)) * (1.0f / 6.0f);
}

glm::vec4 referenceBicubic(const ImageF& image, glm::vec2 uv, WrapMode wrap, CubicKernel kernel) {
  assert(image.width > 0 && image.height > 0);
  // Texel space with centres at integers, made safe as tf_texel_coord does (NaN -> 0, +-2^24).
  auto coord = [](float s) { return std::isnan(s) ? 0.0f : std::clamp(s, -16777216.0f, 16777216.0f); };
  float s = coord(uv.x * float(image.width) - 0.5f);
  float t = coord(uv.y * float(image.height) - 0.5f);
  float bs = std::floor(s), bt = std::floor(t);
  glm::vec4 wx = referenceCubicWeights(s - bs, kernel), wy = referenceCubicWeights(t - bt, kernel);
  glm::vec4 sum(0.0f);
  for (int r = 0; r < 4; ++r) {
    int y = referenceWrap(int(bt) - 1 + r, image.height, wrap);
    glm::vec4 row(0.0f);
    for (int k = 0; k < 4; ++k) row += wx[k] * image.at(referenceWrap(int(bs) - 1 + k, image.width, wrap), y);
    sum += wy[r] * row;
  }
  return sum;
}

glm::vec4 referenceSmartBicubic(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda, WrapMode wrap) {
  assert(!levels.empty());
  if (lambda >= 1.0f) return referenceTrilinear(levels, uv, lambda, wrap);
  glm::vec4 cubic = referenceBicubic(levels[0], uv, wrap, kCubicBspline);
  if (!(lambda > 0.0f)) return cubic; // magnification (and NaN)
  return glm::mix(cubic, referenceTrilinear(levels, uv, lambda, wrap), lambda);
}

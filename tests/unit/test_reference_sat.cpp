// test_reference_sat.cpp — the CPU summed-area table and sat filter (core/reference_sat.h) against
// known answers: the scale rule and the size limit, integer rectangles equal to brute-force sums
// (exact), any box (fractional corners, across the repeat and mirror seams, past the clamp edge)
// equal to the overlap-weighted sum of the texels, and the 1-texel box equal to bilinear.
#include "core/reference.h"
#include "core/reference_sat.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

// The length of [lo, hi] inside [i, i + 1].
double overlap(double lo, double hi, int i) { return std::max(0.0, std::min(hi, i + 1.0) - std::max(lo, double(i))); }

// The average over the box [lo, hi] (texels) of the quantised texture extended by the wrap mode:
// each texel weighted by its overlap with the box, directly.
glm::dvec4 bruteBox(const std::vector<glm::uvec4>& q, int w, int h, uint32_t scale, glm::dvec2 lo, glm::dvec2 hi,
                    WrapMode wrap) {
  glm::dvec4 sum(0.0);
  for (int j = int(std::floor(lo.y)); j < int(std::ceil(hi.y)); ++j)
    for (int i = int(std::floor(lo.x)); i < int(std::ceil(hi.x)); ++i) {
      double a = overlap(lo.x, hi.x, i) * overlap(lo.y, hi.y, j);
      sum += a * glm::dvec4(q[size_t(referenceWrap(j, h, wrap)) * size_t(w) + size_t(referenceWrap(i, w, wrap))]);
    }
  return sum / (double(scale) * (hi.x - lo.x) * (hi.y - lo.y));
}

TEST(ReferenceSat, ScaleKeepsTheWholeSumInUint32) {
  EXPECT_EQ(satScale(1, 1), 65535u);
  EXPECT_EQ(satScale(256, 256), 65535u);     // 2^16 texels x 65535 < 2^32
  EXPECT_EQ(satScale(512, 512), 16383u);     // floor((2^32 - 1) / 2^18)
  EXPECT_EQ(satScale(4096, 4096), 255u);
  EXPECT_EQ(satScale(4104, 4104), 255u);     // the largest square with 8 bits: 4104^2 <= 16843009
  EXPECT_LT(satScale(4105, 4105), 255u);
  for (int n : {1, 300, 512, 4096})
    EXPECT_LE(uint64_t(satScale(n, n)) * uint64_t(n) * uint64_t(n), 0xFFFFFFFFull) << n;
  EXPECT_EQ(satSizeProblem(4096, 4096, 16384), "");
  EXPECT_EQ(satSizeProblem(8192, 2048, 16384), "");   // 2^24 texels: within 2^32 / 255
  EXPECT_NE(satSizeProblem(4105, 4105, 16384), "");
  EXPECT_NE(satSizeProblem(8192, 8192, 16384), "");   // the largest texture a scene allows
  EXPECT_NE(satSizeProblem(4096, 4096, 4096), ""); // the table is 4097 a side
}

TEST(ReferenceSat, IntegerRectanglesAreExact) {
  const int w = 37, h = 23;
  ImageF image = makeNoise(w, h, 7);
  SummedArea sat = buildSummedArea(image);
  std::vector<glm::uvec4> q = satQuantized(image, sat.scale);
  std::mt19937 rng(11);
  for (int k = 0; k < 500; ++k) {
    int x0 = int(rng() % (w + 1)), x1 = int(rng() % (w + 1)), y0 = int(rng() % (h + 1)), y1 = int(rng() % (h + 1));
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    glm::u64vec4 brute = satBruteSum(q, w, x0, y0, x1, y1);
    glm::uvec4 got = satRectSum(sat, x0, y0, x1, y1);
    ASSERT_EQ(glm::u64vec4(got), brute) << x0 << "," << y0 << " .. " << x1 << "," << y1;
  }
}

TEST(ReferenceSat, BoxesMatchTheOverlapWeightedSumInEveryWrapMode) {
  const int w = 19, h = 13;
  ImageF image = makeNoise(w, h, 3);
  SummedArea sat = buildSummedArea(image);
  std::vector<glm::uvec4> q = satQuantized(image, sat.scale);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-25.0f, 45.0f), size(0.25f, 1.0f);
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Mirror, WrapMode::Clamp})
    for (int k = 0; k < 300; ++k) {
      glm::vec2 lo(pos(rng), pos(rng));
      glm::vec2 hi = lo + glm::vec2(size(rng) * w, size(rng) * h); // at most one period
      glm::dvec4 want = bruteBox(q, w, h, sat.scale, lo, hi, wrap);
      glm::vec4 got = referenceSatBox(sat, lo, hi, wrap);
      // float corners and weights: a few 2^-24 relative on terms of at most (w + 1)(h + 1) / (w h).
      for (int c = 0; c < 4; ++c) ASSERT_NEAR(got[c], want[c], 2e-5) << int(wrap) << " box " << lo.x << "," << lo.y;
    }
}

TEST(ReferenceSat, OneTexelBoxIsBilinear) {
  const int w = 16, h = 16;
  ImageF image = makeNoise(w, h, 9);
  SummedArea sat = buildSummedArea(image);
  ImageF quantised = image;
  std::vector<glm::uvec4> q = satQuantized(image, sat.scale);
  for (size_t i = 0; i < q.size(); ++i) quantised.pixels[i] = glm::vec4(q[i]) / float(sat.scale);
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp})
    for (glm::vec2 uv : {glm::vec2(0.3f, 0.7f), glm::vec2(0.01f, 0.99f), glm::vec2(0.5f, 0.5f)}) {
      glm::vec4 got = referenceSat(sat, uv, glm::vec2(1e-4f, 0.0f), glm::vec2(0.0f, 1e-4f), wrap);
      glm::vec4 want = referenceBilinear(quantised, uv, wrap);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(got[c], want[c], 2e-5) << uv.x << "," << uv.y;
    }
}

TEST(ReferenceSat, DegenerateDerivativesStayFinite) {
  SummedArea sat = buildSummedArea(makeNoise(8, 8, 1));
  const float nan = std::nanf(""), inf = INFINITY;
  for (glm::vec2 d : {glm::vec2(nan), glm::vec2(inf, -inf), glm::vec2(0.0f), glm::vec2(1e30f)}) {
    int texels = 0;
    glm::vec4 c = referenceSat(sat, glm::vec2(0.4f, 0.6f), d, d, WrapMode::Repeat, &texels);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(c[k]));
    EXPECT_GE(texels, 16);
  }
}

} // namespace

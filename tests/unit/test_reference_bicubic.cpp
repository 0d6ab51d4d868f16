// test_reference_bicubic.cpp — the CPU reference of texfilter/bicubic.glsl against known answers:
// the weights of the literature, constants and linear ramps reproduced, Catmull-Rom interpolating
// at texel centres, smart-bicubic's ends and continuity, and the snippet's bilinear-tap algebra
// (Sigg and Hadwiger's 4 taps, Catmull-Rom's 9) equal to the 16-texel sums.
#include "core/reference.h"
#include "core/reference_bicubic.h"

#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

void expectVecNear(glm::vec4 a, glm::vec4 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
  EXPECT_NEAR(a.w, b.w, tol);
}

// Texel (x, y) holds (x, y, x - 2 y + 3, 1): linear in both axes.
ImageF makeRamp(int w, int h) {
  ImageF image = makeImage(w, h, glm::vec4(0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = glm::vec4(float(x), float(y), float(x - 2 * y + 3), 1.0f);
  return image;
}

} // namespace

TEST(ReferenceBicubic, WeightsOfTheLiterature) {
  // B-spline: (1, 4, 1, 0) / 6 at a = 0 and (1, 23, 23, 1) / 48 at a = 1/2.
  expectVecNear(referenceCubicWeights(0.0f, kCubicBspline), glm::vec4(1, 4, 1, 0) / 6.0f, 1e-7f);
  expectVecNear(referenceCubicWeights(0.5f, kCubicBspline), glm::vec4(1, 23, 23, 1) / 48.0f, 1e-7f);
  // Catmull-Rom: (0, 1, 0, 0) at a = 0 (interpolating) and (-1, 9, 9, -1) / 16 at a = 1/2.
  expectVecNear(referenceCubicWeights(0.0f, kCubicCatmullRom), glm::vec4(0, 1, 0, 0), 1e-7f);
  expectVecNear(referenceCubicWeights(0.5f, kCubicCatmullRom), glm::vec4(-1, 9, 9, -1) / 16.0f, 1e-7f);
}

TEST(ReferenceBicubic, WeightsSumToOneAndReproduceLinear) {
  for (CubicKernel k : {kCubicBspline, kCubicCatmullRom, CubicKernel{1.0f / 3.0f, 1.0f / 3.0f}})
    for (int i = 0; i <= 64; ++i) {
      float a = float(i) / 64.0f;
      glm::vec4 w = referenceCubicWeights(a, k);
      EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f) << a;
      // First moment: the texels sit at -1, 0, 1, 2 relative to floor; the sample at a.
      EXPECT_NEAR(-w.x + w.z + 2.0f * w.w, a, 1e-6f) << a;
    }
}

TEST(ReferenceBicubic, ConstantReproducedByEveryFilter) {
  ImageF image = makeImage(8, 5, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  std::vector<ImageF> levels = buildMipChain(image);
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp, WrapMode::Mirror})
    for (glm::vec2 uv : {glm::vec2(0.0f), glm::vec2(0.013f, 0.99f), glm::vec2(-3.7f, 12.2f), glm::vec2(0.5f)}) {
      expectVecNear(referenceBicubic(image, uv, wrap, kCubicBspline), image.at(0, 0), 1e-6f);
      expectVecNear(referenceBicubic(image, uv, wrap, kCubicCatmullRom), image.at(0, 0), 1e-6f);
      for (float lambda : {-1.0f, 0.0f, 0.4f, 1.0f, 2.5f})
        expectVecNear(referenceSmartBicubic(levels, uv, lambda, wrap), image.at(0, 0), 1e-6f);
    }
}

// A linear ramp is reproduced exactly wherever the 4 x 4 footprint stays inside the image.
TEST(ReferenceBicubic, LinearRampReproduced) {
  const int w = 16, h = 12;
  ImageF image = makeRamp(w, h);
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 30; ++j) {
      // Texel-space (centres at integers) from 1.0 to w - 3 + 1: footprint i-1 .. i+2 inside.
      glm::vec2 st(1.0f + float(i) * float(w - 3) / 40.0f, 1.0f + float(j) * float(h - 3) / 30.0f);
      glm::vec2 uv = (st + 0.5f) / glm::vec2(w, h);
      glm::vec4 want(st.x, st.y, st.x - 2.0f * st.y + 3.0f, 1.0f);
      expectVecNear(referenceBicubic(image, uv, WrapMode::Clamp, kCubicCatmullRom), want, 2e-5f);
      expectVecNear(referenceBicubic(image, uv, WrapMode::Clamp, kCubicBspline), want, 2e-5f);
    }
}

TEST(ReferenceBicubic, CatmullRomInterpolatesTexelCentres) {
  ImageF image = makeNoise(8, 8, 7u);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      glm::vec2 uv((float(x) + 0.5f) / 8.0f, (float(y) + 0.5f) / 8.0f);
      expectVecNear(referenceBicubic(image, uv, WrapMode::Repeat, kCubicCatmullRom), image.at(x, y), 1e-6f);
    }
  // The B-spline does not: at a centre it is (T[-1] + 4 T[0] + T[1]) / 6 per axis.
  glm::vec4 b = referenceBicubic(image, glm::vec2(3.5f, 3.5f) / 8.0f, WrapMode::Repeat, kCubicBspline);
  glm::vec4 want(0.0f);
  const float w[3] = {1.0f / 6.0f, 4.0f / 6.0f, 1.0f / 6.0f};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) want += w[dx + 1] * w[dy + 1] * image.at(3 + dx, 3 + dy);
  expectVecNear(b, want, 1e-6f);
}

TEST(ReferenceBicubic, SmartBicubicEndsAndContinuity) {
  ImageF base = makeNoise(32, 32, 11u);
  std::vector<ImageF> levels = buildMipChain(base);
  for (glm::vec2 uv : {glm::vec2(0.31f, 0.77f), glm::vec2(0.9f, 0.05f)}) {
    glm::vec4 cubic = referenceBicubic(levels[0], uv, WrapMode::Repeat, kCubicBspline);
    expectVecNear(referenceSmartBicubic(levels, uv, -2.0f, WrapMode::Repeat), cubic, 0.0f);
    expectVecNear(referenceSmartBicubic(levels, uv, 0.0f, WrapMode::Repeat), cubic, 0.0f);
    expectVecNear(referenceSmartBicubic(levels, uv, 1e-6f, WrapMode::Repeat), cubic, 1e-5f);
    expectVecNear(referenceSmartBicubic(levels, uv, 1.0f - 1e-6f, WrapMode::Repeat),
                  referenceTrilinear(levels, uv, 1.0f, WrapMode::Repeat), 1e-5f);
    expectVecNear(referenceSmartBicubic(levels, uv, 2.25f, WrapMode::Repeat),
                  referenceTrilinear(levels, uv, 2.25f, WrapMode::Repeat), 0.0f);
  }
}

// The snippet's bilinear-tap forms, evaluated with exact bilinear taps (referenceBilinear), equal
// the 16-texel sums: Sigg and Hadwiger's 4 taps for the B-spline, 3 x 3 taps for Catmull-Rom.
TEST(ReferenceBicubic, BilinearTapFormsEqualTheSixteenTexelSums) {
  const int w = 8, h = 6;
  ImageF image = makeNoise(w, h, 3u);
  glm::vec2 size(w, h);
  std::mt19937 rng(5u);
  std::uniform_real_distribution<float> u(-1.0f, 2.0f);
  for (int n = 0; n < 200; ++n) {
    glm::vec2 uv(u(rng), u(rng));
    glm::vec2 s = uv * size - 0.5f, base = glm::floor(s), a = s - base;
    glm::vec4 bx = referenceCubicWeights(a.x, kCubicBspline), by = referenceCubicWeights(a.y, kCubicBspline);
    // Per axis: (weight, texel-space position) of each tap, back to uv as (p + 0.5) / size.
    glm::vec2 g0(bx.x + bx.y, by.x + by.y), g1(bx.z + bx.w, by.z + by.w);
    glm::vec2 p0 = (base - 1.0f + glm::vec2(bx.y, by.y) / g0 + 0.5f) / size;
    glm::vec2 p1 = (base + 1.0f + glm::vec2(bx.w, by.w) / g1 + 0.5f) / size;
    auto bil = [&](float x, float y) { return referenceBilinear(image, {x, y}, WrapMode::Repeat); };
    glm::vec4 taps4 = g0.y * (g0.x * bil(p0.x, p0.y) + g1.x * bil(p1.x, p0.y)) +
                      g1.y * (g0.x * bil(p0.x, p1.y) + g1.x * bil(p1.x, p1.y));
    expectVecNear(taps4, referenceBicubic(image, uv, WrapMode::Repeat, kCubicBspline), 2e-5f);

    glm::vec4 cx = referenceCubicWeights(a.x, kCubicCatmullRom), cy = referenceCubicWeights(a.y, kCubicCatmullRom);
    float gx[3] = {cx.x, cx.y + cx.z, cx.w}, gy[3] = {cy.x, cy.y + cy.z, cy.w};
    float px[3] = {base.x - 1.0f, base.x + cx.z / gx[1], base.x + 2.0f};
    float py[3] = {base.y - 1.0f, base.y + cy.z / gy[1], base.y + 2.0f};
    glm::vec4 taps9(0.0f);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) taps9 += gx[k] * gy[r] * bil((px[k] + 0.5f) / size.x, (py[r] + 0.5f) / size.y);
    expectVecNear(taps9, referenceBicubic(image, uv, WrapMode::Repeat, kCubicCatmullRom), 2e-5f);
  }
}

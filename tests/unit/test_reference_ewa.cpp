// test_reference_ewa.cpp — the CPU reference of the EWA ellipse and weights (host/core/reference_ewa.h),
// which mirrors shaders/include/texfilter/ewa.glsl step by step.
#include "core/reference.h"
#include "core/reference_ewa.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

bool finite(glm::vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

std::vector<ImageF> constantChain(int size, glm::vec4 value) {
  std::vector<ImageF> levels;
  for (int s = size; s >= 1; s /= 2) {
    levels.push_back(makeImage(s, s, value));
  }
  return levels;
}

} // namespace

TEST(ReferenceEwaEllipse, IsotropicFootprintIsACircle) {
  // Rotated but isotropic: two orthogonal derivative vectors of equal length 3
  const float s = 3.0f / std::sqrt(2.0f);
  const EwaAxes axes = ewaAxes({s, s}, {-s, s});
  EXPECT_NEAR(axes.major, 3.0f, 1e-5f);
  EXPECT_NEAR(axes.minor, 3.0f, 1e-5f);
  // The conic of a circle: A = C, B = 0
  const EwaConic k = ewaConic({s, s}, {-s, s});
  EXPECT_NEAR(k.a, k.c, 1e-5f);
  EXPECT_NEAR(k.b, 0.0f, 1e-5f);
  EXPECT_NEAR(k.f, 10.0f * 10.0f, 1e-3f); // (9 + 1)^2
}

TEST(ReferenceEwaEllipse, FourToOneFootprintHasAxisRatioFour) {
  // Axis-aligned 4:1
  EwaAxes axes = ewaAxes({8.0f, 0.0f}, {0.0f, 2.0f});
  EXPECT_FLOAT_EQ(axes.major, 8.0f);
  EXPECT_FLOAT_EQ(axes.minor, 2.0f);
  EXPECT_NEAR(std::fabs(axes.majorDir.x), 1.0f, 1e-6f);
  // Rotated by 30 degrees, and sheared (non-orthogonal derivatives with the same ellipse):
  // J = R diag(8, 2) gives axes 8 and 2 along R's columns
  const float c = std::cos(0.5235988f), s = std::sin(0.5235988f);
  axes = ewaAxes(glm::vec2(c, s) * 8.0f, glm::vec2(-s, c) * 2.0f);
  EXPECT_NEAR(axes.major / axes.minor, 4.0f, 1e-4f);
  EXPECT_NEAR(std::fabs(glm::dot(axes.majorDir, glm::vec2(c, s))), 1.0f, 1e-5f);
  // J = R diag(8, 2) Q for a rotation Q: jx, jy mix both axes, same ellipse
  const float cq = std::cos(1.1f), sq = std::sin(1.1f);
  const glm::vec2 col0 = glm::vec2(c, s) * 8.0f, col1 = glm::vec2(-s, c) * 2.0f;
  axes = ewaAxes(col0 * cq + col1 * sq, -col0 * sq + col1 * cq);
  EXPECT_NEAR(axes.major, 8.0f, 1e-4f);
  EXPECT_NEAR(axes.minor, 2.0f, 1e-4f);
}

TEST(ReferenceEwaEllipse, ClampTriggersExactlyAboveMaxAniso) {
  // Ratio 16 with max 16: untouched
  EwaAxes axes = ewaAxes({16.0f, 0.0f}, {0.0f, 1.0f});
  ASSERT_FLOAT_EQ(axes.major / axes.minor, 16.0f);
  EwaAxes clamped = ewaClampEccentricity(axes, 16.0f);
  EXPECT_EQ(clamped.minor, axes.minor);
  EXPECT_EQ(clamped.major, axes.major);
  // Ratio 16.01: the minor axis is widened to major / 16
  axes = ewaAxes({16.01f, 0.0f}, {0.0f, 1.0f});
  clamped = ewaClampEccentricity(axes, 16.0f);
  EXPECT_GT(clamped.minor, axes.minor);
  EXPECT_FLOAT_EQ(clamped.minor, 16.01f / 16.0f);
  EXPECT_FLOAT_EQ(clamped.major, axes.major);
  EXPECT_FLOAT_EQ(clamped.major / clamped.minor, 16.0f);
  // max_aniso below 1 or NaN counts as 1
  clamped = ewaClampEccentricity(axes, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FLOAT_EQ(clamped.minor, clamped.major);
}

TEST(ReferenceEwaEllipse, LevelFromTheMinorAxis) {
  // Minor axis 4 texels -> level 2, whatever the major axis
  EXPECT_FLOAT_EQ(ewaLevel(ewaAxes({32.0f, 0.0f}, {0.0f, 4.0f}), 10), 2.0f);
  // Magnification: level 0
  EXPECT_FLOAT_EQ(ewaLevel(ewaAxes({0.5f, 0.0f}, {0.0f, 0.25f}), 10), 0.0f);
  // Clamped to the chain
  EXPECT_FLOAT_EQ(ewaLevel(ewaAxes({4096.0f, 0.0f}, {0.0f, 4096.0f}), 5), 4.0f);
  // The level conic of a clamped ellipse at level 2: axes / 4 plus the +1 term
  const EwaAxes axes = ewaAxes({32.0f, 0.0f}, {0.0f, 4.0f});
  const EwaConic k = ewaLevelConic(axes, glm::vec2(0.25f));
  EXPECT_NEAR(k.c, 8.0f * 8.0f + 1.0f, 1e-4f);
  EXPECT_NEAR(k.a, 1.0f * 1.0f + 1.0f, 1e-4f);
  EXPECT_NEAR(k.b, 0.0f, 1e-4f);
  // Unclamped, at level 0, it is Heckbert's conic of the derivatives
  const glm::vec2 jx(3.0f, 1.0f), jy(-0.5f, 2.0f);
  const EwaConic direct = ewaConic(jx, jy);
  const EwaConic rebuilt = ewaLevelConic(ewaAxes(jx, jy), glm::vec2(1.0f));
  EXPECT_NEAR(rebuilt.a, direct.a, 1e-4f);
  EXPECT_NEAR(rebuilt.b, direct.b, 1e-4f);
  EXPECT_NEAR(rebuilt.c, direct.c, 1e-4f);
  EXPECT_NEAR(rebuilt.f, direct.f, 1e-3f);
}

TEST(ReferenceEwaWeights, GaussianAlphaTwo) {
  EXPECT_FLOAT_EQ(ewaWeight(0.0f), 1.0f);
  EXPECT_NEAR(ewaWeight(0.5f), std::exp(-1.0f), 1e-6f);
  EXPECT_NEAR(ewaWeight(1.0f), std::exp(-2.0f), 1e-6f);
}

TEST(ReferenceEwaWeights, ScannedWeightsSumToOne) {
  const glm::vec2 jx(6.0f, 2.0f), jy(-1.0f, 1.5f);
  const EwaConic k = ewaConic(jx, jy);
  const std::vector<EwaTexel> texels = ewaScan(k, {10.3f, -4.7f});
  ASSERT_GT(texels.size(), 4u);
  double sum = 0.0;
  for (const EwaTexel& t : texels) {
    EXPECT_GT(t.weight, 0.0f);
    // Every scanned texel lies inside the ellipse (r^2 <= 1 up to rounding)
    const float U = float(t.x) - 10.3f, V = float(t.y) + 4.7f;
    EXPECT_LE((k.a * U * U + k.b * U * V + k.c * V * V) / k.f, 1.0f + 1e-4f);
    sum += t.weight;
  }
  EXPECT_NEAR(sum, 1.0, 1e-5);
  // About the ellipse's area pi sqrt(F) texels, and within the estimate
  EXPECT_NEAR(double(texels.size()), 3.14159265 * std::sqrt(k.f), 0.25 * 3.14159265 * std::sqrt(k.f));
  EXPECT_LE(float(texels.size()), ewaEstimateTexels(k));
}

TEST(ReferenceEwaWeights, ScanHonoursTheCap) {
  const EwaConic k = ewaConic({200.0f, 0.0f}, {0.0f, 50.0f});
  EXPECT_EQ(int(ewaScan(k, {0.0f, 0.0f}, 100).size()), 100);
}

TEST(ReferenceEwaSampler, ConstantImageFiltersToTheConstant) {
  const glm::vec4 value(0.25f, 0.5f, 0.75f, 1.0f);
  const std::vector<ImageF> levels = constantChain(64, value);
  const glm::vec2 footprints[][2] = {
      {{0.001f, 0.0f}, {0.0f, 0.001f}},   // magnification
      {{0.05f, 0.0f}, {0.0f, 0.01f}},     // 5:1 axis aligned
      {{0.2f, 0.2f}, {-0.002f, 0.002f}},  // 100:1 diagonal (clamped)
      {{0.3f, 0.0f}, {0.0f, 0.7f}},       // beyond the last level
  };
  for (WrapMode wrap : {WrapMode::Repeat, WrapMode::Clamp, WrapMode::Mirror}) {
    for (const auto& fp : footprints) {
      EwaStats stats;
      const glm::vec4 c = ewaSample(levels, {0.37f, -1.61f}, fp[0], fp[1], 16.0f, wrap, &stats);
      EXPECT_NEAR(c.x, value.x, 1e-5f);
      EXPECT_NEAR(c.y, value.y, 1e-5f);
      EXPECT_NEAR(c.z, value.z, 1e-5f);
      EXPECT_NEAR(c.w, value.w, 1e-5f);
      EXPECT_GE(stats.texels, 1);
      EXPECT_LE(stats.texels, kEwaMaxTexels);
    }
  }
}

TEST(ReferenceEwaSampler, CostStaysUnderTheCapAtMaxAniso16) {
  const std::vector<ImageF> levels = constantChain(1024, glm::vec4(1.0f));
  int worst = 0;
  // Sweep orientations and level fractions of a 16:1 (and a 64:1, clamped) footprint
  for (int angle = 0; angle < 16; ++angle) {
    const float a = 0.19635f * float(angle); // pi / 16 steps
    for (int step = 0; step < 16; ++step) {
      const float minor = std::exp2(1.0f + float(step) / 16.0f) / 1024.0f;
      for (float ratio : {16.0f, 64.0f}) {
        const glm::vec2 d0 = glm::vec2(std::cos(a), std::sin(a)) * minor * ratio;
        const glm::vec2 d1 = glm::vec2(-std::sin(a), std::cos(a)) * minor;
        EwaStats stats;
        ewaSample(levels, {0.5f, 0.5f}, d0, d1, 16.0f, WrapMode::Repeat, &stats);
        worst = std::max(worst, stats.texels);
      }
    }
  }
  EXPECT_LE(worst, kEwaMaxTexels);
  EXPECT_GT(worst, 100); // the cap is not what bounds it: the clamp is
}

TEST(ReferenceEwaSampler, DegenerateDerivativesAreFinite) {
  const std::vector<ImageF> levels = constantChain(32, glm::vec4(0.5f));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const glm::vec2 cases[][2] = {
      {{0.0f, 0.0f}, {0.0f, 0.0f}},          // zero
      {{0.1f, 0.0f}, {0.0f, 0.0f}},          // rank 1
      {{0.1f, 0.1f}, {0.2f, 0.2f}},          // parallel
      {{nan, 0.0f}, {0.0f, 0.1f}},           // NaN
      {{inf, 0.0f}, {0.0f, -inf}},           // Inf
      {{1e20f, 0.0f}, {0.0f, 1e-20f}},       // huge and tiny
  };
  for (const auto& fp : cases) {
    const EwaAxes axes = ewaClampEccentricity(ewaAxes(fp[0] * 32.0f, fp[1] * 32.0f), 16.0f);
    EXPECT_TRUE(std::isfinite(axes.major) && std::isfinite(axes.minor));
    EXPECT_TRUE(std::isfinite(ewaLevel(axes, 6)));
    EwaStats stats;
    const glm::vec4 c = ewaSample(levels, {0.5f, 0.5f}, fp[0], fp[1], 16.0f, WrapMode::Clamp, &stats);
    EXPECT_TRUE(finite(c));
    EXPECT_NEAR(c.x, 0.5f, 1e-5f);
    EXPECT_TRUE(std::isfinite(stats.lod));
  }
  // NaN uv as well
  EXPECT_TRUE(finite(ewaSample(levels, {nan, inf}, {0.01f, 0.0f}, {0.0f, 0.01f}, 16.0f, WrapMode::Repeat)));
}

TEST(ReferenceEwaSampler, AveragesAStripePattern) {
  // Vertical stripes 0/1 one texel wide: a footprint wide along u averages them to about 0.5
  ImageF level;
  level.width = level.height = 64;
  level.pixels.resize(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) level.at(x, y) = glm::vec4(float(x & 1));
  const std::vector<ImageF> levels = {level};
  const glm::vec4 c = ewaSample(levels, {0.5f, 0.5f}, {8.0f / 64.0f, 0.0f}, {0.0f, 0.5f / 64.0f}, 16.0f,
                                WrapMode::Repeat);
  EXPECT_NEAR(c.x, 0.5f, 0.05f);
}

TEST(ReferenceEwaApprox, IsotropicFootprintIsOneTrilinearProbe) {
  // 4 texels per pixel: the footprint circle of radius kEwaRadius is 2.8 texels, one probe there
  std::vector<ImageF> levels;
  for (int size = 64; size >= 1; size /= 2) {
    ImageF level = makeImage(size, size, glm::vec4(0.0f));
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) level.at(x, y) = glm::vec4(float((x + y) % 2), float(size), 0.0f, 1.0f);
    levels.push_back(level);
  }
  const glm::vec2 uv(0.31f, 0.62f), dx(4.0f / 64.0f, 0.0f), dy(0.0f, 4.0f / 64.0f);
  const EwaApproxPlan plan = ewaApproxPlan({64.0f, 64.0f}, uv, dx, dy, 16.0f);
  ASSERT_EQ(plan.probes.size(), 1u);
  EXPECT_EQ(plan.probes[0].uv, uv);
  EXPECT_NEAR(plan.lod, std::log2(4.0f * kEwaRadius), 1e-5f);
  EXPECT_EQ(plan.texels, 8);
  EwaStats stats;
  const glm::vec4 c = ewaApproxSample(levels, uv, dx, dy, 16.0f, WrapMode::Repeat, &stats);
  const glm::vec4 want = referenceTrilinear(levels, uv, plan.lod, WrapMode::Repeat);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(c[k], want[k], 1e-5f);
  EXPECT_EQ(stats.texels, 8);
}

TEST(ReferenceEwaApprox, FourToOneFootprintHasFourGaussianProbesOnTheMajorAxis) {
  const glm::vec2 uv(0.5f, 0.5f), dx(16.0f / 64.0f, 0.0f), dy(0.0f, 4.0f / 64.0f);
  const EwaApproxPlan plan = ewaApproxPlan({64.0f, 64.0f}, uv, dx, dy, 16.0f);
  ASSERT_EQ(plan.probes.size(), 4u);
  EXPECT_NEAR(plan.lod, std::log2(4.0f * kEwaRadius), 1e-5f); // major / 4 = minor = 2.8 texels
  const float semi = 16.0f * kEwaRadius / 64.0f;              // major semi-axis in uv
  const float s[4] = {-0.75f, -0.25f, 0.25f, 0.75f};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(std::abs(plan.probes[size_t(k)].uv.x - uv.x), std::abs(s[k]) * semi, 1e-6f);
    EXPECT_NEAR(plan.probes[size_t(k)].uv.y, uv.y, 1e-6f);
    EXPECT_NEAR(plan.probes[size_t(k)].weight, std::exp(-kEwaApproxAlpha * s[k] * s[k]), 1e-6f);
  }
  const std::vector<ImageF> levels = constantChain(64, glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  const glm::vec4 c = ewaApproxSample(levels, uv, dx, dy, 16.0f, WrapMode::Clamp);
  EXPECT_NEAR(c.x, 0.25f, 1e-6f);
  EXPECT_NEAR(c.z, 0.75f, 1e-6f);
}

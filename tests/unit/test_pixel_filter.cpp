// test_pixel_filter.cpp — the pixel filters' variances and EWA's prefilter variance against
// numerical integration (not the closed forms they check), and the radius rule of
// core/pixel_filter.h solved from those integrals.
#include "core/pixel_filter.h"
#include "core/reference_ewa.h"
#include "shared.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {

// Midpoint rule on kCells^2 cells of side h = 2 extent / kCells. The Gaussian pixel filter is
// continuous (its value at the cut is subtracted): error O(h^2), ~1e-7 px^2. EWA's weight jumps
// from e^-2 to 0 at the cut, which makes the error first order in h: 3.9e-6 R^2 at this grid
// (numpy, the same sums); the tolerances below are 1e-5 and 2e-5 R^2.
constexpr int kCells = 1200;

// Per-axis variance sum w x^2 / sum w of a radial weight w(d) over [-extent, extent]^2.
double numericVariance(const std::function<double(double)>& weight, double extent) {
  double sw = 0.0, swx2 = 0.0, h = 2.0 * extent / kCells;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      double x = -extent + (i + 0.5) * h, y = -extent + (j + 0.5) * h;
      double w = weight(std::sqrt(x * x + y * y));
      sw += w;
      swx2 += w * x * x;
    }
  return swx2 / sw;
}

// supersample.frag's Gaussian: exp(-d^2 / (2 sigma^2)) minus its value at the radius, 0 beyond.
double gaussianPixelFilter(double d) {
  const double k = -0.5 / (double(tf::kGaussianSigma) * tf::kGaussianSigma);
  return d < tf::kGaussianRadius ? std::exp(k * d * d) - std::exp(k * tf::kGaussianRadius * tf::kGaussianRadius) : 0.0;
}

// ewa.glsl's weight for footprint radius R in pixels: exp(-alpha (d / R)^2), alpha 2, cut at d = R.
double ewaWeight(double d, double radius) {
  double r = d / radius;
  return r < 1.0 ? std::exp(-double(kEwaAlpha) * r * r) : 0.0;
}

} // namespace

TEST(PixelFilter, BoxVarianceIsOneTwelfth) {
  // The box is not radial: the variance of the uniform unit interval, 1/12, per axis.
  EXPECT_DOUBLE_EQ(pixelFilterVariance(tf::kPixelFilterBox), 1.0 / 12.0);
}

TEST(PixelFilter, GaussianVarianceMatchesIntegration) {
  double numeric = numericVariance(gaussianPixelFilter, tf::kGaussianRadius);
  std::printf("[pixel filter] gaussian per-axis variance: closed form %.6f, numeric %.6f px^2\n",
              pixelFilterVariance(tf::kPixelFilterGaussian), numeric);
  EXPECT_NEAR(pixelFilterVariance(tf::kPixelFilterGaussian), numeric, 1e-5);
}

TEST(PixelFilter, EwaPrefilterVarianceMatchesIntegration) {
  for (double radius : {0.7, 1.0, 1.5}) {
    double numeric = numericVariance([&](double d) { return ewaWeight(d, radius); }, radius);
    EXPECT_NEAR(ewaPrefilterVariance(radius), numeric, 2e-5 * radius * radius) << radius;
  }
}

TEST(PixelFilter, RadiusMatchesEachFiltersVariance) {
  // The rule solved from the integrals alone: R = sqrt(v / variance of the R = 1 prefilter),
  // which the function rounds to 0.01 px (so at most 0.005 away, plus integration error).
  double perUnitRadius = numericVariance([](double d) { return ewaWeight(d, 1.0); }, 1.0);
  double gaussian = std::sqrt(numericVariance(gaussianPixelFilter, tf::kGaussianRadius) / perUnitRadius);
  double box = std::sqrt(1.0 / 12.0 / perUnitRadius);
  std::printf("[pixel filter] matched radius: box %.4f px, gaussian %.4f px\n", box, gaussian);
  EXPECT_NEAR(ewaRadiusForPixelFilter(tf::kPixelFilterBox), box, 0.005 + 1e-4);
  EXPECT_NEAR(ewaRadiusForPixelFilter(tf::kPixelFilterGaussian), gaussian, 0.005 + 1e-4);
  // The box keeps the snippet's default exactly (so default renders are unchanged), and the
  // rounding lands on whole hundredths: 0.70 and 1.13 (1.132 unrounded).
  EXPECT_EQ(ewaRadiusForPixelFilter(tf::kPixelFilterBox), kEwaRadius);
  EXPECT_FLOAT_EQ(ewaRadiusForPixelFilter(tf::kPixelFilterGaussian), 1.13f);
}

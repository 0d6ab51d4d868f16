// pixel_filter.cpp — see pixel_filter.h.
#include "core/pixel_filter.h"

#include "shared.h"

#include <cmath>

namespace {

/// E[r^2] of the radial weight exp(-r^2 / (2 s^2)) - lift over r < rho, weighted by the ring's
/// 2 pi r: with t = r^2 / (2 s^2), a = rho^2 / (2 s^2), the integrals of r^3 and r of the
/// Gaussian are 2 s^4 (1 - (1 + a) e^-a) and s^2 (1 - e^-a); those of the constant lift rho^4 / 4
/// and rho^2 / 2.
double radialMeanSquare(double sigma, double rho, double lift) {
  const double s2 = sigma * sigma, a = rho * rho / (2.0 * s2), c = std::exp(-a);
  const double moment2 = 2.0 * s2 * s2 * (1.0 - (1.0 + a) * c) - lift * rho * rho * rho * rho / 4.0;
  const double moment0 = s2 * (1.0 - c) - lift * rho * rho / 2.0;
  return moment2 / moment0;
}

} // namespace

double pixelFilterVariance(int pixelFilter) {
  if (pixelFilter != tf::kPixelFilterGaussian) return 1.0 / 12.0; // the unit box: 1/12 per axis
  const double sigma = tf::kGaussianSigma, rho = tf::kGaussianRadius;
  const double lift = std::exp(-rho * rho / (2.0 * sigma * sigma)); // the value subtracted
  return radialMeanSquare(sigma, rho, lift) / 2.0;
}

double ewaPrefilterVariance(double radius) {
  // exp(-2 (d / R)^2) = exp(-d^2 / (2 (R / 2)^2)): sigma R / 2, cut at R, nothing subtracted.
  return radialMeanSquare(radius / 2.0, radius, 0.0) / 2.0;
}

float ewaRadiusForPixelFilter(int pixelFilter) {
  const double exact = std::sqrt(pixelFilterVariance(pixelFilter) / ewaPrefilterVariance(1.0));
  return float(std::round(exact * 100.0) / 100.0);
}

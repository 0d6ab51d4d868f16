// metrics.h — image error metrics (OpenImageIO ImageBufAlgo::compare plus percentiles), the
// idiff-style pass/fail test of the image-diff cases, error heat maps and diff images.
#pragma once

#include "core/textures.h"

#include <cstddef>
#include <vector>

/// The fixed scale of every error heat map: a per-pixel max-channel absolute error of 0 maps to
/// the first colour of the colour map, kHeatMapScaleMax (linear units, i.e. a quarter of the
/// full [0, 1] range) and above to the last. One scale for all filters and scenes, so that two
/// heat maps can be compared by eye.
constexpr float kHeatMapScaleMax = 0.25f;

/// The colour map of the heat maps (perceptually uniform, monotonic in luminance).
constexpr const char* kHeatMapColorMap = "inferno";

/// absDiffImage multiplies |a - b| by this, so that small differences are visible.
constexpr float kAbsDiffScale = 4.0f;

/// Error of one image against another, on linear float RGB (alpha is ignored: the renders are
/// opaque and the error of interest is the colour).
struct ImageMetrics {
  double rmse = 0.0;    // sqrt(mean over pixels and R,G,B of (a - b)^2)            (OIIO compare)
  double psnr = 0.0;    // 20*log10(peak / rmse), peak = max(1, largest R,G,B value in a or b);
                        // = 20*log10(1/rmse) for [0,1] data; +inf when rmse == 0  (OIIO compare)
  double max = 0.0;     // largest |a - b| over pixels and R,G,B                   (OIIO compare)
  double p99 = 0.0;     // 99th percentile (nearest rank) of the per-pixel max-channel |a - b|
  double meanAbs = 0.0; // mean over pixels and R,G,B of |a - b|                   (OIIO compare)
  size_t pixels = 0;    // number of pixels compared
  size_t nonFinite = 0; // pixels with a NaN or inf in R, G or B of either image
};

/// Compares two images of the same size on linear float RGB (alpha ignored). rmse, psnr, max and
/// meanAbs come from OpenImageIO's ImageBufAlgo::compare (the ImageF memory is wrapped, not
/// copied); p99 is computed here: sort the per-pixel errors e = max(|dr|, |dg|, |db|) and take the
/// smallest e such that at least 99% of the pixels have an error <= e (nearest rank:
/// sorted[ceil(0.99 n) - 1]). Non-finite pixels are counted in nonFinite and rank as an infinite
/// error in p99; they make rmse/psnr/max/meanAbs NaN or inf (as OIIO computes them), so check
/// nonFinite first.
ImageMetrics compareImages(const ImageF& a, const ImageF& b);

/// The tolerance of an image-diff test, with the defaults of OpenImageIO's testsuite (idiff).
struct DiffTolerance {
  float fail = 0.004f;        // a pixel fails when any channel differs by more than this
  double failPercent = 0.02;  // percent (not fraction) of pixels allowed to fail (double: 0.02f < 0.02)
  float hardFail = 0.012f;    // any channel differing by more than this fails the test
};

/// Result of an image-diff test.
struct DiffStats {
  bool pass = false;
  size_t failCount = 0;     // pixels with some channel difference > fail
  double failPercent = 0.0; // 100 * failCount / pixels
  double maxError = 0.0;    // largest channel difference
  size_t pixels = 0;
};

/// idiff-style test on linear float RGBA (all four channels, like idiff): passes when
/// failPercent <= tol.failPercent and maxError <= tol.hardFail. Differences exactly at a
/// threshold pass (the comparisons are strict "greater than", as in OIIO); NaN differences fail.
/// Images of different sizes fail with failCount = pixels.
DiffStats diffImages(const ImageF& result, const ImageF& reference, const DiffTolerance& tol = {});

/// Error heat map: per-pixel e = max(|dr|, |dg|, |db|), mapped through the OpenImageIO colour map
/// kHeatMapColorMap (ImageBufAlgo::color_map) at t = clamp(e / scaleMax, 0, 1); non-finite errors
/// map to t = 1. The result is linear RGB (OIIO's maps are linear values), alpha 1, the size of a.
/// Use scaleMax = kHeatMapScaleMax for every map that is shown next to another.
ImageF errorHeatMap(const ImageF& a, const ImageF& b, float scaleMax = kHeatMapScaleMax);

/// The difference image written when an image-diff test fails: RGB = kAbsDiffScale * |a - b|
/// (linear, not clamped: clamping happens when written as PNG), alpha 1.
ImageF absDiffImage(const ImageF& a, const ImageF& b);

/// The median of a non-empty list (the mean of the two middle values for an even count).
double median(std::vector<double> values);

// metrics.h — image error metrics (OpenImageIO ImageBufAlgo::compare plus percentiles), the
// idiff-style pass/fail test of the image-diff cases, error heat maps and diff images.
#pragma once

#include "core/textures.h"

#include <cstddef>
#include <optional>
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

/// Relative luminance of a linear RGB colour with Rec. 709 primaries (sRGB's), alpha ignored:
/// Y = 0.2126 R + 0.7152 G + 0.0722 B, the Y row of the linear RGB -> CIE XYZ matrix of
/// IEC 61966-2-1 (sRGB) and ITU-R BT.709-6 item 3.2's luminance weights.
float luminance709(const glm::vec4& linearRgb);

/// Flicker: the frame-to-frame change of a sequence that its truth does not have. For frames
/// t = 0..T-1 of a filter's images I_t and the truth's R_t,
///   flicker = mean over t >= 1 and pixels p of |(Y(I_t,p) - Y(I_t-1,p)) - (Y(R_t,p) - Y(R_t-1,p))|
/// on linear Rec. 709 luminance Y (luminance709), in linear units (like RMSE). A still sequence has
/// flicker 0, and so has an error that stays put (I_t = R_t + e for a fixed e): RMSE measures the
/// error, flicker how it changes. A filter that shimmers where the truth moves smoothly scores
/// high; one frozen while the truth moves scores the truth's own change. Each frame's term is
/// also kept apart (`change`: mean |Y(I_t) - Y(I_t-1)|, the sequence's own motion; for the truth
/// this is how much the picture moves at all, 0 for a still camera).
/// The meter keeps only the previous frame's luminance of the image and of the truth, so a
/// sequence of any length costs two luminance images of memory.
struct FlickerMeter {
  int width = 0, height = 0;
  std::vector<float> previousImage, previousTruth; // Y of frame t-1
  int frames = 0;                                  // frames added
  double flickerSum = 0.0, changeSum = 0.0;        // sums over t >= 1 of each frame's mean
};

/// One frame's terms (t >= 1): mean over pixels of |dI - dR| and of |dI|.
struct FlickerFrame {
  double flicker = 0.0;
  double change = 0.0;
};

/// Adds the next frame; image and truth have the size of every earlier frame (asserted). Returns
/// the frame's terms, or nothing for frame 0 (no previous frame). A non-finite pixel makes the
/// terms (and the totals) NaN or inf.
std::optional<FlickerFrame> addFlickerFrame(FlickerMeter& meter, const ImageF& image, const ImageF& truth);

/// The means over frames t >= 1 of the frame terms added so far; nothing before two frames.
std::optional<FlickerFrame> flickerTotals(const FlickerMeter& meter);

/// The flicker of whole sequences (same length, same sizes): flickerTotals after adding every
/// frame.
std::optional<FlickerFrame> sequenceFlicker(const std::vector<ImageF>& images, const std::vector<ImageF>& truth);

/// The median of a non-empty list (the mean of the two middle values for an even count).
double median(std::vector<double> values);

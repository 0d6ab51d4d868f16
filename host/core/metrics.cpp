// metrics.cpp — image metrics on top of OpenImageIO's ImageBufAlgo.
#include "core/metrics.h"

#include "core/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

namespace {

// Wraps the ImageF memory (glm::vec4 = 4 contiguous floats) as an OIIO ImageBuf without copying.
// OIIO only reads it here; the const_cast is for the ImageBuf constructor's signature.

bool finiteRgb(const glm::vec4& p) {
  return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b);
}

// Per-pixel max-channel absolute error over RGB; +inf for a non-finite pixel.
float pixelError(const glm::vec4& a, const glm::vec4& b) {
  if (!finiteRgb(a) || !finiteRgb(b)) return std::numeric_limits<float>::infinity();
  const glm::vec3 d = glm::abs(glm::vec3(a) - glm::vec3(b));
  return std::max(d.r, std::max(d.g, d.b));
}

} // namespace

ImageMetrics compareImages(const ImageF& a, const ImageF& b) {
  assert(a.width == b.width && a.height == b.height);
  assert(a.pixels.size() == size_t(a.width) * a.height && b.pixels.size() == a.pixels.size());
  ImageMetrics m;
  m.pixels = a.pixels.size();
  if (m.pixels == 0) return m;

  // RMSE, PSNR, max and mean from OIIO on channels 0..2 (alpha ignored).
  const OIIO::ImageBuf bufA = imageBufView(a), bufB = imageBufView(b);
  const OIIO::ROI rgb(0, a.width, 0, a.height, 0, 1, 0, 3);
  const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(bufA, bufB, 0.0f, 0.0f, rgb);
  m.rmse = r.rms_error;
  m.psnr = r.PSNR;
  m.max = r.maxerror;
  m.meanAbs = r.meanerror;

  // p99 of the per-pixel max-channel error (nearest rank), and the non-finite count.
  std::vector<float> errors(m.pixels);
  for (size_t i = 0; i < m.pixels; ++i) {
    errors[i] = pixelError(a.pixels[i], b.pixels[i]);
    if (std::isinf(errors[i])) ++m.nonFinite;
  }
  const size_t rank = size_t(std::ceil(0.99 * double(m.pixels))); // 1-based, >= 1
  const size_t k = std::max<size_t>(rank, 1) - 1;
  std::nth_element(errors.begin(), errors.begin() + k, errors.end());
  m.p99 = errors[k];
  return m;
}

DiffStats diffImages(const ImageF& result, const ImageF& reference, const DiffTolerance& tol) {
  DiffStats s;
  s.pixels = reference.pixels.size();
  if (result.width != reference.width || result.height != reference.height ||
      result.pixels.size() != reference.pixels.size()) {
    s.failCount = std::max(s.pixels, result.pixels.size());
    s.failPercent = 100.0;
    s.maxError = std::numeric_limits<double>::infinity();
    return s;
  }
  if (s.pixels == 0) {
    s.pass = true;
    return s;
  }
  const OIIO::ImageBuf bufA = imageBufView(result), bufB = imageBufView(reference);
  const OIIO::ROI rgba(0, result.width, 0, result.height, 0, 1, 0, 4);
  const OIIO::ImageBufAlgo::CompareResults r =
      OIIO::ImageBufAlgo::compare(bufA, bufB, tol.fail, tol.fail, rgba);
  assert(!bufA.has_error() && !bufB.has_error());
  s.failCount = size_t(r.nfail);
  s.failPercent = 100.0 * double(s.failCount) / double(s.pixels);
  s.maxError = r.maxerror;
  // Written as !(x <= limit) so that NaN fails. (r.error is not used: OIIO 2.4 sets it whenever
  // some pixel exceeds failthresh, not only when the comparison itself could not run.)
  const bool tooMany = !(s.failPercent <= double(tol.failPercent));
  const bool tooLarge = !(s.maxError <= double(tol.hardFail));
  s.pass = !tooMany && !tooLarge;
  return s;
}

ImageF errorHeatMap(const ImageF& a, const ImageF& b, float scaleMax) {
  assert(a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size());
  assert(scaleMax > 0.0f);
  ImageF out = makeImage(a.width, a.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  if (a.pixels.empty()) return out;

  // Normalised error t = clamp(e / scaleMax, 0, 1) in a one-channel image.
  std::vector<float> t(a.pixels.size());
  for (size_t i = 0; i < t.size(); ++i) {
    const float e = pixelError(a.pixels[i], b.pixels[i]) / scaleMax;
    t[i] = std::isfinite(e) ? std::clamp(e, 0.0f, 1.0f) : 1.0f;
  }
  const OIIO::ImageBuf tBuf(OIIO::ImageSpec(a.width, a.height, 1, OIIO::TypeDesc::FLOAT), t.data());
  const OIIO::ImageBuf mapped = OIIO::ImageBufAlgo::color_map(tBuf, 0, kHeatMapColorMap);
  assert(!mapped.has_error() && mapped.nchannels() == 3);

  std::vector<float> rgb(t.size() * 3);
  mapped.get_pixels(OIIO::ROI(0, a.width, 0, a.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, rgb.data());
  for (size_t i = 0; i < t.size(); ++i)
    out.pixels[i] = glm::vec4(rgb[i * 3 + 0], rgb[i * 3 + 1], rgb[i * 3 + 2], 1.0f);
  return out;
}

ImageF absDiffImage(const ImageF& a, const ImageF& b) {
  assert(a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size());
  ImageF out = makeImage(a.width, a.height, glm::vec4(0.0f));
  for (size_t i = 0; i < a.pixels.size(); ++i)
    out.pixels[i] = glm::vec4(kAbsDiffScale * glm::abs(glm::vec3(a.pixels[i]) - glm::vec3(b.pixels[i])), 1.0f);
  return out;
}

double median(std::vector<double> values) {
  assert(!values.empty());
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

float luminance709(const glm::vec4& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

static void luminanceOf(const ImageF& image, std::vector<float>& out) {
  out.resize(image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) out[i] = luminance709(image.pixels[i]);
}

std::optional<FlickerFrame> addFlickerFrame(FlickerMeter& m, const ImageF& image, const ImageF& truth) {
  assert(image.width == truth.width && image.height == truth.height);
  assert(m.frames == 0 || (image.width == m.width && image.height == m.height));
  std::vector<float> y, r;
  luminanceOf(image, y);
  luminanceOf(truth, r);
  std::optional<FlickerFrame> frame;
  if (m.frames > 0) {
    double flicker = 0.0, change = 0.0;
    for (size_t i = 0; i < y.size(); ++i) {
      double dI = double(y[i]) - double(m.previousImage[i]), dR = double(r[i]) - double(m.previousTruth[i]);
      flicker += std::fabs(dI - dR);
      change += std::fabs(dI);
    }
    double n = double(std::max<size_t>(y.size(), 1));
    frame = FlickerFrame{flicker / n, change / n};
    m.flickerSum += frame->flicker;
    m.changeSum += frame->change;
  }
  m.width = image.width;
  m.height = image.height;
  m.previousImage = std::move(y);
  m.previousTruth = std::move(r);
  m.frames++;
  return frame;
}

std::optional<FlickerFrame> flickerTotals(const FlickerMeter& m) {
  if (m.frames < 2) return std::nullopt;
  double differences = double(m.frames - 1); // every frame has the same pixel count: equal weights
  return FlickerFrame{m.flickerSum / differences, m.changeSum / differences};
}

std::optional<FlickerFrame> sequenceFlicker(const std::vector<ImageF>& images, const std::vector<ImageF>& truth) {
  assert(images.size() == truth.size());
  FlickerMeter meter;
  for (size_t t = 0; t < images.size(); ++t) addFlickerFrame(meter, images[t], truth[t]);
  return flickerTotals(meter);
}

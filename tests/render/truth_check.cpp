// truth_check.cpp — see truth_check.h.
//
// The two renders are independent estimates of one integral (the box-filtered level-0 bilinear
// texture over each pixel), so they differ by sampling error. Its size is measured, not guessed:
// the CPU truth at the GPU's spp (other jitter) against the CPU truth at truthSpp is the same kind
// of estimate as the GPU's, and its largest and RMS differences over the compared pixels set the
// per-pixel bound (maxFactor x the largest) and the aggregate bound (rmsFactor x the RMS); the
// case file says how the factors were chosen. On top, as fixed terms: the driver's sRGB decode
// error, the sampler's coordinate snap (2^-subTexelPrecisionBits texel times the largest step
// between neighbouring level-0 texels) and float arithmetic.
//
// Edges (edges = "extend-centre"): a renderer that shades the whole pixel from the triangle its
// centre sees (the pixel's other samples on that triangle's plane) is not exact where a pixel
// holds an edge to another mapping or the background. There the allowance is what that model
// differs from the exact truth (both on the CPU, with the same rays); such pixels are left out of
// the RMS, and their sampling difference (for the per-pixel bound) is that model's at the GPU's
// spp against the model at truthSpp; a pixel whose centre lies within the rasterization margin
// of such an edge (it may be drawn from either side, or not at all) is not compared. edges = "exact" compares every pixel
// with no allowance.
#include "truth_check.h"

#include <algorithm>
#include <cmath>

namespace {

constexpr uint32_t kTruthSeed = 1;    // jitter of the truth
constexpr uint32_t kSamplingSeed = 2; // jitter of the CPU estimate at the GPU's spp
constexpr double kArithmetic = 1.0 / 32768.0;

double maxChannel(glm::vec4 v) { return std::max({std::abs(v.r), std::abs(v.g), std::abs(v.b)}); }

// The largest channel step between neighbouring texels of a level (the slope of its bilinear).
double largestStep(const ImageF& level, WrapMode wrap) {
  double step = 0.0;
  for (int y = 0; y < level.height; ++y)
    for (int x = 0; x < level.width; ++x) {
      int x1 = wrap == WrapMode::Clamp ? std::min(x + 1, level.width - 1) : (x + 1) % level.width;
      int y1 = wrap == WrapMode::Clamp ? std::min(y + 1, level.height - 1) : (y + 1) % level.height;
      step = std::max({step, maxChannel(level.at(x1, y) - level.at(x, y)), maxChannel(level.at(x, y1) - level.at(x, y))});
    }
  return step;
}

} // namespace

TruthCheckResult checkTruth(const CheckSpec& spec, const SceneRays& rays, const std::vector<PixelFootprint>& footprints,
                            const ReferenceTexture& texture, const DeviceLimits& limits, int gpuSpp, const ImageF& gpu) {
  TruthCheckResult r;
  const ImageF& level0 = texture.levels[0];
  r.truth = cpuTruth(rays, level0, texture.wrap, spec.truthSpp, kTruthSeed);
  ImageF sampling = cpuTruth(rays, level0, texture.wrap, gpuSpp, kSamplingSeed);
  ImageF extended, samplingExtended;
  if (!spec.edgesExact) {
    extended = cpuTruth(rays, level0, texture.wrap, spec.truthSpp, kTruthSeed, true);
    samplingExtended = cpuTruth(rays, level0, texture.wrap, gpuSpp, kSamplingSeed, true);
  }
  double decode = texture.format == TexelFormat::Srgb8 ? limits.srgbDecodeError : 0.0;
  r.fixed = decode + std::ldexp(largestStep(level0, texture.wrap), -limits.subTexelBits) + kArithmetic;

  const size_t n = gpu.pixels.size();
  std::vector<double> allowance(n, 0.0);
  std::vector<bool> clean(n, true), compared(n, true);
  for (size_t i = 0; i < n; ++i) {
    if (spec.edgesExact) continue;
    allowance[i] = maxChannel(r.truth.pixels[i] - extended.pixels[i]);
    clean[i] = allowance[i] <= 1e-9; // no edge to another mapping inside the pixel
    compared[i] = !footprints[i].nearEdge;
  }
  double sumD = 0.0, sumE = 0.0;
  size_t cleanCount = 0;
  for (size_t i = 0; i < n; ++i) {
    ++r.pixels;
    r.edgePixels += !clean[i];
    if (!compared[i]) continue;
    ++r.compared;
    if (!clean[i]) { // the GPU's model there: its sampling error is against the extended truth
      r.maxSampling = std::max(r.maxSampling, maxChannel(samplingExtended.pixels[i] - extended.pixels[i]));
      continue;
    }
    double d = maxChannel(sampling.pixels[i] - r.truth.pixels[i]);
    r.maxSampling = std::max(r.maxSampling, d);
    double e = maxChannel(gpu.pixels[i] - r.truth.pixels[i]);
    sumD += d * d;
    sumE += e * e;
    ++cleanCount;
  }
  r.rmsSampling = cleanCount ? std::sqrt(sumD / double(cleanCount)) : 0.0;
  r.rmsError = cleanCount ? std::sqrt(sumE / double(cleanCount)) : 0.0;
  r.maxBound = spec.maxFactor * r.maxSampling + r.fixed;
  r.rmsBound = spec.rmsFactor * r.rmsSampling + r.fixed;

  r.mask = gpu;
  for (size_t i = 0; i < n; ++i) {
    glm::vec4& m = r.mask.pixels[i];
    m = glm::vec4(glm::vec3(m) * 0.3f, 1.0f);
    if (!compared[i]) continue;
    double e = maxChannel(gpu.pixels[i] - r.truth.pixels[i]);
    r.maxError = std::max(r.maxError, e - allowance[i]);
    if (!(e <= r.maxBound + allowance[i])) {
      ++r.failing;
      m = glm::vec4(1.0f);
    }
  }
  r.pass = r.failing == 0 && r.rmsError <= r.rmsBound && cleanCount > 0;
  return r;
}

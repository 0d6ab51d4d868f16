// test_stochastic.cpp — the stochastic filters on the GPU, with checks that hold on any driver:
// one texel per pixel (a texel's own value, never a blend; stats and debug-cost say 1), the frame
// index changes the noise and nothing else does, the mean of many frames is the deterministic
// twin up to its variance (unbiased), the error falls with the frame count as the noise kind
// promises, and blue / R2 noise beat white noise at 64 frames.
#include "core/accumulate.h"
#include "core/metrics.h"
#include "core/scene.h"
#include "core/textures.h"
#include "gpu/filters.h"
#include "gpu/render.h"
#include "gpu_device.h"
#include "shared.h"
#include "testkit.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

std::string sourcePath(const std::string& relative) { return std::string(TEXFILTER_SOURCE_DIR) + "/" + relative; }

// Fails the test on any validation message it caused.
class Stf : public ::testing::Test {
protected:
  int messagesBefore = 0;
  Renderer renderer;
  Scene scene;
  bool ready = false;
  void SetUp() override {
    if (!gpuTestDevice()) GTEST_SKIP() << "no usable Vulkan device: " << gpuTestDeviceError();
    messagesBefore = gpuTestDevice()->validationMessages;
  }
  void TearDown() override {
    destroyRenderer(renderer);
    if (gpuTestDevice()) {
      EXPECT_EQ(gpuTestDevice()->validationMessages - messagesBefore, 0) << "validation messages";
    }
  }
  // Call as ASSERT_NO_FATAL_FAILURE(open(...)).
  void open(const std::string& scenePath, int w, int h) {
    std::string error;
    ASSERT_TRUE(loadScene(scene, sourcePath(scenePath), error)) << error;
    ASSERT_TRUE(createRenderer(renderer, *gpuTestDevice(), scene, w, h, error)) << error;
    ready = true;
  }
  RenderOutput run(const std::string& filter, const RenderSettings& settings = {}) {
    RenderOutput out;
    std::string error;
    const FilterInfo* info = findFilter(filter);
    EXPECT_NE(info, nullptr) << filter;
    if (info && ready) {
      EXPECT_TRUE(renderFilter(renderer, *info, settings, out, error)) << filter << ": " << error;
    }
    return out;
  }
};

RenderSettings noiseSettings(int noise, int frame = 0) {
  RenderSettings s;
  s.noise = noise;
  s.frame = frame;
  return s;
}

// RMSE over RGB of two images (double).
double rmse(const ImageF& a, const ImageF& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    glm::dvec3 d = glm::dvec3(a.pixels[i]) - glm::dvec3(b.pixels[i]);
    sum += glm::dot(d, d);
  }
  return std::sqrt(sum / (3.0 * double(a.pixels.size())));
}

// An 8-bit sRGB code triple: how texel values are compared across drivers' sRGB decodes.
std::array<int, 3> codes(glm::vec4 linear) {
  auto code = [](float v) { return int(std::lround(linearToSrgb(v) * 255.0f)); };
  return {code(linear.r), code(linear.g), code(linear.b)};
}

} // namespace

// One texel per pixel: every covered pixel of stf-bilinear is exactly the value of some level-0
// texel (the checker has two; a blend of two would be neither), stats report 1 texel, and
// debug-cost of each stochastic filter shows the 1-texel colour (dark blue, aniso.frag's ramp).
TEST_F(Stf, OneTexelPerPixel) {
  const int w = 96, h = 54;
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", w, h));
  TextureData texture;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(texture, scene.texture, error)) << error;
  std::set<std::array<int, 3>> texels;
  std::vector<ImageF> levels = quantizedLevels(texture);
  for (const glm::vec4& t : levels[0].pixels) texels.insert(codes(t));
  ASSERT_EQ(texels.size(), 2u);
  for (int frame : {0, 1, 7}) {
    RenderOutput out = run("stf-bilinear", noiseSettings(tf::kNoiseBlue, frame));
    int covered = 0, notTexel = 0;
    for (size_t i = 0; i < out.color.pixels.size(); ++i) {
      if (out.stats.pixels[i].x < 0.0f) continue; // no geometry
      ++covered;
      notTexel += texels.count(codes(out.color.pixels[i])) == 0;
      EXPECT_EQ(out.stats.pixels[i].x, 1.0f);
    }
    EXPECT_GT(covered, w * h / 3);
    EXPECT_EQ(notTexel, 0) << "frame " << frame << ": pixels that are not a level-0 texel";
  }
  for (const char* filter : {"stf-bilinear", "stf-trilinear"}) {
    RenderOutput out = run(filter);
    RenderSettings cost;
    cost.costOf = findFilter(filter)->shaderId;
    RenderOutput heat = run("debug-cost", cost);
    int wrong = 0;
    for (size_t i = 0; i < out.color.pixels.size(); ++i) {
      if (out.stats.pixels[i].x < 0.0f) continue;
      EXPECT_EQ(out.stats.pixels[i].x, 1.0f) << filter;
      glm::vec3 c = glm::vec3(heat.color.pixels[i]);
      wrong += glm::length(c - glm::vec3(0.0f, 0.0f, 0.5f)) > 1e-6f;
      EXPECT_EQ(heat.stats.pixels[i].x, 1.0f) << filter;
    }
    EXPECT_EQ(wrong, 0) << filter << ": debug-cost pixels not the 1-texel colour";
  }
}

// The frame index (and the noise kind) change the image; the same frame renders bit-identically.
TEST_F(Stf, FrameChangesNoiseOnly) {
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", 96, 54));
  for (int noise : {tf::kNoiseWhite, tf::kNoiseR2, tf::kNoiseBlue}) {
    RenderOutput a = run("stf-trilinear", noiseSettings(noise, 3));
    RenderOutput b = run("stf-trilinear", noiseSettings(noise, 3));
    RenderOutput c = run("stf-trilinear", noiseSettings(noise, 4));
    size_t same = 0, differ = 0;
    for (size_t i = 0; i < a.color.pixels.size(); ++i) {
      same += a.color.pixels[i] == b.color.pixels[i];
      differ += a.color.pixels[i] != c.color.pixels[i];
    }
    EXPECT_EQ(same, a.color.pixels.size()) << "noise " << noise << ": a rerun of one frame differs";
    EXPECT_GT(differ, a.color.pixels.size() / 10) << "noise " << noise << ": frame 4 looks like frame 3";
  }
}

// Unbiased: with white noise (independent per pixel and frame), the mean m of N frames has
// E[(m - twin)^2] = s^2 / N per pixel and channel, s^2 the frames' variance. So over all pixels
// and channels sum (m - twin)^2 / sum s^2 / N is about 1 (relative spread ~ sqrt(2 / pixels)); a
// bias b adds sum b^2 to the numerator. Also each channel's mean signed error is within 4 of its
// standard errors (sqrt(sum s^2 / N) / pixels) of 0.
TEST_F(Stf, MeanOfFramesIsTheTwin) {
  const int w = 64, h = 36, frames = 256;
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", w, h));
  for (const char* filter : {"stf-bilinear", "stf-trilinear"}) {
    ImageF twin = run(findFilter(filter)->twin).color;
    std::vector<glm::dvec3> sum(twin.pixels.size(), glm::dvec3(0.0)), sum2 = sum;
    for (int f = 0; f < frames; ++f) {
      ImageF frame = run(filter, noiseSettings(tf::kNoiseWhite, f)).color;
      ASSERT_EQ(frame.pixels.size(), twin.pixels.size());
      for (size_t i = 0; i < sum.size(); ++i) {
        glm::dvec3 v = glm::dvec3(frame.pixels[i]);
        sum[i] += v;
        sum2[i] += v * v;
      }
    }
    glm::dvec3 squared(0.0), expected(0.0), signedSum(0.0);
    for (size_t i = 0; i < sum.size(); ++i) {
      glm::dvec3 mean = sum[i] / double(frames);
      glm::dvec3 variance = (sum2[i] - double(frames) * mean * mean) / double(frames - 1);
      glm::dvec3 d = mean - glm::dvec3(twin.pixels[i]);
      squared += d * d;
      expected += variance / double(frames);
      signedSum += d;
    }
    double total = squared.x + squared.y + squared.z, totalExpected = expected.x + expected.y + expected.z;
    ASSERT_GT(totalExpected, 0.0) << filter << ": no pixel has any noise";
    double ratio = total / totalExpected;
    std::printf("%s, %d frames: sum (mean - twin)^2 / sum var/N = %.3f\n", filter, frames, ratio);
    EXPECT_GT(ratio, 0.8) << filter;
    EXPECT_LT(ratio, 1.25) << filter << ": the mean is further from the twin than its variance explains (biased)";
    for (int c = 0; c < 3; ++c) {
      double standardError = std::sqrt(expected[c]);
      std::printf("  channel %d: mean signed error %.2e, standard error %.2e\n", c, signedSum[c] / double(sum.size()),
                  standardError / double(sum.size()));
      EXPECT_LT(std::abs(signedSum[c]), 4.0 * standardError + 1e-6) << filter << " channel " << c;
    }
  }
}

// The error against the twin after N frames falls with N for every noise kind; white noise's as
// 1 / sqrt(N) (64 frames: 1/4 of 4 frames', within 20 %); R2's and blue's (a low-discrepancy
// sequence over frames of the one number stf.glsl draws) about as 1 / N: from 16 to 64 frames by
// more than 1 / sqrt(N)'s factor 2 (below 0.4), and at 64 frames at least 6 dB (RMSE / 2) below
// white's.
TEST_F(Stf, ErrorFallsWithFrames) {
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", 96, 54));
  ImageF twin = run("trilinear").color;
  const int checkpoints[] = {1, 4, 16, 64};
  std::map<int, std::vector<double>> errors;
  for (int noise : {tf::kNoiseWhite, tf::kNoiseR2, tf::kNoiseBlue}) {
    Accumulator mean = makeAccumulator(twin.width, twin.height, 0.0);
    for (int f = 0; f < 64; ++f) {
      addFrame(mean, run("stf-trilinear", noiseSettings(noise, f)).color);
      for (int n : checkpoints)
        if (f + 1 == n) errors[noise].push_back(rmse(accumulatedImage(mean), twin));
    }
    const std::vector<double>& e = errors[noise];
    std::printf("noise %d: RMSE vs trilinear after 1, 4, 16, 64 frames: %.5f %.5f %.5f %.5f\n", noise, e[0], e[1], e[2], e[3]);
    for (size_t i = 1; i < e.size(); ++i) EXPECT_LT(e[i], e[i - 1]) << "noise " << noise << " checkpoint " << i;
  }
  const std::vector<double>& white = errors[tf::kNoiseWhite];
  EXPECT_NEAR(white[3] / white[1], 0.25, 0.05);
  for (int noise : {tf::kNoiseR2, tf::kNoiseBlue}) {
    const std::vector<double>& e = errors[noise];
    EXPECT_LT(e[3] / e[2], 0.4) << "noise " << noise;
    EXPECT_LT(e[3], white[3] / 2.0) << "noise " << noise;
  }
}

// render's accumulation (gpu/render.h renderAccumulated): the mean of frames F..F+N-1 is the
// accumulator's mean of the single frames.
TEST_F(Stf, RenderAccumulatedIsTheMeanOfFrames) {
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", 64, 36));
  RenderSettings s = noiseSettings(tf::kNoiseBlue, 5);
  Accumulator mean = makeAccumulator(64, 36, 0.0);
  for (int f = 5; f < 9; ++f) addFrame(mean, run("stf-trilinear", noiseSettings(tf::kNoiseBlue, f)).color);
  RenderOutput out;
  std::string error;
  ASSERT_TRUE(renderAccumulated(renderer, *findFilter("stf-trilinear"), s, 4, 0.0, out, error)) << error;
  EXPECT_EQ(rmse(out.color, accumulatedImage(mean)), 0.0);
}

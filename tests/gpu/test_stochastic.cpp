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
#include "cli_run.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;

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
// white's. Blue steps by van der Corput, exactly stratified at 64 frames where R1's steps leave
// gaps up to ~1.6 / 64: at 64 frames its error is below r2's by more than 15 %.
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
  EXPECT_LT(errors[tf::kNoiseBlue][3], 0.85 * errors[tf::kNoiseR2][3]);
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

// A still camera: trilinear draws the same frame every time (flicker 0), stf-trilinear a new
// noise every frame (flicker well above: here > 0.01 of linear luminance), and the exponential
// moving average of its frames, as a temporal filter keeps it (weight 0.1), changes by 0.1 times
// a frame's distance from the average: less than half of stf's own flicker. The truth is still,
// so R_t - R_t-1 = 0 and the twin's image serves as R.
TEST_F(Stf, StillCameraFlicker) {
  const int w = 96, h = 54;
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", w, h));
  ImageF still = run("trilinear").color;
  FlickerMeter twin, stf, average;
  Accumulator ema = makeAccumulator(w, h, 0.1);
  for (int f = 0; f < 16; ++f) {
    ImageF frame = run("stf-trilinear", noiseSettings(tf::kNoiseBlue, f)).color;
    addFrame(ema, frame);
    addFlickerFrame(twin, run("trilinear").color, still);
    addFlickerFrame(stf, frame, still);
    addFlickerFrame(average, accumulatedImage(ema), still);
  }
  double twinFlicker = flickerTotals(twin)->flicker, stfFlicker = flickerTotals(stf)->flicker;
  double emaFlicker = flickerTotals(average)->flicker;
  std::printf("still camera, 16 frames: flicker trilinear %.5f, stf-trilinear %.5f, its EMA (0.1) %.5f\n", twinFlicker,
              stfFlicker, emaFlicker);
  EXPECT_EQ(twinFlicker, 0.0);
  EXPECT_GT(stfFlicker, 0.01);
  EXPECT_LT(emaFlicker, 0.5 * stfFlicker);
}

// The uniform cubic B-spline of a level at texel-space st (centres at integers, repeat wrap), on
// the CPU in double precision: per axis the weights ((1-t)^3, 3t^3 - 6t^2 + 4, -3t^3 + 3t^2 + 3t +
// 1, t^3) / 6 of texels floor(st) - 1 .. floor(st) + 2, clamped to the edge (magnify's wrap).
// The CPU peer of bicubic-exact, stf-bicubic's twin: the check below holds on any driver.
glm::dvec3 bsplineClampedAt(const ImageF& level, glm::dvec2 st) {
  glm::dvec2 base = glm::floor(st), t = st - base;
  auto weights = [](double x) {
    return std::array<double, 4>{(1 - x) * (1 - x) * (1 - x) / 6, (3 * x * x * x - 6 * x * x + 4) / 6,
                                 (-3 * x * x * x + 3 * x * x + 3 * x + 1) / 6, x * x * x / 6};
  };
  std::array<double, 4> wx = weights(t.x), wy = weights(t.y);
  glm::dvec3 sum(0.0);
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 4; ++a) {
      int x = std::clamp(int(base.x) + a - 1, 0, level.width - 1);
      int y = std::clamp(int(base.y) + b - 1, 0, level.height - 1);
      sum += wx[size_t(a)] * wy[size_t(b)] * glm::dvec3(level.at(x, y));
    }
  return sum;
}

// stf-bicubic on magnify (9 x 9 pixels per texel) is unbiased: the mean of 256 white-noise frames
// against the B-spline at each pixel's exact uv (testkit's ray cast; the GPU's interpolated uv
// differs by ~1e-6 texel), by the variance test of MeanOfFramesIsTheTwin: sum (mean - B)^2 over
// sum var / N in [0.8, 1.25]. B-spline weights are never 0 inside (t in (0, 1)), so every pixel
// has noise and a biased filter (e.g. bilinear's weights) fails.
TEST_F(Stf, BicubicMeanIsTheBspline) {
  const int w = 144, h = 81, frames = 256;
  ASSERT_NO_FATAL_FAILURE(open("scenes/magnify.toml", w, h));
  TextureData texture;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(texture, scene.texture, error)) << error;
  ASSERT_EQ(scene.texture.wrap, WrapMode::Clamp);
  std::vector<ImageF> levels = quantizedLevels(texture);
  std::vector<PixelGeometry> geometry = scenePixelGeometry(scene, w, h);
  std::vector<glm::dvec3> sum(size_t(w) * h, glm::dvec3(0.0)), sum2 = sum;
  for (int f = 0; f < frames; ++f) {
    ImageF frame = run("stf-bicubic", noiseSettings(tf::kNoiseWhite, f)).color;
    ASSERT_EQ(frame.pixels.size(), sum.size());
    for (size_t i = 0; i < sum.size(); ++i) {
      glm::dvec3 v = glm::dvec3(frame.pixels[i]);
      sum[i] += v;
      sum2[i] += v * v;
    }
  }
  double squared = 0.0, expected = 0.0;
  for (size_t i = 0; i < sum.size(); ++i) {
    ASSERT_TRUE(geometry[i].hit);
    glm::dvec2 st = geometry[i].uv * glm::dvec2(levels[0].width, levels[0].height) - 0.5;
    glm::dvec3 mean = sum[i] / double(frames);
    glm::dvec3 variance = (sum2[i] - double(frames) * mean * mean) / double(frames - 1);
    glm::dvec3 d = mean - bsplineClampedAt(levels[0], st);
    squared += glm::dot(d, d);
    expected += (variance.x + variance.y + variance.z) / frames;
  }
  ASSERT_GT(expected, 0.0);
  double ratio = squared / expected;
  std::printf("stf-bicubic, %d white frames: sum (mean - B-spline)^2 / sum var/N = %.3f\n", frames, ratio);
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
}

// stf-ewa reads one texel and its mean over frames approaches ewa, the filter it samples: after
// 64 r2 frames its RMSE against ewa is below half of trilinear's against ewa (trilinear blurs
// what ewa keeps), and it is closer to the truth than trilinear. (Its expected value is not
// exactly ewa's: a continuous Gaussian's mass per texel cell against ewa's weights at texel
// centres; docs/stochastic.md.)
TEST_F(Stf, EwaApproachesEwa) {
  const int w = 128, h = 72;
  ASSERT_NO_FATAL_FAILURE(open("scenes/plane.toml", w, h));
  RenderSettings truthSettings;
  truthSettings.spp = 8;
  ImageF truth = run("supersample", truthSettings).color;
  ImageF ewa = run("ewa").color, trilinear = run("trilinear").color;
  Accumulator mean = makeAccumulator(w, h, 0.0);
  for (int f = 0; f < 64; ++f) {
    RenderOutput out = run("stf-ewa", noiseSettings(tf::kNoiseR2, f));
    for (const glm::vec4& s : out.stats.pixels) {
      if (s.x >= 0.0f) {
        ASSERT_EQ(s.x, 1.0f);
      }
    }
    addFrame(mean, out.color);
  }
  ImageF image = accumulatedImage(mean);
  double vsEwa = rmse(image, ewa), trilinearVsEwa = rmse(trilinear, ewa);
  double vsTruth = rmse(image, truth), trilinearVsTruth = rmse(trilinear, truth);
  std::printf("stf-ewa, 64 r2 frames: RMSE vs ewa %.5f (trilinear vs ewa %.5f), vs truth %.5f (trilinear %.5f, ewa %.5f)\n",
              vsEwa, trilinearVsEwa, vsTruth, trilinearVsTruth, rmse(ewa, truth));
  EXPECT_LT(vsEwa, 0.5 * trilinearVsEwa);
  EXPECT_LT(vsTruth, trilinearVsTruth);
}

// ---------------------------------------------------------------------------------------------
// The command line: converge's report and exit codes, compare's accumulated rows.

namespace {

Command runCli(const std::string& args) {
  fs::create_directories(fs::path(TEXFILTER_TEST_OUT_DIR) / "stochastic");
  return runTexfilter(args, (fs::path(TEXFILTER_TEST_OUT_DIR) / "stochastic" / "cli-output.txt").string());
}

fs::path freshDir(const std::string& name) {
  fs::path dir = fs::path(TEXFILTER_TEST_OUT_DIR) / "stochastic" / name;
  fs::remove_all(dir);
  return dir;
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

} // namespace

// converge at 48x27, 5 frames: a report per noise kind with checkpoints 1, 2, 4, 5; frame 1's
// error against the twin is one stf frame's (the same for every run of it), the twin's distance to
// the truth is reported; converge.png is drawn (or skipped with a warning without matplotlib).
TEST(StfCli, ConvergeReport) {
  fs::path out = freshDir("converge");
  Command c = runCli("converge --scene '" + sourcePath("scenes/plane.toml") +
                     "' --filter stf-trilinear --frames 5 --width 48 --height 27 --spp 2 --quiet --out '" + out.string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  json report = readJson(out / "report.json");
  EXPECT_EQ(report["command"], "converge");
  EXPECT_EQ(report["filter"], "stf-trilinear");
  EXPECT_EQ(report["twin"], "trilinear");
  ASSERT_EQ(report["noise"].size(), 3u);
  for (const json& kind : report["noise"]) {
    std::vector<int> frames;
    for (const json& p : kind["checkpoints"]) {
      frames.push_back(p["frames"].get<int>());
      EXPECT_GT(p["vs_twin"]["rmse"].get<double>(), 0.0);
      EXPECT_GT(p["vs_truth"]["rmse"].get<double>(), 0.0);
    }
    EXPECT_EQ(frames, (std::vector<int>{1, 2, 4, 5})) << kind["noise"];
    EXPECT_TRUE(fs::exists(out / (kind["noise"].get<std::string>() + "-mean.png")));
  }
  EXPECT_GT(report["twin_vs_truth"]["rmse"].get<double>(), 0.0);
  if (report["plots"]["status"] == "drawn") {
    EXPECT_TRUE(fs::exists(out / "converge.png"));
  }
  // Only the kind --noise names.
  fs::path one = freshDir("converge-one");
  c = runCli("converge --scene '" + sourcePath("scenes/plane.toml") + "' --filter stf-bilinear --noise white --frames 2 "
             "--width 32 --height 18 --spp 1 --quiet --out '" + one.string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  json single = readJson(one / "report.json");
  ASSERT_EQ(single["noise"].size(), 1u);
  EXPECT_EQ(single["noise"][0]["noise"], "white");
}

// Bad input is exit 2 with nothing written: a filter that is not stochastic, an unknown noise.
TEST(StfCli, ConvergeBadInput) {
  fs::path out = freshDir("converge-bad");
  Command c = runCli("converge --scene '" + sourcePath("scenes/plane.toml") + "' --filter trilinear --frames 2 --out '" +
                     out.string() + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("stochastic"), std::string::npos) << c.output;
  EXPECT_FALSE(folderHasFiles(out));
  c = runCli("converge --scene '" + sourcePath("scenes/plane.toml") + "' --filter stf-trilinear --noise pink --out '" +
             out.string() + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_FALSE(folderHasFiles(out));
  c = runCli("render --scene '" + sourcePath("scenes/plane.toml") + "' --filter stf-trilinear --ema 0.5 --out '" +
             (out / "x.png").string() + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_FALSE(folderHasFiles(out));
}

// compare gives each stochastic filter a second row, <filter>@N: the mean of N frames, closer to
// its twin than the single frame.
TEST(StfCli, CompareAccumulatedRows) {
  fs::path out = freshDir("compare");
  Command c = runCli("compare --scene '" + sourcePath("scenes/plane.toml") +
                     "' --filters stf-trilinear --accumulate 8 --frames 1 --width 48 --height 27 --spp 2 --quiet --out '" +
                     out.string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  json report = readJson(out / "report.json");
  std::map<std::string, json> rows;
  for (const json& f : report["filters"]) rows[f["name"].get<std::string>()] = f;
  ASSERT_TRUE(rows.count("stf-trilinear") && rows.count("stf-trilinear@8")) << report["filters"].dump();
  EXPECT_EQ(rows["stf-trilinear@8"]["accumulated_frames"], 8);
  EXPECT_LT(rows["stf-trilinear@8"]["vs_twin"]["rmse"].get<double>(), rows["stf-trilinear"]["vs_twin"]["rmse"].get<double>());
  EXPECT_TRUE(fs::exists(out / "stf-trilinear@8.png"));
}

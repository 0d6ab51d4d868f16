// test_flicker.cpp — the flicker metric (core/metrics.h) on made-up sequences with known answers.
// Tolerance: each luminance is a float sum of three products (a few ulp of values <= 1, < 3e-7);
// a frame term differences two of them per sequence, so 1e-6 bounds the rounding of every case.
#include "core/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

constexpr double kEps = 1e-6;

ImageF grey(int w, int h, float value) { return makeImage(w, h, glm::vec4(value, value, value, 1.0f)); }

// A deterministic image with varied colours in [0, 1].
ImageF pattern(int w, int h, float phase) {
  ImageF img = makeImage(w, h, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = glm::vec4(0.5f + 0.4f * std::sin(0.7f * float(x) + phase), float(y) / float(h),
                               0.5f + 0.4f * std::cos(0.3f * float(x * y)), 1.0f);
  return img;
}

ImageF plus(ImageF img, glm::vec3 d) {
  for (glm::vec4& p : img.pixels) p += glm::vec4(d, 0.0f);
  return img;
}

} // namespace

TEST(Flicker, LuminanceWeightsAreRec709) {
  EXPECT_FLOAT_EQ(luminance709({1, 0, 0, 1}), 0.2126f);
  EXPECT_FLOAT_EQ(luminance709({0, 1, 0, 1}), 0.7152f);
  EXPECT_FLOAT_EQ(luminance709({0, 0, 1, 1}), 0.0722f);
  EXPECT_NEAR(luminance709({0.3f, 0.3f, 0.3f, 0.0f}), 0.3f, 1e-7); // the weights sum to 1; alpha ignored
}

TEST(Flicker, StillSequenceIsZero) {
  // Image and truth differ (the error is large) but neither changes: flicker 0, change 0.
  std::vector<ImageF> images(5, pattern(16, 8, 0.0f)), truth(5, pattern(16, 8, 1.0f));
  auto f = sequenceFlicker(images, truth);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flicker, 0.0);
  EXPECT_EQ(f->change, 0.0);
}

TEST(Flicker, AlternatingPlusMinusAIsTwoA) {
  // Truth still at g; image g + a, g - a, g + a, ...: every step changes by 2a that the truth does
  // not, so each frame term and the mean are 2a; the image's own change is 2a too.
  const float g = 0.5f, a = 0.125f;
  std::vector<ImageF> images, truth;
  for (int t = 0; t < 6; ++t) {
    images.push_back(grey(8, 4, t % 2 ? g - a : g + a));
    truth.push_back(grey(8, 4, g));
  }
  auto f = sequenceFlicker(images, truth);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->flicker, 2.0 * a, kEps);
  EXPECT_NEAR(f->change, 2.0 * a, kEps);

  // Only red alternates: the luminance change is 0.2126 * 2a.
  std::vector<ImageF> red;
  for (int t = 0; t < 6; ++t) red.push_back(plus(grey(8, 4, g), {t % 2 ? -a : a, 0.0f, 0.0f}));
  EXPECT_NEAR(sequenceFlicker(red, truth)->flicker, 0.2126 * 2.0 * a, kEps);

  // Only the left half alternates: the mean over pixels halves it, to a.
  std::vector<ImageF> half;
  for (int t = 0; t < 6; ++t) {
    ImageF img = grey(8, 4, g);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) img.at(x, y) = glm::vec4(glm::vec3(t % 2 ? g - a : g + a), 1.0f);
    half.push_back(img);
  }
  EXPECT_NEAR(sequenceFlicker(half, truth)->flicker, a, kEps);
}

TEST(Flicker, MovingTruthCountsOnlyWhatItLacks) {
  // The truth brightens by c per frame.
  const float g = 0.25f, c = 0.0625f, a = 0.03125f;
  std::vector<ImageF> truth, steadyError, frozen, shimmer;
  ImageF base = pattern(12, 6, 0.5f);
  for (int t = 0; t < 5; ++t) {
    truth.push_back(plus(base, glm::vec3(g + float(t) * c)));
    steadyError.push_back(plus(truth.back(), {0.1f, -0.05f, 0.02f})); // I = R + e, e fixed
    frozen.push_back(plus(base, glm::vec3(g)));                        // I = R_0
    shimmer.push_back(plus(truth.back(), glm::vec3(t % 2 ? -a : a)));  // I = R + (-1)^t a
  }
  auto steady = sequenceFlicker(steadyError, truth);
  EXPECT_NEAR(steady->flicker, 0.0, kEps); // the error stays put: no flicker
  EXPECT_NEAR(steady->change, c, kEps);    // while the image moves with the truth
  auto still = sequenceFlicker(frozen, truth);
  EXPECT_NEAR(still->flicker, c, kEps);    // frozen: the truth's whole change is missing
  EXPECT_NEAR(still->change, 0.0, kEps);
  EXPECT_NEAR(sequenceFlicker(shimmer, truth)->flicker, 2.0 * a, kEps); // dI - dR = +-2a whatever c is
  EXPECT_NEAR(sequenceFlicker(truth, truth)->change, c, kEps);          // the truth's own change
  EXPECT_EQ(sequenceFlicker(truth, truth)->flicker, 0.0);
}

TEST(Flicker, MeanIsOverFramesOneToTMinusOne) {
  // Images 0, a, a, a against a still truth: frame terms a, 0, 0; T - 1 = 3 differences -> a / 3.
  const float a = 0.375f;
  std::vector<ImageF> images = {grey(4, 4, 0.0f), grey(4, 4, a), grey(4, 4, a), grey(4, 4, a)};
  std::vector<ImageF> truth(4, grey(4, 4, 0.5f));
  FlickerMeter meter;
  EXPECT_FALSE(addFlickerFrame(meter, images[0], truth[0])); // frame 0: nothing to compare with
  EXPECT_FALSE(flickerTotals(meter));
  auto first = addFlickerFrame(meter, images[1], truth[1]);
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->flicker, a, kEps);
  EXPECT_NEAR(addFlickerFrame(meter, images[2], truth[2])->flicker, 0.0, kEps);
  EXPECT_NEAR(addFlickerFrame(meter, images[3], truth[3])->flicker, 0.0, kEps);
  EXPECT_EQ(meter.frames, 4);
  EXPECT_NEAR(flickerTotals(meter)->flicker, a / 3.0, kEps);
  EXPECT_NEAR(sequenceFlicker(images, truth)->flicker, a / 3.0, kEps);
  EXPECT_FALSE(sequenceFlicker({}, {}));
}

TEST(Flicker, NonFinitePixelShows) {
  std::vector<ImageF> images(3, grey(4, 4, 0.5f)), truth(3, grey(4, 4, 0.5f));
  images[2].at(1, 1).g = std::nanf("");
  EXPECT_TRUE(std::isnan(sequenceFlicker(images, truth)->flicker));
}

// test_stochastic.cpp — the CPU side of the stochastic filters: the void-and-cluster blue-noise
// tile (core/blue_noise.h) and temporal accumulation (core/accumulate.h), with known answers.
#include "core/accumulate.h"
#include "core/blue_noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

namespace {

// Mean power of the DFT of `values` (size x size, mean removed) at the frequencies 0 < |f| <= radius,
// over the mean power of all non-zero frequencies (Parseval: sum of squares / n). White noise: ~1;
// blue noise: well below 1 (little low-frequency energy).
double lowFrequencyPowerRatio(const std::vector<double>& values, int size, int radius) {
  int n = size * size;
  double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double total = 0.0;
  for (double v : values) total += (v - mean) * (v - mean);
  double allMean = total * n / (n - 1); // sum over f != 0 of |X_f|^2 = n * sum (v - mean)^2
  double low = 0.0;
  int count = 0;
  for (int fy = -radius; fy <= radius; ++fy)
    for (int fx = -radius; fx <= radius; ++fx) {
      if ((fx == 0 && fy == 0) || fx * fx + fy * fy > radius * radius) continue;
      double re = 0.0, im = 0.0;
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          double a = -2.0 * M_PI * double(fx * x + fy * y) / size;
          double v = values[size_t(y) * size + x] - mean;
          re += v * std::cos(a);
          im += v * std::sin(a);
        }
      low += re * re + im * im;
      ++count;
    }
  return (low / count) / allMean;
}

// The binary pattern of the pixels whose rank is below k.
std::vector<double> threshold(const std::vector<int>& ranks, int k) {
  std::vector<double> pattern(ranks.size());
  for (size_t i = 0; i < ranks.size(); ++i) pattern[i] = ranks[i] < k ? 1.0 : 0.0;
  return pattern;
}

} // namespace

TEST(BlueNoise, RanksArePermutation) {
  for (int size : {8, 16, 64}) {
    std::vector<int> ranks = voidAndClusterRanks(size);
    std::vector<int> sorted = ranks;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected(size_t(size) * size);
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(sorted, expected) << "size " << size;
  }
}

TEST(BlueNoise, Deterministic) {
  EXPECT_EQ(voidAndClusterRanks(32), voidAndClusterRanks(32));
}

// Every threshold of the tile is blue: the low frequencies (|f| <= 8 of 64) hold a small fraction
// of the mean power. The same test on a shuffled (white) ordering gives about 1, so it can fail.
TEST(BlueNoise, ThresholdsHaveLittleLowFrequencyEnergy) {
  const int size = kBlueNoiseSize;
  std::vector<int> ranks = voidAndClusterRanks(size);
  for (int k : {size * size / 16, size * size / 4, size * size / 2, 3 * size * size / 4}) {
    double ratio = lowFrequencyPowerRatio(threshold(ranks, k), size, 8);
    std::printf("threshold %d: low-frequency power ratio %.4f\n", k, ratio);
    EXPECT_LT(ratio, 0.15) << "threshold " << k;
  }
  // Control: ranks in a random order (a Fisher-Yates shuffle driven by std::mt19937, whose output
  // the standard fixes) are white.
  std::vector<int> white(ranks.size());
  std::iota(white.begin(), white.end(), 0);
  std::mt19937 random(12345u);
  for (size_t i = white.size() - 1; i > 0; --i) std::swap(white[i], white[random() % (i + 1)]);
  double ratio = lowFrequencyPowerRatio(threshold(white, size * size / 2), size, 8);
  std::printf("white control: low-frequency power ratio %.4f\n", ratio);
  EXPECT_GT(ratio, 0.5);
}

// The tile's channels: (rank + 0.5) / n, channel k the rank tile shifted; all in (0, 1), and the
// four channels are different shifts (channel 0 unshifted).
TEST(BlueNoise, TileChannels) {
  const ImageF& tile = blueNoiseTile();
  const int size = kBlueNoiseSize;
  ASSERT_EQ(tile.width, size);
  ASSERT_EQ(tile.height, size);
  std::vector<int> ranks = voidAndClusterRanks(size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      EXPECT_FLOAT_EQ(tile.at(x, y).x, float((ranks[size_t(y) * size + x] + 0.5) / (size * size)));
      for (int c = 0; c < 4; ++c) {
        EXPECT_GT(tile.at(x, y)[c], 0.0f);
        EXPECT_LT(tile.at(x, y)[c], 1.0f);
      }
    }
  for (int c = 1; c < 4; ++c) {
    int same = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) same += tile.at(x, y)[c] == tile.at(x, y)[0];
    EXPECT_LT(same, size) << "channel " << c << " repeats channel 0";
  }
}

TEST(Accumulate, MeanOfFrames) {
  Accumulator a = makeAccumulator(2, 1, 0.0);
  for (float v : {1.0f, 2.0f, 3.0f, 4.0f}) addFrame(a, makeImage(2, 1, glm::vec4(v, 2.0f * v, -v, 1.0f)));
  ImageF mean = accumulatedImage(a);
  EXPECT_EQ(a.frames, 4);
  for (const glm::vec4& p : mean.pixels) {
    EXPECT_DOUBLE_EQ(p.x, 2.5);
    EXPECT_DOUBLE_EQ(p.y, 5.0);
    EXPECT_DOUBLE_EQ(p.z, -2.5);
    EXPECT_DOUBLE_EQ(p.w, 1.0);
  }
}

// EMA: y0 = x0, then y = (1 - a) y + a x: with a = 0.5 and frames 0, 1, 1: 0, 0.5, 0.75.
TEST(Accumulate, ExponentialMovingAverage) {
  Accumulator a = makeAccumulator(1, 1, 0.5);
  addFrame(a, makeImage(1, 1, glm::vec4(0.0f)));
  EXPECT_DOUBLE_EQ(accumulatedImage(a).pixels[0].x, 0.0);
  addFrame(a, makeImage(1, 1, glm::vec4(1.0f)));
  EXPECT_DOUBLE_EQ(accumulatedImage(a).pixels[0].x, 0.5);
  addFrame(a, makeImage(1, 1, glm::vec4(1.0f)));
  EXPECT_DOUBLE_EQ(accumulatedImage(a).pixels[0].x, 0.75);
  // The first frame is taken as is, whatever the weight.
  Accumulator b = makeAccumulator(1, 1, 0.1);
  addFrame(b, makeImage(1, 1, glm::vec4(3.0f)));
  EXPECT_DOUBLE_EQ(accumulatedImage(b).pixels[0].x, 3.0);
}

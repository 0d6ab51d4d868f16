// test_metrics.cpp — metrics (OIIO compare, p99, idiff-style diffs), heat maps, image files and
// contact sheets.
#include "core/image_io.h"
#include "core/metrics.h"
#include "core/sheet.h"
#include "test_util.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <limits>
#include <string>

namespace {

// A deterministic image with varied values in [0, 1].
ImageF pattern(int w, int h) {
  ImageF img = makeImage(w, h, glm::vec4(0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.at(x, y) = glm::vec4(float(x) / float(w - 1), float(y) / float(h - 1),
                               0.5f + 0.5f * std::sin(0.37f * float(x * y)), float((x + y) % 7) / 6.0f);
  return img;
}

float encode(float c) { // sRGB encode, for comparing in display space
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

size_t fileCount(const std::filesystem::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

} // namespace

// ---------------------------------------------------------------------------------------------
TEST(Metrics, IdenticalImages) {
  const ImageF a = pattern(37, 21);
  const ImageMetrics m = compareImages(a, a);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_TRUE(std::isinf(m.psnr) && m.psnr > 0); // OIIO: 20*log10(1/0) = +inf
  EXPECT_EQ(m.max, 0.0);
  EXPECT_EQ(m.p99, 0.0);
  EXPECT_EQ(m.meanAbs, 0.0);
  EXPECT_EQ(m.pixels, size_t(37 * 21));
  EXPECT_EQ(m.nonFinite, 0u);
}

TEST(Metrics, ConstantOffset) {
  // 0.1 everywhere on RGB: rmse = max = p99 = mean = 0.1, psnr = 20*log10(1/0.1) = 20 dB.
  const ImageF a = makeImage(64, 32, glm::vec4(0.3f, 0.5f, 0.7f, 1.0f));
  const ImageF b = makeImage(64, 32, glm::vec4(0.4f, 0.6f, 0.8f, 1.0f));
  const ImageMetrics m = compareImages(a, b);
  EXPECT_NEAR(m.rmse, 0.1, 1e-6);
  EXPECT_NEAR(m.psnr, 20.0, 1e-4);
  EXPECT_NEAR(m.max, 0.1, 1e-6);
  EXPECT_NEAR(m.p99, 0.1, 1e-6);
  EXPECT_NEAR(m.meanAbs, 0.1, 1e-6);
}

TEST(Metrics, AlphaIgnored) {
  const ImageF a = makeImage(8, 8, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const ImageF b = makeImage(8, 8, glm::vec4(0.5f, 0.5f, 0.5f, 0.0f));
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.max, 0.0);
}

TEST(Metrics, PsnrPeakAboveOne) {
  // OIIO's peak is max(1, largest value): values 2.0 vs 2.1 give 20*log10(2.1/0.1).
  const ImageF a = makeImage(4, 4, glm::vec4(2.0f, 2.0f, 2.0f, 1.0f));
  const ImageF b = makeImage(4, 4, glm::vec4(2.1f, 2.1f, 2.1f, 1.0f));
  EXPECT_NEAR(compareImages(a, b).psnr, 20.0 * std::log10(2.1 / 0.1), 1e-3);
}

TEST(Metrics, P99NearestRank) {
  // 100 x 100 = 10000 pixels. Nearest rank: p99 = sorted[ceil(0.99 * 10000) - 1] = sorted[9899].
  // (a) exactly 1% (100 pixels) with error 1: sorted[9900..9999] = 1, sorted[9899] = 0 -> p99 = 0.
  // (b) 101 pixels with error 1: sorted[9899..9999] = 1 -> p99 = 1.
  const ImageF a = makeImage(100, 100, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  ImageF b = a;
  for (int i = 0; i < 100; ++i) b.pixels[size_t(i) * 97].g = 1.0f; // error in one channel suffices
  ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.p99, 0.0);
  EXPECT_NEAR(m.max, 1.0, 1e-9);
  EXPECT_NEAR(m.rmse, std::sqrt(100.0 / 30000.0), 1e-7); // 100 unit errors over 3 * 10000 values
  b.pixels[9999].b = 1.0f;
  m = compareImages(a, b);
  EXPECT_EQ(m.p99, 1.0);
}

TEST(Metrics, P99Ramp) {
  // 200 pixels with errors 0.005 * i (i = 0..199): rank ceil(0.99 * 200) = 198 -> error 0.005 * 197.
  ImageF a = makeImage(200, 1, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  ImageF b = a;
  for (int i = 0; i < 200; ++i) b.pixels[size_t(i)].r = 0.005f * float(i);
  EXPECT_NEAR(compareImages(a, b).p99, 0.005 * 197, 1e-6);
}

TEST(Metrics, NonFiniteCounted) {
  ImageF a = makeImage(10, 10, glm::vec4(0.5f));
  ImageF b = a;
  b.pixels[3].r = std::numeric_limits<float>::quiet_NaN();
  b.pixels[7].g = std::numeric_limits<float>::infinity();
  a.pixels[7].g = 1.0f; // same pixel in both: counted once
  a.pixels[50].a = std::numeric_limits<float>::quiet_NaN(); // alpha is ignored
  const ImageMetrics m = compareImages(a, b);
  EXPECT_EQ(m.nonFinite, 2u);
  // 2 of 100 pixels rank as infinite errors: sorted[ceil(99) - 1] = sorted[98] is one of them.
  EXPECT_TRUE(std::isinf(m.p99));
}

// ---------------------------------------------------------------------------------------------
TEST(MetricsDiff, IdenticalPasses) {
  const ImageF a = pattern(16, 16);
  const DiffStats s = diffImages(a, a);
  EXPECT_TRUE(s.pass);
  EXPECT_EQ(s.failCount, 0u);
  EXPECT_EQ(s.maxError, 0.0);
}

TEST(MetricsDiff, ExactlyAtFailThresholdPasses) {
  // Differences of exactly `fail` (0 vs the float 0.004f) do not count as failing pixels.
  const DiffTolerance tol;
  const ImageF a = makeImage(100, 100, glm::vec4(0.0f));
  const ImageF b = makeImage(100, 100, glm::vec4(tol.fail));
  DiffStats s = diffImages(b, a, tol);
  EXPECT_TRUE(s.pass);
  EXPECT_EQ(s.failCount, 0u);
  EXPECT_NEAR(s.maxError, tol.fail, 1e-9);
  // Just above: every pixel fails.
  const ImageF c = makeImage(100, 100, glm::vec4(std::nextafter(tol.fail, 1.0f)));
  s = diffImages(c, a, tol);
  EXPECT_FALSE(s.pass);
  EXPECT_EQ(s.failCount, 10000u);
  EXPECT_NEAR(s.failPercent, 100.0, 1e-9);
}

TEST(MetricsDiff, FailPercentEdge) {
  // 10000 pixels, failPercent 0.02% -> 2 failing pixels allowed (below hardfail), 3 not.
  const DiffTolerance tol;
  const ImageF ref = makeImage(100, 100, glm::vec4(0.0f));
  ImageF res = ref;
  res.pixels[10].r = 0.01f; // > fail, < hardfail
  res.pixels[20].a = 0.01f; // alpha counts too, as in idiff
  DiffStats s = diffImages(res, ref, tol);
  EXPECT_EQ(s.failCount, 2u);
  EXPECT_DOUBLE_EQ(s.failPercent, 0.02);
  EXPECT_TRUE(s.pass);
  res.pixels[30].b = 0.01f;
  s = diffImages(res, ref, tol);
  EXPECT_EQ(s.failCount, 3u);
  EXPECT_FALSE(s.pass);
}

TEST(MetricsDiff, HardFailEdge) {
  // One pixel exactly at hardfail passes (1 of 10000 = 0.01% <= 0.02%); just above fails.
  const DiffTolerance tol;
  const ImageF ref = makeImage(100, 100, glm::vec4(0.0f));
  ImageF res = ref;
  res.pixels[5].g = tol.hardFail;
  DiffStats s = diffImages(res, ref, tol);
  EXPECT_TRUE(s.pass);
  EXPECT_EQ(s.failCount, 1u);
  res.pixels[5].g = std::nextafter(tol.hardFail, 1.0f);
  s = diffImages(res, ref, tol);
  EXPECT_FALSE(s.pass);
}

TEST(MetricsDiff, NanAndSizeMismatchFail) {
  const ImageF ref = makeImage(10, 10, glm::vec4(0.0f));
  ImageF res = ref;
  res.pixels[0].r = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(diffImages(res, ref).pass);
  EXPECT_FALSE(diffImages(makeImage(10, 11, glm::vec4(0.0f)), ref).pass);
}

// ---------------------------------------------------------------------------------------------
TEST(MetricsHeatMap, ZeroErrorIsFirstColour) {
  // First colour of OIIO's "inferno" (linear values), straight from color_map of t = 0.
  OIIO::ImageBuf zero(OIIO::ImageSpec(1, 1, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::zero(zero);
  const OIIO::ImageBuf first = OIIO::ImageBufAlgo::color_map(zero, 0, kHeatMapColorMap);
  float c[3];
  first.getpixel(0, 0, c, 3);
  EXPECT_LT(c[0] + c[1] + c[2], 0.01f); // inferno starts near black

  const ImageF a = pattern(9, 7);
  const ImageF map = errorHeatMap(a, a);
  ASSERT_EQ(map.width, 9);
  ASSERT_EQ(map.height, 7);
  for (const glm::vec4& p : map.pixels) {
    EXPECT_FLOAT_EQ(p.r, c[0]);
    EXPECT_FLOAT_EQ(p.g, c[1]);
    EXPECT_FLOAT_EQ(p.b, c[2]);
    EXPECT_EQ(p.a, 1.0f);
  }
}

TEST(MetricsHeatMap, FixedScaleSaturates) {
  // Errors at and above kHeatMapScaleMax map to the last colour; half the scale is in between.
  const ImageF a = makeImage(3, 1, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  ImageF b = a;
  b.pixels[0].r = kHeatMapScaleMax;
  b.pixels[1].r = 4.0f * kHeatMapScaleMax;
  b.pixels[2].r = 0.5f * kHeatMapScaleMax;
  const ImageF map = errorHeatMap(a, b);
  EXPECT_FLOAT_EQ(map.pixels[0].r, map.pixels[1].r);
  EXPECT_FLOAT_EQ(map.pixels[0].g, map.pixels[1].g);
  const float lum0 = map.pixels[0].r + map.pixels[0].g + map.pixels[0].b;
  const float lum2 = map.pixels[2].r + map.pixels[2].g + map.pixels[2].b;
  EXPECT_LT(lum2, lum0);
  EXPECT_GT(lum2, 0.05f);
}

TEST(MetricsHeatMap, AbsDiffScaled) {
  const ImageF a = makeImage(2, 2, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const ImageF b = makeImage(2, 2, glm::vec4(0.4f, 0.5f, 0.55f, 0.0f));
  const ImageF d = absDiffImage(a, b);
  EXPECT_NEAR(d.pixels[0].r, kAbsDiffScale * 0.1f, 1e-5);
  EXPECT_NEAR(d.pixels[0].g, 0.0f, 1e-7);
  EXPECT_NEAR(d.pixels[0].b, kAbsDiffScale * 0.05f, 1e-5);
  EXPECT_EQ(d.pixels[0].a, 1.0f);
}

// ---------------------------------------------------------------------------------------------
TEST(ImageIo, PngRoundTrip) {
  const auto dir = testTempDir("texfilter-metrics-png");
  const std::string path = (dir / "img.png").string();
  const ImageF a = pattern(33, 17);
  std::string error;
  ASSERT_TRUE(writeImage(a, path, error)) << error;
  EXPECT_EQ(fileCount(dir), 1u); // no temporary left
  ImageF b;
  ASSERT_TRUE(readImage(b, path, error)) << error;
  ASSERT_EQ(b.width, a.width);
  ASSERT_EQ(b.height, a.height);
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) // within half a code value in sRGB (round to nearest)
      ASSERT_NEAR(encode(b.pixels[i][c]), encode(a.pixels[i][c]), 0.5f / 255.0f + 1e-5f) << i << " " << c;
    ASSERT_NEAR(b.pixels[i].a, a.pixels[i].a, 0.5f / 255.0f + 1e-5f); // alpha linear
  }
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, PngIsSrgbEncoded) {
  // Byte 128 is sRGB 128/255 = 0.501961, i.e. linear ((0.501961 + 0.055) / 1.055)^2.4 = 0.215861.
  const auto dir = testTempDir("texfilter-metrics-srgb");
  const std::string path = (dir / "grey.png").string();
  std::string error;
  ASSERT_TRUE(writeImage(makeImage(2, 2, glm::vec4(0.215861f, 0.0f, 1.0f, 0.5f)), path, error)) << error;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf raw(path, 0, 0, nullptr, &config);
  float p[4];
  raw.getpixel(0, 0, p, 4);
  ASSERT_FALSE(raw.has_error()) << raw.geterror();
  EXPECT_NEAR(p[0] * 255.0f, 128.0f, 1e-3);
  EXPECT_NEAR(p[1] * 255.0f, 0.0f, 1e-3);
  EXPECT_NEAR(p[2] * 255.0f, 255.0f, 1e-3);
  EXPECT_NEAR(p[3] * 255.0f, 128.0f, 1e-3); // alpha 0.5 linear -> 127.5 -> 128
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, ExrRoundTrip) {
  const auto dir = testTempDir("texfilter-metrics-exr");
  const std::string path = (dir / "img.exr").string();
  ImageF a = pattern(20, 12);
  a.pixels[0] = glm::vec4(3.5f, 100.0f, 0.001f, 1.0f); // HDR and small values survive
  std::string error;
  ASSERT_TRUE(writeImage(a, path, error)) << error;
  EXPECT_EQ(fileCount(dir), 1u);
  ImageF b;
  ASSERT_TRUE(readImage(b, path, error)) << error;
  ASSERT_EQ(b.pixels.size(), a.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c) // half: 11-bit significand, relative error <= 2^-11
      ASSERT_NEAR(b.pixels[i][c], a.pixels[i][c], std::abs(a.pixels[i][c]) * (1.0f / 2048.0f) + 1e-7f);
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, OverwriteReplaces) {
  const auto dir = testTempDir("texfilter-metrics-overwrite");
  const std::string path = (dir / "img.png").string();
  std::string error;
  ASSERT_TRUE(writeImage(makeImage(4, 4, glm::vec4(0.0f)), path, error)) << error;
  ASSERT_TRUE(writeImage(makeImage(6, 5, glm::vec4(1.0f)), path, error)) << error;
  ImageF b;
  ASSERT_TRUE(readImage(b, path, error)) << error;
  EXPECT_EQ(b.width, 6);
  EXPECT_EQ(fileCount(dir), 1u);
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, UnwritableDirFails) {
  const auto dir = testTempDir("texfilter-metrics-unwritable");
  const ImageF a = makeImage(4, 4, glm::vec4(0.5f));
  std::string error;
  // A folder that does not exist.
  const std::string missing = (dir / "no-such-dir" / "img.png").string();
  EXPECT_FALSE(writeImage(a, missing, error));
  EXPECT_NE(error.find(missing), std::string::npos) << error;
  // A "folder" that is a regular file (fails even as root, unlike a read-only mode).
  const auto file = dir / "file";
  { std::FILE* f = std::fopen(file.c_str(), "w"); ASSERT_TRUE(f); std::fclose(f); }
  error.clear();
  EXPECT_FALSE(writeImage(a, (file / "img.exr").string(), error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(fileCount(dir), 1u); // only "file": nothing else written
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, UnknownExtensionFails) {
  const auto dir = testTempDir("texfilter-metrics-ext");
  std::string error;
  EXPECT_FALSE(writeImage(makeImage(4, 4, glm::vec4(0.5f)), (dir / "img.jpg").string(), error));
  EXPECT_NE(error.find(".jpg"), std::string::npos) << error;
  EXPECT_FALSE(writeImage(makeImage(4, 4, glm::vec4(0.5f)), (dir / "img").string(), error));
  EXPECT_EQ(fileCount(dir), 0u);
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, ReadMissingFails) {
  ImageF b;
  std::string error;
  EXPECT_FALSE(readImage(b, "/nonexistent/texfilter.png", error));
  EXPECT_NE(error.find("/nonexistent/texfilter.png"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
TEST(ImageIo, AnimatedGifFramesAndDelay) {
  // Three solid frames (a palette holds each colour exactly) and a two-colour one: OpenImageIO
  // writes one subimage per frame, with the frame rate as FramesPerSecond (delay 1/10 s).
  const std::filesystem::path dir = testTempDir("texfilter-gif");
  const std::string path = (dir / "anim.gif").string();
  GifWriter gif;
  std::string error;
  ASSERT_TRUE(beginGif(gif, path, 8, 4, 10, error)) << error;
  const glm::vec4 colours[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  for (const glm::vec4& c : colours) ASSERT_TRUE(addGifFrame(gif, makeImage(8, 4, c), error)) << error;
  ImageF halves = makeImage(8, 4, glm::vec4(0, 0, 0, 1));
  for (int y = 0; y < 4; ++y)
    for (int x = 4; x < 8; ++x) halves.at(x, y) = glm::vec4(1.0f);
  ASSERT_TRUE(addGifFrame(gif, halves, error)) << error;
  EXPECT_FALSE(std::filesystem::exists(path)) << "only the temporary exists until finishGif";
  ASSERT_TRUE(finishGif(gif, error)) << error;
  EXPECT_EQ(fileCount(dir), 1u) << "the temporary was renamed";

  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  int subimages = 0;
  for (; in->seek_subimage(subimages, 0); ++subimages) {
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 8);
    EXPECT_EQ(spec.height, 4);
    const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
    ASSERT_NE(fps, nullptr);
    EXPECT_EQ(fps->get<int>(0) / fps->get<int>(1), 10);
    std::vector<uint8_t> px(size_t(8) * 4 * spec.nchannels);
    ASSERT_TRUE(in->read_image(subimages, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data()));
    auto rgb = [&](int x, int y) {
      const uint8_t* p = &px[(size_t(y) * 8 + x) * spec.nchannels];
      return glm::ivec3(p[0], p[1], p[2]);
    };
    if (subimages < 3) {
      EXPECT_EQ(rgb(5, 2), glm::ivec3(glm::vec3(colours[subimages]) * 255.0f)) << "frame " << subimages;
    } else {
      EXPECT_EQ(rgb(1, 1), glm::ivec3(0, 0, 0));
      EXPECT_EQ(rgb(6, 1), glm::ivec3(255, 255, 255));
    }
  }
  EXPECT_EQ(subimages, 4);
  in->close();

  // A frame of the wrong size is an error; abandoning leaves nothing behind.
  const std::string other = (dir / "bad.gif").string();
  ASSERT_TRUE(beginGif(gif, other, 8, 4, 10, error)) << error;
  ASSERT_TRUE(addGifFrame(gif, makeImage(8, 4, glm::vec4(1.0f)), error)) << error;
  EXPECT_FALSE(addGifFrame(gif, makeImage(4, 4, glm::vec4(1.0f)), error));
  EXPECT_NE(error.find("bad.gif"), std::string::npos) << error;
  abandonGif(gif);
  EXPECT_EQ(fileCount(dir), 1u);
  EXPECT_FALSE(beginGif(gif, (dir / "x.png").string(), 8, 4, 10, error));
  std::filesystem::remove_all(dir);
}

TEST(Sheet, SizeAndLabels) {
  const ImageF ref = makeImage(160, 90, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  const ImageF other = pattern(160, 90);
  const std::vector<SheetTile> tiles = {
      {&ref, "supersample", "reference"},
      {&other, "trilinear", "RMSE 0.0123  4.56 ms"},
      {&other, "hw-nearest", "RMSE 0.0456  1.23 ms"},
  };
  const int tileWidth = 120, columns = 2;
  const ImageF sheet = contactSheet(tiles, columns, tileWidth);
  const int gap = 4, tileHeight = 68; // 120 * 90 / 160 = 67.5 -> 68
  const int label = sheetLabelHeight(tileWidth);
  EXPECT_EQ(sheet.width, gap + columns * (tileWidth + gap));
  EXPECT_EQ(sheet.height, gap + 2 * (tileHeight + label + gap));

  // The reference sits top left, resized but still its grey.
  EXPECT_NEAR(sheet.at(gap + 60, gap + 34).r, 0.8f, 1e-3);
  // The label strip under the first tile has bright (text) pixels on a dark background.
  int bright = 0, dark = 0;
  for (int y = gap + tileHeight; y < gap + tileHeight + label; ++y)
    for (int x = gap; x < gap + tileWidth; ++x) {
      const float v = sheet.at(x, y).r;
      bright += v > 0.5f;
      dark += v < 0.05f;
    }
  EXPECT_GT(bright, 20);
  EXPECT_GT(dark, bright);
  // Alpha is 1 everywhere; nothing non-finite.
  for (const glm::vec4& p : sheet.pixels) {
    ASSERT_EQ(p.a, 1.0f);
    ASSERT_TRUE(std::isfinite(p.r) && p.r >= 0.0f);
  }
  // The empty cell (row 2, column 2) stays background.
  EXPECT_NEAR(sheet.at(gap + tileWidth + gap + 60, gap + tileHeight + label + gap + 30).r, 0.01f, 1e-4);
}

TEST(Sheet, Empty) {
  EXPECT_EQ(contactSheet({}, 3, 100).pixels.size(), 0u);
}

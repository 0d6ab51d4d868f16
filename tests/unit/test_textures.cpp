// test_textures.cpp — procedural textures, image files, mip chains and ripmaps.
#include "test_util.h"
#include "core/image_io.h"
#include "core/textures.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

namespace {

glm::dvec4 meanOf(const ImageF& image) {
  glm::dvec4 sum(0.0);
  for (const glm::vec4& p : image.pixels)
    sum += glm::dvec4(p);
  return sum / double(image.pixels.size());
}

// Deterministic pseudo-random image (values in [0, 1)).
ImageF noiseImage(int width, int height, uint32_t seed) {
  ImageF image;
  image.width = width;
  image.height = height;
  uint32_t state = seed;
  auto next = [&] {
    state = state * 1664525u + 1013904223u; // Numerical Recipes LCG
    return float(state >> 8) / float(1u << 24);
  };
  for (int i = 0; i < width * height; ++i)
    image.pixels.push_back(glm::vec4(next(), next(), next(), next()));
  return image;
}

void expectMeanNear(const ImageF& a, const ImageF& b, double tolerance) {
  glm::dvec4 ma = meanOf(a), mb = meanOf(b);
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(ma[c], mb[c], tolerance) << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
}

// Encodes a linear value to an 8-bit sRGB code.
int srgbCodeOf(float linear) { return int(std::lround(linearToSrgb(linear) * 255.0f)); }

} // namespace

TEST(TextureSrgb, RoundTripsEveryCode) {
  for (int code = 0; code < 256; ++code)
    EXPECT_EQ(srgbCodeOf(srgbToLinear(code / 255.0f)), code);
  EXPECT_FLOAT_EQ(srgbToLinear(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-5f);
}

TEST(TextureProcedural, CheckerHasTwoExactSrgbColours) {
  TextureDesc desc;
  desc.kind = TextureKind::Checker;
  desc.size = 64;
  desc.squares = 8;
  ImageF image = makeProceduralBase(desc);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 64);
  glm::vec4 light = image.at(0, 0), dark = image.at(8, 0);
  EXPECT_EQ(light, glm::vec4(1.0f));
  EXPECT_NE(light, dark);
  EXPECT_EQ(dark.r, dark.g);
  EXPECT_LT(dark.r, 0.2f);
  EXPECT_EQ(dark.a, 1.0f);
  EXPECT_FLOAT_EQ(srgbToLinear(float(srgbCodeOf(dark.r)) / 255.0f), dark.r); // survives Srgb8
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      EXPECT_EQ(image.at(x, y), ((x / 8 + y / 8) % 2 == 0) ? light : dark);
}

TEST(TextureProcedural, CheckerNpotSize) {
  TextureDesc desc;
  desc.kind = TextureKind::Checker;
  desc.size = 13;
  desc.squares = 3;
  ImageF image = makeProceduralBase(desc);
  EXPECT_EQ(image.width, 13);
  EXPECT_EQ(image.at(0, 0), image.at(12, 12)); // (0+0) and (2+2) squares: same colour
  EXPECT_NE(image.at(0, 0), image.at(6, 0));   // squares 0 and 1 (6 * 3 / 13 = 1)
}

TEST(TextureProcedural, ZoneplateIsARadialChirp) {
  TextureDesc desc;
  desc.kind = TextureKind::Zoneplate;
  desc.size = 256;
  desc.srgb = false;
  ImageF image = makeProceduralBase(desc);
  // Near the centre r^2 ~ 0.5: cos ~ 1, so the value is ~1.
  EXPECT_NEAR(image.at(128, 128).r, 1.0f, 1e-3f);
  for (const glm::vec4& p : image.pixels) {
    EXPECT_GE(p.r, 0.0f);
    EXPECT_LE(p.r, 1.0f);
    EXPECT_EQ(p.r, p.g);
  }
  // 0.5 + 0.5 cos(k r^2) with k = pi / size: the phase step between neighbours, 2 k r, reaches pi
  // (Nyquist) at r = size / 2.
  const float k = 3.14159265f / 256.0f;
  for (int x : {0, 17, 128, 200, 255}) {
    float dx = x + 0.5f - 128.0f, dy = 40 + 0.5f - 128.0f;
    EXPECT_NEAR(image.at(x, 40).r, 0.5f + 0.5f * std::cos(k * (dx * dx + dy * dy)), 1e-4f);
  }
  EXPECT_NEAR(2.0f * k * 128.0f, 3.14159265f, 1e-6f);
  EXPECT_NEAR(meanOf(image).r, 0.5, 0.05);

  desc.srgb = true; // values must survive an Srgb8 upload
  ImageF quantized = makeProceduralBase(desc);
  for (const glm::vec4& p : quantized.pixels)
    EXPECT_EQ(srgbToLinear(float(srgbCodeOf(p.r)) / 255.0f), p.r);
}

TEST(TextureProcedural, MiplevelColoursAreDistinctAndExact) {
  std::set<std::tuple<float, float, float>> seen;
  for (int level = 0; level < 14; ++level) {
    glm::vec4 c = miplevelColor(level);
    EXPECT_EQ(c.a, 1.0f);
    seen.insert({c.r, c.g, c.b});
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(srgbToLinear(float(srgbCodeOf(c[i])) / 255.0f), c[i]);
  }
  EXPECT_EQ(seen.size(), 14u);
}

TEST(TextureScene, MiplevelsChainIsOneColourPerLevel) {
  TextureDesc desc;
  desc.kind = TextureKind::Miplevels;
  desc.size = 512;
  TextureData tex;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(tex, desc, error)) << error;
  EXPECT_EQ(tex.format, TexelFormat::Srgb8);
  ASSERT_EQ(tex.levels.size(), 10u);
  for (size_t k = 0; k < tex.levels.size(); ++k) {
    EXPECT_EQ(tex.levels[k].width, 512 >> k);
    for (const glm::vec4& p : tex.levels[k].pixels)
      ASSERT_EQ(p, miplevelColor(int(k))) << "level " << k;
  }
}

TEST(TextureScene, FormatsAndWrap) {
  TextureDesc desc;
  desc.kind = TextureKind::Checker;
  desc.size = 16;
  desc.wrap = WrapMode::Mirror;
  TextureData tex;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(tex, desc, error)) << error;
  EXPECT_EQ(tex.format, TexelFormat::Srgb8);
  EXPECT_EQ(tex.wrap, WrapMode::Mirror);
  EXPECT_EQ(tex.levels.size(), 5u);
  desc.srgb = false;
  ASSERT_TRUE(buildSceneTexture(tex, desc, error)) << error;
  EXPECT_EQ(tex.format, TexelFormat::Float32);
}

// loadImageFile on a file texture at `path` with the scene's srgb (fromFile: the key left out).
static bool loadFile(ImageF& image, TexelFormat& format, const std::string& path, bool srgb, bool fromFile,
                     std::string& error) {
  TextureDesc desc;
  desc.kind = TextureKind::File;
  desc.path = path;
  desc.srgb = srgb;
  desc.srgbFromFile = fromFile;
  return loadImageFile(image, format, desc, error);
}

TEST(TextureFile, LoadsPngWrittenWithOiio) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-png");
  std::filesystem::path path = dir / "grey2x2.png";
  {
    const unsigned char pixels[4] = {0, 128, 255, 64}; // one grey channel
    OIIO::ImageSpec spec(2, 2, 1, OIIO::TypeDesc::UINT8);
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels));
    out->close();
  }
  ImageF image;
  TexelFormat format = TexelFormat::Float32;
  std::string error;
  ASSERT_TRUE(loadFile(image, format, path.string(), true, false, error)) << error;
  EXPECT_EQ(format, TexelFormat::Srgb8);
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 2);
  EXPECT_FLOAT_EQ(image.at(1, 0).r, srgbToLinear(128.0f / 255.0f)); // decoded from sRGB
  EXPECT_EQ(image.at(1, 0).r, image.at(1, 0).b);                     // grey -> rgb
  EXPECT_EQ(image.at(0, 1), glm::vec4(1.0f));                        // missing alpha -> 1

  ASSERT_TRUE(loadFile(image, format, path.string(), false, false, error)) << error;
  EXPECT_EQ(format, TexelFormat::Unorm8);
  EXPECT_FLOAT_EQ(image.at(1, 0).r, 128.0f / 255.0f);

  TextureDesc desc;
  desc.kind = TextureKind::File;
  desc.path = path.string();
  TextureData tex;
  ASSERT_TRUE(buildSceneTexture(tex, desc, error)) << error;
  EXPECT_EQ(tex.levels.size(), 2u);
  EXPECT_EQ(tex.format, TexelFormat::Srgb8);
  std::filesystem::remove_all(dir);
}

TEST(TextureFile, FloatFilesAreLinear) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-exr");
  std::filesystem::path path = dir / "rgba.exr";
  {
    const float pixels[4] = {0.5f, 2.0f, 0.25f, 0.75f};
    OIIO::ImageSpec spec(1, 1, 4, OIIO::TypeDesc::HALF);
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels));
    out->close();
  }
  ImageF image;
  TexelFormat format = TexelFormat::Srgb8;
  std::string error;
  ASSERT_TRUE(loadFile(image, format, path.string(), true, false, error)) << error;
  EXPECT_EQ(format, TexelFormat::Float32);
  EXPECT_EQ(image.at(0, 0), glm::vec4(0.5f, 2.0f, 0.25f, 0.75f));
  std::filesystem::remove_all(dir);
}

TEST(TextureFile, MissingAndGarbageFilesFail) {
  ImageF image;
  TexelFormat format;
  std::string error;
  const std::filesystem::path dir = testTempDir("texfilter-textures-bad-files");
  std::string missing = (dir / "no-such-file.png").string();
  EXPECT_FALSE(loadFile(image, format, missing, true, false, error));
  EXPECT_EQ(error.rfind(missing, 0), 0u) << error;

  std::filesystem::path garbage = dir / "garbage.png";
  std::ofstream(garbage, std::ios::binary) << "this is not an image at all";
  error.clear();
  EXPECT_FALSE(loadFile(image, format, garbage.string(), true, false, error));
  EXPECT_EQ(error.rfind(garbage.string(), 0), 0u) << error;
  std::filesystem::remove_all(dir);
}

// The header's size is checked before anything is allocated: a 69-byte PNG that claims
// 100000 x 100000 used to abort with std::bad_alloc (and 30000 x 30000 took 3.7 GB before failing).
TEST(TextureFile, HeaderSizeIsCheckedBeforeAllocating) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-header");
  const std::filesystem::path huge = dir / "huge.png", big = dir / "big.png";
  std::ofstream(huge, std::ios::binary) << pngClaimingSize(100000, 100000);
  std::ofstream(big, std::ios::binary) << pngClaimingSize(30000, 30000);
  ImageF image;
  TexelFormat format;
  std::string error;
  rusage before = {}, after = {};
  getrusage(RUSAGE_SELF, &before);
  EXPECT_FALSE(loadFile(image, format, huge.string(), true, false, error));
  EXPECT_EQ(error, huge.string() + ": the header describes a 100000 x 100000 image with 3 channel(s); a texture file "
                                   "must be 2D, 1 to 8192 pixels a side");
  EXPECT_FALSE(loadFile(image, format, big.string(), true, false, error));
  EXPECT_NE(error.find("30000 x 30000"), std::string::npos) << error;
  EXPECT_FALSE(readImage(image, huge.string(), error)); // the test's reader: up to kMaxOutputSize
  EXPECT_NE(error.find("1 to 16384 pixels a side"), std::string::npos) << error;
  getrusage(RUSAGE_SELF, &after);
  // ru_maxrss is in KiB: the peak grew by far less than one such image's first row of floats.
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 64 * 1024);
  std::filesystem::remove_all(dir);
}

TEST(TextureFile, SpecialFilesAreRefusedUnopened) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-special");
  const std::filesystem::path fifo = dir / "fifo.png";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ImageF image;
  TexelFormat format;
  std::string error;
  EXPECT_FALSE(loadFile(image, format, fifo.string(), true, false, error)); // opening it would block
  EXPECT_EQ(error, fifo.string() + ": is a FIFO (named pipe), not a texture file");
  EXPECT_FALSE(loadFile(image, format, dir.string(), true, false, error));
  EXPECT_EQ(error, dir.string() + ": is a folder, not a texture file");
  EXPECT_FALSE(readImage(image, "/dev/zero", error));
  EXPECT_EQ(error, "/dev/zero: is a device, not an image file");
  std::filesystem::remove_all(dir);
}

TEST(MipChain, LevelCount) {
  EXPECT_EQ(mipLevelCount(1, 1), 1);
  EXPECT_EQ(mipLevelCount(2, 1), 2);
  EXPECT_EQ(mipLevelCount(512, 512), 10);
  EXPECT_EQ(mipLevelCount(13, 7), 4);
  EXPECT_EQ(mipLevelCount(1, 1000), 10);
}

TEST(MipChain, NpotLevelSizes) {
  std::vector<ImageF> levels = buildMipChain(noiseImage(13, 7, 1));
  const int expected[][2] = {{13, 7}, {6, 3}, {3, 1}, {1, 1}};
  ASSERT_EQ(levels.size(), 4u);
  for (size_t k = 0; k < levels.size(); ++k) {
    EXPECT_EQ(levels[k].width, expected[k][0]);
    EXPECT_EQ(levels[k].height, expected[k][1]);
    EXPECT_EQ(levels[k].pixels.size(), size_t(expected[k][0] * expected[k][1]));
  }
}

TEST(MipChain, MeanPreservedForEveryLevel) {
  // NPOT, non-square and 1xN / Nx1: the footprint box keeps every level's mean at level 0's
  // (the requirement is 1/255; the box's only error is float rounding, so 1e-5; docs/scenes.md).
  const int sizes[][2] = {{13, 7}, {16, 16}, {5, 3}, {1, 9}, {9, 1}, {1, 1000}, {1000, 1}, {100, 37}, {255, 256}};
  for (const auto& size : sizes) {
    std::vector<ImageF> levels = buildMipChain(noiseImage(size[0], size[1], 7));
    for (size_t k = 1; k < levels.size(); ++k)
      expectMeanNear(levels[k], levels[0], 1e-5);
  }
}

TEST(MipChain, EvenSizesAreExactBoxAverages) {
  ImageF base = noiseImage(8, 6, 3);
  ImageF half = downsample(base, 4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      glm::vec4 box = (base.at(2 * x, 2 * y) + base.at(2 * x + 1, 2 * y) + base.at(2 * x, 2 * y + 1) +
                       base.at(2 * x + 1, 2 * y + 1)) * 0.25f;
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(half.at(x, y)[c], box[c], 1e-7f);
    }
}

TEST(MipChain, OddSizeUsesFootprintWeights) {
  // 3 -> 1 texel: each source texel covers a third of the footprint.
  ImageF row;
  row.width = 3;
  row.height = 1;
  row.pixels = {glm::vec4(0.0f), glm::vec4(3.0f), glm::vec4(6.0f)};
  EXPECT_NEAR(downsample(row, 1, 1).at(0, 0).r, 3.0f, 1e-6f);
  // 5 -> 2: footprints [0, 2.5) and [2.5, 5): weights (0.4, 0.4, 0.2) and (0.2, 0.4, 0.4).
  row.width = 5;
  row.pixels = {glm::vec4(1.0f), glm::vec4(2.0f), glm::vec4(3.0f), glm::vec4(4.0f), glm::vec4(5.0f)};
  ImageF half = downsample(row, 2, 1);
  EXPECT_NEAR(half.at(0, 0).r, 0.4f * 1 + 0.4f * 2 + 0.2f * 3, 1e-6f);
  EXPECT_NEAR(half.at(1, 0).r, 0.2f * 3 + 0.4f * 4 + 0.4f * 5, 1e-6f);
}

TEST(MipChain, SrgbDecodedBeforeAveraging) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-srgb-mips");
  std::filesystem::path path = dir / "blackwhite.png";
  {
    const unsigned char pixels[6] = {0, 0, 0, 255, 255, 255};
    OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::UINT8);
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out && out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels));
    out->close();
  }
  TextureDesc desc;
  desc.kind = TextureKind::File;
  desc.path = path.string();
  desc.srgb = true;
  TextureData tex;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(tex, desc, error)) << error;
  ASSERT_EQ(tex.levels.size(), 2u);
  // The average of linear 0 and 1 is linear 0.5 (sRGB code 188), not sRGB 0.5 (linear 0.214).
  EXPECT_FLOAT_EQ(tex.levels[1].at(0, 0).r, 0.5f);
  EXPECT_EQ(srgbCodeOf(tex.levels[1].at(0, 0).r), 188);
  std::filesystem::remove_all(dir);
}

TEST(MipChain, MemoryReport) {
  std::vector<ImageF> levels = buildMipChain(noiseImage(16, 16, 5));
  EXPECT_EQ(mipChainTexels(levels), size_t(256 + 64 + 16 + 4 + 1));
  EXPECT_EQ(texelBytes(TexelFormat::Srgb8), 4u);
  EXPECT_EQ(texelBytes(TexelFormat::Unorm8), 4u);
  EXPECT_EQ(texelBytes(TexelFormat::Float32), 16u);
}

TEST(Ripmap, SizesAndOffsets) {
  Ripmap rip = buildRipmap(noiseImage(13, 7, 2));
  ASSERT_EQ(rip.levelsX, 4);
  ASSERT_EQ(rip.levelsY, 3);
  EXPECT_EQ(rip.sizeX, (std::vector<int>{13, 6, 3, 1}));
  EXPECT_EQ(rip.sizeY, (std::vector<int>{7, 3, 1}));
  EXPECT_EQ(rip.offsetX, (std::vector<int>{0, 13, 19, 22}));
  EXPECT_EQ(rip.offsetY, (std::vector<int>{0, 7, 10}));
  EXPECT_EQ(rip.atlas.width, 23);
  EXPECT_EQ(rip.atlas.height, 11);
}

TEST(Ripmap, LevelsPreserveTheMeanAndMatchTheMipDiagonal) {
  const int sizes[][2] = {{13, 7}, {16, 8}, {9, 33}};
  for (const auto& size : sizes) {
    ImageF base = noiseImage(size[0], size[1], 11);
    Ripmap rip = buildRipmap(base);
    for (int i = 0; i < rip.levelsX; ++i)
      for (int j = 0; j < rip.levelsY; ++j) {
        ImageF level = ripmapLevel(rip, i, j);
        EXPECT_EQ(level.width, std::max(1, size[0] >> i));
        EXPECT_EQ(level.height, std::max(1, size[1] >> j));
        expectMeanNear(level, base, 1e-5);
      }
    EXPECT_EQ(ripmapLevel(rip, 0, 0).pixels, base.pixels);
  }
  // Separable footprint filter: level (1, 1) of an even image is the mip chain's level 1.
  ImageF base = noiseImage(16, 8, 4);
  ImageF diag = ripmapLevel(buildRipmap(base), 1, 1), mip = buildMipChain(base)[1];
  for (size_t p = 0; p < mip.pixels.size(); ++p)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(diag.pixels[p][c], mip.pixels[p][c], 1e-6f);
}

TEST(Ripmap, AxisLevelsHalveOneAxisOnly) {
  ImageF base = noiseImage(8, 4, 9);
  Ripmap rip = buildRipmap(base);
  ImageF xHalf = ripmapLevel(rip, 1, 0); // 4 x 4: pairs along x averaged, rows untouched
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(xHalf.at(x, y)[c], 0.5f * (base.at(2 * x, y)[c] + base.at(2 * x + 1, y)[c]), 1e-6f);
}

TEST(Ripmap, MemoryIsAboutFourTimesTheBase) {
  Ripmap rip = buildRipmap(noiseImage(256, 256, 1));
  double ratio = double(rip.atlas.pixels.size()) / (256.0 * 256.0);
  EXPECT_NEAR(ratio, 4.0, 0.05);
  std::vector<ImageF> mips = buildMipChain(noiseImage(256, 256, 1));
  EXPECT_NEAR(double(mipChainTexels(mips)) / (256.0 * 256.0), 4.0 / 3.0, 0.01);
}

// Writes a w x h image of `channels` channels, all texels `codes`, with OpenImageIO.
static void writeTestImage(const std::filesystem::path& path, int channels, OIIO::TypeDesc type,
                           std::vector<uint16_t> codes, const char* colorSpace) {
  OIIO::ImageSpec spec(2, 1, channels, type);
  if (colorSpace) spec.attribute("oiio:ColorSpace", colorSpace);
  if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
  spec.attribute("oiio:UnassociatedAlpha", 1); // the codes are straight alpha
  std::vector<uint16_t> pixels;
  for (int i = 0; i < 2; ++i) pixels.insert(pixels.end(), codes.begin(), codes.end());
  std::vector<uint8_t> bytes(pixels.begin(), pixels.end()); // codes of an 8-bit file as they are
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec));
  if (type == OIIO::TypeDesc::UINT8)
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
  else
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, pixels.data()));
  out->close();
}

// The colour encoding comes from the file's metadata unless the scene says: a 16-bit PNG marked
// linear (gAMA 1.0) is linear, an 8-bit one (sRGB by default) is decoded, `srgb = false`
// overrides it. 16-bit data keeps its 16 bits (float upload).
TEST(TextureFile, ColourEncodingFromMetadataWithOverride) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-encoding");
  ImageF image;
  TexelFormat format;
  std::string error;
  writeTestImage(dir / "linear16.png", 3, OIIO::TypeDesc::UINT16, {32768, 0, 65535}, "Linear");
  ASSERT_TRUE(loadFile(image, format, (dir / "linear16.png").string(), true, true, error)) << error;
  EXPECT_EQ(format, TexelFormat::Float32);
  EXPECT_FLOAT_EQ(image.at(0, 0).r, 32768.0f / 65535.0f);
  writeTestImage(dir / "srgb16.png", 3, OIIO::TypeDesc::UINT16, {32768, 0, 65535}, nullptr);
  ASSERT_TRUE(loadFile(image, format, (dir / "srgb16.png").string(), true, true, error)) << error;
  EXPECT_FLOAT_EQ(image.at(0, 0).r, srgbToLinear(32768.0f / 65535.0f));
  writeTestImage(dir / "srgb8.png", 3, OIIO::TypeDesc::UINT8, {128, 0, 255}, nullptr);
  ASSERT_TRUE(loadFile(image, format, (dir / "srgb8.png").string(), true, true, error)) << error;
  EXPECT_EQ(format, TexelFormat::Srgb8);
  EXPECT_FLOAT_EQ(image.at(1, 0).r, srgbToLinear(128.0f / 255.0f));
  ASSERT_TRUE(loadFile(image, format, (dir / "srgb8.png").string(), false, false, error)) << error;
  EXPECT_EQ(format, TexelFormat::Unorm8);
  EXPECT_FLOAT_EQ(image.at(1, 0).r, 128.0f / 255.0f);
  std::filesystem::remove_all(dir);
}

// Grey + alpha: grey to RGB, decoded from sRGB, then premultiplied in linear space (not in the
// encoded values); a translucent 8-bit file goes up as float so the premultiplied texels survive.
TEST(TextureFile, GreyAlphaIsPremultipliedInLinear) {
  const std::filesystem::path dir = testTempDir("texfilter-textures-greyalpha");
  writeTestImage(dir / "ga.png", 2, OIIO::TypeDesc::UINT8, {200, 51}, nullptr);
  ImageF image;
  TexelFormat format;
  std::string error;
  ASSERT_TRUE(loadFile(image, format, (dir / "ga.png").string(), true, true, error)) << error;
  EXPECT_EQ(format, TexelFormat::Float32);
  const float alpha = 51.0f / 255.0f;
  EXPECT_FLOAT_EQ(image.at(0, 0).a, alpha);
  EXPECT_FLOAT_EQ(image.at(0, 0).r, srgbToLinear(200.0f / 255.0f) * alpha);
  EXPECT_EQ(image.at(0, 0).r, image.at(0, 0).g);
  std::filesystem::remove_all(dir);
}

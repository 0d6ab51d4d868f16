// textures.cpp — procedural textures, image files (OpenImageIO), mip chains and ripmaps, in linear float.
#include "core/textures.h"

#include "core/image_io.h"

#include <algorithm>
#include <cassert>
#include <cmath>

ImageF makeImage(int width, int height, glm::vec4 fill) {
  ImageF image;
  image.width = width;
  image.height = height;
  image.pixels.assign(size_t(width) * size_t(height), fill);
  return image;
}

namespace {

constexpr float kPi = 3.14159265358979323846f;

// Checker colours as 8-bit sRGB codes, so that an Srgb8 upload stores them exactly.
constexpr int kCheckerLightCode = 255;
constexpr int kCheckerDarkCode = 64;

// Miplevels colours (8-bit sRGB codes): saturated and pairwise distinct, one per level up to
// 8192 x 8192 (14 levels) and a little more; levels beyond the table reuse it cyclically.
constexpr int kMiplevelCodes[][3] = {
    {255, 0, 0},   {0, 255, 0},   {0, 0, 255},   {255, 255, 0}, {255, 0, 255}, {0, 255, 255},
    {255, 128, 0}, {128, 0, 255}, {0, 255, 128}, {255, 0, 128}, {128, 255, 0}, {0, 128, 255},
    {128, 0, 0},   {0, 128, 0},   {0, 0, 128},   {128, 128, 0},
};
constexpr int kMiplevelColorCount = int(sizeof(kMiplevelCodes) / sizeof(kMiplevelCodes[0]));

float srgbCode(int code) { return srgbToLinear(float(code) / 255.0f); }

// The linear value whose 8-bit sRGB encoding is nearest to `linear`: it survives an Srgb8 upload.
float quantizeSrgb8(float linear) {
  return srgbToLinear(float(quantize8(linearToSrgb(linear))) / 255.0f);
}

// One source texel's share of a destination texel.
struct Tap {
  int index;
  double weight;
};

// The box filter of each destination texel's exact footprint along one axis: destination texel d
// covers source interval [d s, (d + 1) s) with s = srcSize / dstSize; source texel i contributes the
// length of [i, i + 1) inside it, divided by s. Every source texel's weights add up to 1/s across
// destinations, so the mean is preserved exactly for any sizes (odd ones included); for an even size
// halved, the taps are exactly (1/2, 1/2): the 2x2 box.
std::vector<std::vector<Tap>> footprintTaps(int srcSize, int dstSize) {
  std::vector<std::vector<Tap>> taps(static_cast<size_t>(dstSize));
  double scale = double(srcSize) / double(dstSize);
  for (int d = 0; d < dstSize; ++d) {
    double begin = d * scale, end = (d + 1) * scale;
    int first = int(std::floor(begin));
    int last = std::min(srcSize - 1, int(std::ceil(end)) - 1);
    for (int i = first; i <= last; ++i) {
      double overlap = std::min(end, double(i + 1)) - std::max(begin, double(i));
      if (overlap > 0.0)
        taps[size_t(d)].push_back({i, overlap / scale});
    }
  }
  return taps;
}

// Horizontal pass of one source row into `out` (dstWidth texels), accumulated in double.
void resampleRow(const ImageF& src, int y, const std::vector<std::vector<Tap>>& tapsX, std::vector<glm::dvec4>& out) {
  for (size_t x = 0; x < tapsX.size(); ++x) {
    glm::dvec4 sum(0.0);
    for (const Tap& tap : tapsX[x])
      sum += glm::dvec4(src.at(tap.index, y)) * tap.weight;
    out[x] = sum;
  }
}

// Separable footprint-box resampling, x then y, one destination row at a time (so that large
// textures need no full-size intermediate image).
ImageF resampleFootprint(const ImageF& src, int dstWidth, int dstHeight) {
  std::vector<std::vector<Tap>> tapsX = footprintTaps(src.width, dstWidth);
  std::vector<std::vector<Tap>> tapsY = footprintTaps(src.height, dstHeight);
  ImageF dst = makeImage(dstWidth, dstHeight, glm::vec4(0.0f));
  std::vector<glm::dvec4> row(static_cast<size_t>(dstWidth)), sum(static_cast<size_t>(dstWidth));
  for (int y = 0; y < dstHeight; ++y) {
    std::fill(sum.begin(), sum.end(), glm::dvec4(0.0));
    for (const Tap& tap : tapsY[size_t(y)]) {
      resampleRow(src, tap.index, tapsX, row);
      for (int x = 0; x < dstWidth; ++x)
        sum[size_t(x)] += row[size_t(x)] * tap.weight;
    }
    for (int x = 0; x < dstWidth; ++x)
      dst.at(x, y) = glm::vec4(sum[size_t(x)]);
  }
  return dst;
}

// Zone plate 0.5 + 0.5 cos(k r^2), r in texels from the centre. Its local frequency is
// (1 / 2pi) d(k r^2)/dr = k r / pi cycles per texel; k = pi / size puts Nyquist (1/2 cycle per
// texel) at r = size / 2, the middle of each edge (the corners go past it, as in the classic plate).
float zoneplateValue(int x, int y, int size) {
  // In double: k r^2 reaches ~1e4 radians on large textures, where float would lose the phase.
  double k = double(kPi) / double(size);
  double dx = x + 0.5 - 0.5 * size, dy = y + 0.5 - 0.5 * size;
  return float(0.5 + 0.5 * std::cos(k * (dx * dx + dy * dy)));
}

int levelSize(int size, int level) { return std::max(1, size >> level); }

} // namespace

// sRGB transfer functions, IEC 61966-2-1.
uint8_t quantize8(float value) {
  float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f; // NaN -> 0
  return uint8_t(std::lround(clamped * 255.0f));
}

float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

glm::vec4 miplevelColor(int level) {
  const int* code = kMiplevelCodes[std::max(0, level) % kMiplevelColorCount];
  return glm::vec4(srgbCode(code[0]), srgbCode(code[1]), srgbCode(code[2]), 1.0f);
}

ImageF makeProceduralBase(const TextureDesc& desc) {
  assert(desc.size >= 1);
  int size = desc.size;
  ImageF image = makeImage(size, size, glm::vec4(1.0f));
  switch (desc.kind) {
  case TextureKind::Checker: {
    glm::vec4 light(glm::vec3(srgbCode(kCheckerLightCode)), 1.0f);
    glm::vec4 dark(glm::vec3(srgbCode(kCheckerDarkCode)), 1.0f);
    int squares = std::clamp(desc.squares, 1, size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        // Integer square index: exact for sizes that squares does not divide too.
        int sx = x * squares / size, sy = y * squares / size;
        image.at(x, y) = (sx + sy) % 2 == 0 ? light : dark;
      }
    break;
  }
  case TextureKind::Zoneplate:
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        float v = zoneplateValue(x, y, size);
        if (desc.srgb)
          v = quantizeSrgb8(v);
        image.at(x, y) = glm::vec4(v, v, v, 1.0f);
      }
    break;
  case TextureKind::Miplevels:
  case TextureKind::File: // not procedural: the caller loads files; a solid level-0 colour stands in
    image = makeImage(size, size, miplevelColor(0));
    break;
  }
  return image;
}

bool loadImageFile(ImageF& image, TexelFormat& format, const TextureDesc& desc, std::string& error) {
  ImageFileFormat file;
  bool read = desc.embedded.empty()
                  ? readImagePixels(image, file, desc.path, kMaxTextureSize, "texture file", error)
                  : readImagePixelsInMemory(image, file, desc.embedded, desc.embeddedFormat, desc.path, kMaxTextureSize,
                                            "texture image", error);
  if (!read) return false;
  bool srgb = desc.srgbFromFile ? !file.linear : desc.srgb;
  // Integer data with srgb set is sRGB-encoded; float data is linear.
  format = file.eightBit ? (srgb ? TexelFormat::Srgb8 : TexelFormat::Unorm8) : TexelFormat::Float32;
  // Straight alpha is read as stored, decoded, then premultiplied in linear space: filtering then
  // averages colour weighted by coverage (alpha is never sRGB-encoded); EXR's is premultiplied
  // already. Premultiplied 8-bit colour is off the 8-bit grid, so a file with alpha < 1 is
  // uploaded as float: the GPU and the CPU references see the same texels.
  bool translucent = false;
  for (glm::vec4& t : image.pixels) {
    glm::vec3 c(t);
    if (srgb && file.integer) c = glm::vec3(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b));
    t = glm::vec4(file.straightAlpha ? c * t.a : c, t.a);
    translucent = translucent || t.a < 1.0f;
  }
  if (translucent) format = TexelFormat::Float32;
  return true;
}

int mipLevelCount(int width, int height) {
  int levels = 1;
  for (int size = std::max(width, height); size > 1; size >>= 1)
    ++levels;
  return levels;
}

ImageF downsample(const ImageF& src, int dstWidth, int dstHeight) {
  assert(dstWidth >= 1 && dstWidth <= src.width && dstHeight >= 1 && dstHeight <= src.height);
  return resampleFootprint(src, dstWidth, dstHeight);
}

std::vector<ImageF> buildMipChain(const ImageF& base) {
  std::vector<ImageF> levels;
  levels.push_back(base);
  int count = mipLevelCount(base.width, base.height);
  for (int k = 1; k < count; ++k)
    levels.push_back(downsample(levels.back(), levelSize(base.width, k), levelSize(base.height, k)));
  return levels;
}

bool buildSceneTexture(TextureData& texture, const TextureDesc& desc, std::string& error) {
  texture = TextureData();
  texture.wrap = desc.wrap;
  if (desc.kind == TextureKind::File) {
    ImageF base;
    if (!loadImageFile(base, texture.format, desc, error))
      return false;
    texture.levels = buildMipChain(base);
    return true;
  }
  if (desc.size < 1) {
    error = "texture size " + std::to_string(desc.size) + ": must be >= 1";
    return false;
  }
  texture.format = desc.srgb ? TexelFormat::Srgb8 : TexelFormat::Float32;
  if (desc.kind == TextureKind::Miplevels) {
    // Each level is its own solid colour (not a downsample of level 0): shows which level is sampled.
    int count = mipLevelCount(desc.size, desc.size);
    for (int k = 0; k < count; ++k)
      texture.levels.push_back(makeImage(levelSize(desc.size, k), levelSize(desc.size, k), miplevelColor(k)));
    return true;
  }
  texture.levels = buildMipChain(makeProceduralBase(desc));
  return true;
}

Ripmap ripmapLayout(int width, int height) {
  Ripmap rip;
  rip.levelsX = mipLevelCount(width, 1);
  rip.levelsY = mipLevelCount(1, height);
  for (int i = 0; i < rip.levelsX; ++i) {
    rip.offsetX.push_back(rip.atlas.width);
    rip.sizeX.push_back(levelSize(width, i));
    rip.atlas.width += rip.sizeX.back();
  }
  for (int j = 0; j < rip.levelsY; ++j) {
    rip.offsetY.push_back(rip.atlas.height);
    rip.sizeY.push_back(levelSize(height, j));
    rip.atlas.height += rip.sizeY.back();
  }
  return rip;
}

Ripmap buildRipmap(const ImageF& base) {
  Ripmap rip = ripmapLayout(base.width, base.height);
  rip.atlas = makeImage(rip.atlas.width, rip.atlas.height, glm::vec4(0.0f));

  // Level (i, 0) halves x of (i-1, 0); level (i, j) halves y of (i, j-1): each step resamples one
  // axis only, with the footprint box of downsample() (mean-preserving for odd sizes).
  ImageF top = base;
  for (int i = 0; i < rip.levelsX; ++i) {
    if (i > 0)
      top = resampleFootprint(top, rip.sizeX[size_t(i)], top.height);
    ImageF level = top;
    for (int j = 0; j < rip.levelsY; ++j) {
      if (j > 0)
        level = resampleFootprint(level, level.width, rip.sizeY[size_t(j)]);
      for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x)
          rip.atlas.at(rip.offsetX[size_t(i)] + x, rip.offsetY[size_t(j)] + y) = level.at(x, y);
    }
  }
  return rip;
}

ImageF ripmapLevel(const Ripmap& rip, int i, int j) {
  assert(i >= 0 && i < rip.levelsX && j >= 0 && j < rip.levelsY);
  ImageF level = makeImage(rip.sizeX[size_t(i)], rip.sizeY[size_t(j)], glm::vec4(0.0f));
  for (int y = 0; y < level.height; ++y)
    for (int x = 0; x < level.width; ++x)
      level.at(x, y) = rip.atlas.at(rip.offsetX[size_t(i)] + x, rip.offsetY[size_t(j)] + y);
  return level;
}

size_t texelBytes(TexelFormat format) {
  return format == TexelFormat::Float32 ? 16 : 4;
}

size_t mipChainTexels(const std::vector<ImageF>& levels) {
  size_t texels = 0;
  for (const ImageF& level : levels)
    texels += size_t(level.width) * size_t(level.height);
  return texels;
}

glm::vec4 quantizeTexel(glm::vec4 linear, TexelFormat format) {
  if (format == TexelFormat::Float32) return linear;
  auto code = [](float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; };
  glm::vec4 q;
  for (int c = 0; c < 3; ++c)
    q[c] = format == TexelFormat::Srgb8 ? srgbToLinear(code(linearToSrgb(linear[c]))) : code(linear[c]);
  q.a = code(linear.a);
  return q;
}

// textures.h — texture data on the CPU: procedural textures, image files, mip chains and ripmaps.
// Everything here is linear float RGBA; encoding to the upload format happens at upload time.
#pragma once

#include "core/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

/// A linear-float RGBA image, rows top to bottom.
struct ImageF {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> pixels; // width * height

  glm::vec4& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

enum class TexelFormat { Srgb8, Unorm8, Float32 }; // R8G8B8A8_SRGB, R8G8B8A8_UNORM, R32G32B32A32_SFLOAT

/// A texture ready for upload: its mip chain (level 0 first, down to 1x1) and upload format.
struct TextureData {
  std::vector<ImageF> levels;
  TexelFormat format = TexelFormat::Srgb8;
  WrapMode wrap = WrapMode::Repeat;
};

/// The classic ripmap atlas: level (i, j) has size max(1, w>>i) x max(1, h>>j) and sits at
/// x = sum of the widths of levels i' < i, y = sum of the heights of levels j' < j.
struct Ripmap {
  ImageF atlas;
  int levelsX = 0;                       // number of x levels (i = 0 .. levelsX-1)
  int levelsY = 0;
  std::vector<int> offsetX, offsetY;     // per i / per j
  std::vector<int> sizeX, sizeY;         // per i / per j
};

/// A width x height image filled with one value.
ImageF makeImage(int width, int height, glm::vec4 fill);

/// sRGB transfer functions (IEC 61966-2-1), on one channel: encoded <-> linear.
/// An 8-bit code of a [0, 1] value: clamped (NaN -> 0), rounded to nearest.
uint8_t quantize8(float value);

float srgbToLinear(float c);
float linearToSrgb(float c);

/// Builds the level-0 image of a procedural texture (checker, zoneplate, miplevels level 0).
ImageF makeProceduralBase(const TextureDesc& desc);

/// The solid colour of mip level `level` in the miplevels texture (linear RGB, alpha 1).
glm::vec4 miplevelColor(int level);

/// Loads a file texture with OpenImageIO (PNG, JPEG, EXR, TIFF...): desc.path, or desc.embedded
/// (an image file's bytes from a model). Integer sources (8- or 16-bit) are decoded from sRGB when
/// desc.srgb is set, or with desc.srgbFromFile when the file's metadata does not say linear
/// (OpenImageIO's oiio:ColorSpace: "Linear" for a PNG with gAMA 1.0, "sRGB" for most 8-bit
/// files); float sources are always linear. Straight alpha is premultiplied after the decode. The
/// file is checked before it is opened and its header before anything is allocated
/// (readImagePixels, core/image_io.h): at most kMaxTextureSize a side. Returns false with a
/// message naming the path on error.
bool loadImageFile(ImageF& image, TexelFormat& format, const TextureDesc& desc, std::string& error);

/// Number of mip levels of a w x h texture down to 1x1: floor(log2(max(w, h))) + 1.
int mipLevelCount(int width, int height);

/// Halves an image in linear float: the exact 2x2 box for even sizes; for an odd size the box
/// filter of each destination texel's exact footprint (area weights), which preserves the mean.
ImageF downsample(const ImageF& src, int dstWidth, int dstHeight);

/// Full mip chain from a level-0 image (level k has size max(1, w>>k) x max(1, h>>k)).
std::vector<ImageF> buildMipChain(const ImageF& base);

/// Builds the texture a scene describes (procedural or file), with its mip chain.
bool buildSceneTexture(TextureData& texture, const TextureDesc& desc, std::string& error);

/// The ripmap layout of a width x height image: levels, sizes, offsets, and atlas.width/height,
/// with no pixels (cheap: for size checks before building).
Ripmap ripmapLayout(int width, int height);

/// Builds the ripmap atlas of a level-0 image.
Ripmap buildRipmap(const ImageF& base);

/// Copies level (i, j) out of a ripmap atlas (for tests and CPU references).
ImageF ripmapLevel(const Ripmap& rip, int i, int j);

/// A texel value as the GPU stores it: linear -> 8-bit code (sRGB-encoded for Srgb8) -> linear;
/// Float32 unchanged.
glm::vec4 quantizeTexel(glm::vec4 linear, TexelFormat format);

/// Bytes a mip chain and a ripmap take in the given format (for the memory report).
size_t texelBytes(TexelFormat format);
size_t mipChainTexels(const std::vector<ImageF>& levels);

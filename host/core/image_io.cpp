// image_io.cpp — PNG/EXR encoded in memory and written atomically, and the checked reader.
#include "core/image_io.h"

#include "core/files.h"
#include "core/scene.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Encodes into memory through OpenImageIO's IOProxy, so that the file itself is written by
// writeFileAtomic (every write and the close checked; OIIO's PNG writer does not report a full disk).
bool encodeImage(const ImageF& image, const std::string& path, bool png, std::vector<unsigned char>& bytes,
                 std::string& error) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  OIIO::Filesystem::IOVecOutput memory(bytes);
  if (!out || !out->supports("ioproxy") || !out->set_ioproxy(&memory)) {
    error = "cannot create an image writer: " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(image.width, image.height, 4, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  spec.alpha_channel = 3;
  bool ok = false;
  if (png) {
    // Encode linear -> sRGB ourselves (RGB), alpha stays linear.
    std::vector<uint8_t> codes = srgbBytes(image, 4);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1); // our bytes are straight alpha: write them as is
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, codes.data());
  } else {
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()); // to half
  }
  ok = out->close() && ok;
  if (!ok || bytes.empty()) {
    error = "cannot encode the image: " + out->geterror();
    return false;
  }
  return true;
}

// "<dir>/.<name>.tmp<pid><ext>": beside the target (so the rename stays in one file system), keeping
// the extension OpenImageIO picks the format from.
std::filesystem::path temporaryPath(const std::filesystem::path& target) {
  return target.parent_path() /
         ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + target.extension().string());
}

} // namespace

std::vector<uint8_t> srgbBytes(const ImageF& image, int channels) {
  assert(channels == 3 || channels == 4);
  std::vector<uint8_t> bytes(image.pixels.size() * size_t(channels));
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const glm::vec4& p = image.pixels[i];
    uint8_t* out = &bytes[i * size_t(channels)];
    out[0] = quantize8(linearToSrgb(p.r));
    out[1] = quantize8(linearToSrgb(p.g));
    out[2] = quantize8(linearToSrgb(p.b));
    if (channels == 4) out[3] = quantize8(p.a);
  }
  return bytes;
}

bool writeImage(const ImageF& image, const std::string& path, std::string& error) {
  const std::string ext = lowerExtension(path);
  const bool png = ext == ".png";
  const bool exr = ext == ".exr";
  if (!png && !exr) {
    error = path + ": unknown image extension '" + ext + "' (expected .png or .exr)";
    return false;
  }
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * image.height) {
    error = path + ": empty or inconsistent image (" + std::to_string(image.width) + "x" +
            std::to_string(image.height) + ")";
    return false;
  }
  std::vector<unsigned char> bytes;
  if (!encodeImage(image, path, png, bytes, error)) {
    error = path + ": " + error;
    return false;
  }
  return writeFileAtomic(path, bytes.data(), bytes.size(), error);
}

namespace {

// The pixels of an opened image (`path` names it in errors), after its header's claims are checked.
bool readOpenedImage(OIIO::ImageInput& input, ImageF& image, ImageFileFormat& format, const std::string& path,
                     int maxSide, const char* what, std::string& error) {
  // The header's claims, checked before any allocation: a 68-byte PNG may say 100000 x 100000.
  const OIIO::ImageSpec& spec = input.spec();
  const int w = spec.width, h = spec.height, nc = std::min(spec.nchannels, 4);
  if (w < 1 || h < 1 || w > maxSide || h > maxSide || nc < 1 || spec.depth > 1 || spec.deep) {
    error = path + ": the header describes a " + std::to_string(w) + " x " + std::to_string(h) + " image with " +
            std::to_string(spec.nchannels) + " channel(s)" + (spec.depth > 1 || spec.deep ? " (3D or deep)" : "") +
            "; a " + what + " must be 2D, 1 to " + std::to_string(maxSide) + " pixels a side";
    return false;
  }
  format.integer = !spec.format.is_floating_point();
  format.eightBit = spec.format.basetype == OIIO::TypeDesc::UINT8;
  format.straightAlpha = spec.get_int_attribute("oiio:UnassociatedAlpha") != 0;
  format.linear = OIIO::Strutil::istarts_with(spec.get_string_attribute("oiio:ColorSpace"), "lin");
  // Not value-initialised: a file whose data ends early fails in read_image before the pages are touched.
  std::unique_ptr<float[]> data(new float[size_t(w) * size_t(h) * size_t(nc)]);
  if (!input.read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.get())) {
    error = path + ": cannot read " + what + ": " + input.geterror();
    return false;
  }
  input.close();
  image = makeImage(w, h, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float* p = &data[i * size_t(nc)];
    if (nc <= 2) // grey (+ alpha)
      image.pixels[i] = glm::vec4(p[0], p[0], p[0], nc == 2 ? p[1] : 1.0f);
    else
      image.pixels[i] = glm::vec4(p[0], p[1], p[2], nc == 4 ? p[3] : 1.0f);
  }
  return true;
}

// Alpha as stored (OpenImageIO would premultiply a PNG's on read by default).
OIIO::ImageSpec readConfig() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

} // namespace

bool readImagePixels(ImageF& image, ImageFileFormat& format, const std::string& path, int maxSide, const char* what,
                     std::string& error) {
  if (!checkInputFile(path, what, error)) return false;
  OIIO::ImageSpec config = readConfig();
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    error = path + ": cannot open " + what + ": " + OIIO::geterror();
    return false;
  }
  return readOpenedImage(*in, image, format, path, maxSide, what, error);
}

bool readImagePixelsInMemory(ImageF& image, ImageFileFormat& format, const std::vector<unsigned char>& bytes,
                             const std::string& formatHint, const std::string& name, int maxSide, const char* what,
                             std::string& error) {
  OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
  OIIO::Filesystem::IOProxy* proxy = &reader;
  OIIO::ImageSpec config = readConfig();
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  // The extension picks the reader, as for a file; the bytes come through the proxy.
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open("embedded." + formatHint, &config);
  if (!in) {
    error = name + ": cannot open " + what + " (embedded, format \"" + formatHint + "\"): " + OIIO::geterror();
    return false;
  }
  return readOpenedImage(*in, image, format, name, maxSide, what, error);
}

bool readImage(ImageF& image, const std::string& path, std::string& error) {
  ImageFileFormat format;
  if (!readImagePixels(image, format, path, kMaxOutputSize, "image file", error)) return false;
  if (format.integer) // sRGB-encoded colour; alpha is linear
    for (glm::vec4& p : image.pixels) p = glm::vec4(srgbToLinear(p.r), srgbToLinear(p.g), srgbToLinear(p.b), p.a);
  return true;
}

OIIO::ImageBuf imageBufView(const ImageF& image) {
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  return OIIO::ImageBuf(spec, const_cast<glm::vec4*>(image.pixels.data()));
}

bool beginGif(GifWriter& gif, const std::string& path, int width, int height, int framesPerSecond, std::string& error) {
  abandonGif(gif);
  if (lowerExtension(path) != ".gif" || width <= 0 || height <= 0 || framesPerSecond <= 0) {
    error = path + ": a GIF needs a .gif name, a non-empty size and frames per second > 0";
    return false;
  }
  gif.path = path;
  gif.temporary = temporaryPath(path).string();
  gif.width = width;
  gif.height = height;
  gif.framesPerSecond = framesPerSecond;
  gif.frames = 0;
  gif.out = OIIO::ImageOutput::create(gif.temporary);
  if (!gif.out || !gif.out->supports("multiimage") || !gif.out->supports("appendsubimage")) {
    gif.out.reset();
    error = path + ": this OpenImageIO cannot write animated GIFs (" + OIIO::geterror() + ")";
    return false;
  }
  return true;
}

bool addGifFrame(GifWriter& gif, const ImageF& frame, std::string& error) {
  if (!gif.out || frame.width != gif.width || frame.height != gif.height) {
    error = gif.path + ": frame " + std::to_string(gif.frames) + " is " + std::to_string(frame.width) + "x" +
            std::to_string(frame.height) + ", the GIF " + std::to_string(gif.width) + "x" + std::to_string(gif.height);
    return false;
  }
  OIIO::ImageSpec spec(gif.width, gif.height, 3, OIIO::TypeDesc::UINT8);
  const int fps[2] = {gif.framesPerSecond, 1};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
  spec.attribute("oiio:ColorSpace", "sRGB");
  const auto mode = gif.frames == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage;
  std::vector<uint8_t> bytes = srgbBytes(frame, 3);
  if (!gif.out->open(gif.temporary, spec, mode) || !gif.out->write_image(OIIO::TypeDesc::UINT8, bytes.data())) {
    error = gif.path + ": cannot write frame " + std::to_string(gif.frames) + ": " + gif.out->geterror();
    return false;
  }
  gif.frames++;
  return true;
}

bool finishGif(GifWriter& gif, std::string& error) {
  if (!gif.out || gif.frames == 0) {
    error = gif.path + ": no frames written";
    abandonGif(gif);
    return false;
  }
  bool closed = gif.out->close();
  std::string message = closed ? "" : gif.out->geterror();
  gif.out.reset();
  std::error_code ec;
  if (closed) std::filesystem::rename(gif.temporary, gif.path, ec);
  if (!closed || ec) {
    error = gif.path + ": " + (closed ? "cannot rename " + gif.temporary + " into place: " + ec.message() : "close failed: " + message);
    abandonGif(gif);
    return false;
  }
  gif.temporary.clear();
  return true;
}

void abandonGif(GifWriter& gif) {
  if (gif.out) gif.out->close();
  gif.out.reset();
  std::error_code ec;
  if (!gif.temporary.empty()) std::filesystem::remove(gif.temporary, ec);
  gif.temporary.clear();
}

// image_io.cpp — PNG/EXR output with temporary-name-then-rename, and the matching reader.
#include "core/image_io.h"

#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <system_error>
#include <vector>

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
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

  const std::filesystem::path target(path);
  const std::filesystem::path tmp = temporaryPath(target);
  auto fail = [&](const std::string& message) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    error = path + ": " + message;
    return false;
  };

  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp.string());
  if (!out) return fail("cannot create an image writer: " + OIIO::geterror());

  OIIO::ImageSpec spec(image.width, image.height, 4, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  spec.alpha_channel = 3;
  bool ok = false;
  if (png) {
    // Encode linear -> sRGB ourselves (RGB), alpha stays linear.
    std::vector<uint8_t> bytes = srgbBytes(image, 4);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1); // our bytes are straight alpha: write them as is
    if (!out->open(tmp.string(), spec)) return fail("cannot open for writing: " + out->geterror());
    ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    if (!out->open(tmp.string(), spec)) return fail("cannot open for writing: " + out->geterror());
    ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()); // converted to half
  }
  if (!ok) {
    const std::string message = out->geterror();
    out->close();
    return fail("write failed: " + message);
  }
  if (!out->close()) return fail("close failed: " + out->geterror());
  out.reset();

  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) return fail("cannot rename " + tmp.string() + " into place: " + ec.message());
  return true;
}

bool readImage(ImageF& image, const std::string& path, std::string& error) {
  // Keep PNG alpha unassociated (OIIO would premultiply on read by default).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    error = path + ": cannot open: " + OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  if (w <= 0 || h <= 0 || nc <= 0) {
    error = path + ": empty image";
    return false;
  }
  const bool integer = !spec.format.is_floating_point();
  std::vector<float> data(size_t(w) * h * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.data())) {
    error = path + ": read failed: " + in->geterror();
    return false;
  }
  in->close();

  const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : (nc == 2 || nc >= 4 ? nc - 1 : -1);
  image = makeImage(w, h, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const float* p = &data[i * nc];
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    const int colour = (nc <= 2) ? 1 : 3; // grey or RGB
    for (int c = 0; c < 3; ++c) {
      const float x = p[colour == 1 ? 0 : c];
      v[c] = integer ? srgbToLinear(x) : x;
    }
    if (alpha >= 0) v.a = p[alpha];
    image.pixels[i] = v;
  }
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

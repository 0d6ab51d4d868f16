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

} // namespace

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

  // Temporary name in the same folder, keeping the extension OpenImageIO picks the format from.
  const std::filesystem::path target(path);
  const std::filesystem::path tmp = target.parent_path() /
      ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + target.extension().string());
  auto fail = [&](const std::string& message) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    error = path + ": " + message;
    return false;
  };

  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp.string());
  if (!out) return fail("cannot create an image writer: " + OIIO::geterror());

  const size_t count = size_t(image.width) * image.height;
  OIIO::ImageSpec spec(image.width, image.height, 4, png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::HALF);
  spec.alpha_channel = 3;
  bool ok = false;
  if (png) {
    // Encode linear -> sRGB ourselves (RGB), alpha stays linear.
    std::vector<uint8_t> bytes(count * 4);
    for (size_t i = 0; i < count; ++i) {
      const glm::vec4& p = image.pixels[i];
      bytes[i * 4 + 0] = quantize8(linearToSrgb(p.r));
      bytes[i * 4 + 1] = quantize8(linearToSrgb(p.g));
      bytes[i * 4 + 2] = quantize8(linearToSrgb(p.b));
      bytes[i * 4 + 3] = quantize8(p.a);
    }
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

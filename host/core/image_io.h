// image_io.h — writing and reading ImageF files (PNG, EXR) with OpenImageIO.
#pragma once

#include "core/textures.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

/// Writes a linear-float RGBA image; the format follows the extension (case-insensitive):
///   .png  8-bit RGBA, RGB encoded linear -> sRGB (IEC 61966-2-1 curve, round to nearest),
///         alpha stored linearly; values are clamped to [0, 1], NaN becomes 0;
///   .exr  linear half-float RGBA (zip compression).
/// The file is encoded in memory and written with writeFileAtomic (core/files.h): `path` holds the
/// whole new image or its old content, never a part (a full disk is an error, not a short file).
/// Returns false with a message naming the path on any error, including an unknown extension or
/// an empty image.
bool writeImage(const ImageF& image, const std::string& path, std::string& error);

/// What an image file stores, as readImagePixels found it.
struct ImageFileFormat {
  bool integer = false; // integer samples (8- or 16-bit PNG...): sRGB-encoded where colour
  bool eightBit = false;
  bool straightAlpha = false; // alpha stored (and returned) unassociated: PNG, TGA...; not EXR
  bool linear = false;  // the metadata says linear (oiio:ColorSpace "Linear": e.g. a PNG with gAMA 1.0)
};

/// Reads the first four channels of an image file as float RGBA, as stored (no colour decode):
/// grey is expanded to RGB, a missing alpha becomes 1. Before anything is allocated the path
/// must be a regular file (checkInputFile: a FIFO or device is refused unopened) and the header
/// (OpenImageIO's ImageSpec) must describe a 2D image of 1..maxSide pixels a side: a file that
/// claims 100000 x 100000 is refused from its header. `what` names the file in errors
/// ("texture file"). Alpha comes as stored: a PNG's unassociated (OpenImageIO would premultiply
/// it on read by default; format.straightAlpha says which), an EXR's premultiplied.
bool readImagePixels(ImageF& image, ImageFileFormat& format, const std::string& path, int maxSide, const char* what,
                     std::string& error);

/// readImagePixels for an image file held in memory (`bytes`, e.g. embedded in a .glb), of the
/// format `formatHint` names as an extension ("png", "jpg"); `name` names it in errors.
bool readImagePixelsInMemory(ImageF& image, ImageFileFormat& format, const std::vector<unsigned char>& bytes,
                             const std::string& formatHint, const std::string& name, int maxSide, const char* what,
                             std::string& error);

/// Reads an image file back as linear-float RGBA (mainly for tests): 8-bit and 16-bit integer
/// files (PNG) are decoded from sRGB to linear (alpha kept linear), float files (EXR) are taken
/// as linear. Grey images are expanded to RGB, a missing alpha becomes 1. Sides up to
/// kMaxOutputSize (core/scene.h), the largest image texfilter writes. Returns false with a
/// message naming the path on error.
bool readImage(ImageF& image, const std::string& path, std::string& error);

/// An OpenImageIO view of an ImageF's pixels (4 float channels), without a copy: valid while the
/// image lives and is not resized.
OIIO::ImageBuf imageBufView(const ImageF& image);

/// The image as 8-bit sRGB bytes, `channels` (3: RGB, 4: RGBA) per pixel: RGB encoded linear ->
/// sRGB (IEC 61966-2-1, round to nearest, clamped, NaN -> 0), alpha stored linearly. What PNG
/// and GIF files hold.
std::vector<uint8_t> srgbBytes(const ImageF& image, int channels);

/// An animated GIF written one frame at a time, so a sequence never holds its frames in memory.
/// OpenImageIO writes each frame as a subimage (ImageOutput::AppendSubimage; its GIF writer quantizes
/// each frame to its own 256-colour palette): RGB as srgbBytes, no transparency, looping forever.
/// GIF stores the delay in hundredths of a second, so framesPerSecond should divide 100 (10, 20,
/// 25, 50). Written under a temporary name in the same folder and renamed by finishGif; abandonGif
/// removes it, so a failure never leaves a half-written file.
struct GifWriter {
  std::unique_ptr<OIIO::ImageOutput> out;
  std::string path, temporary;
  int width = 0, height = 0, framesPerSecond = 10;
  int frames = 0; // frames written
};

/// Prepares `path` (ending in .gif) for frames of width x height.
bool beginGif(GifWriter& gif, const std::string& path, int width, int height, int framesPerSecond, std::string& error);

/// Appends a frame of the size given to beginGif.
bool addGifFrame(GifWriter& gif, const ImageF& frame, std::string& error);

/// Closes the file and renames it into place (at least one frame must have been added).
bool finishGif(GifWriter& gif, std::string& error);

/// Closes and removes the temporary file, if any.
void abandonGif(GifWriter& gif);

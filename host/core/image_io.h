// image_io.h — writing and reading ImageF files (PNG, EXR) with OpenImageIO.
#pragma once

#include "core/textures.h"

#include <OpenImageIO/imagebuf.h>

#include <string>

/// Writes a linear-float RGBA image; the format follows the extension (case-insensitive):
///   .png  8-bit RGBA, RGB encoded linear -> sRGB (IEC 61966-2-1 curve, round to nearest),
///         alpha stored linearly; values are clamped to [0, 1], NaN becomes 0;
///   .exr  linear half-float RGBA (zip compression).
/// The file is written to a temporary name in the same folder ("<dir>/.<name>.tmp<pid><ext>")
/// and renamed over `path` once complete, so a failure never leaves a half-written file (the
/// temporary is removed). Returns false with a message naming the path on any error, including
/// an unknown extension or an empty image.
bool writeImage(const ImageF& image, const std::string& path, std::string& error);

/// Reads an image file back as linear-float RGBA (mainly for tests): 8-bit and 16-bit integer
/// files (PNG) are decoded from sRGB to linear (alpha kept linear), float files (EXR) are taken
/// as linear. Grey images are expanded to RGB, a missing alpha becomes 1.
/// Returns false with a message naming the path on error.
bool readImage(ImageF& image, const std::string& path, std::string& error);

/// An OpenImageIO view of an ImageF's pixels (4 float channels), without a copy: valid while the
/// image lives and is not resized.
OIIO::ImageBuf imageBufView(const ImageF& image);

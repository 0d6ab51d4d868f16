// sheet.h — labelled contact sheets of rendered images (OpenImageIO resize + render_text).
#pragma once

#include "core/textures.h"

#include <string>
#include <vector>

/// One image of a contact sheet with its two label lines.
struct SheetTile {
  const ImageF* image = nullptr; // not owned; must outlive the contactSheet call
  std::string title;             // e.g. the filter name
  std::string subtitle;          // e.g. "RMSE 0.0123  4.56 ms"
};

/// Lays the tiles out left to right, top to bottom, `columns` per row (columns <= 0: about
/// square, ceil(sqrt(n))). Each image is resized (ImageBufAlgo::resize, in linear float) to
/// tileWidth pixels wide, keeping its aspect ratio, and gets a dark label strip under it with the
/// title (white) and the subtitle (light grey) in DejaVuSans (ImageBufAlgo::render_text). By
/// convention the caller passes the reference first, so it sits top left. The result is linear
/// float RGBA, alpha 1 (write it with writeImage as an sRGB PNG). No tiles: an empty image.
ImageF contactSheet(const std::vector<SheetTile>& tiles, int columns, int tileWidth);

/// Height in pixels of the label strip under each tile for a given tile width.
int sheetLabelHeight(int tileWidth);

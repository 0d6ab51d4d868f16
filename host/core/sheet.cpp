// sheet.cpp — contact sheet: resize each tile, paste it into a grid, draw its labels.
#include "core/sheet.h"

#include "core/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace {

constexpr int kGap = 4;                          // pixels between tiles and around the sheet
constexpr float kBackground = 0.010f;            // linear grey (about sRGB 0.10): the sheet and strips
constexpr float kTitleColor = 1.0f;              // linear white
constexpr float kSubtitleColor = 0.52f;          // linear, about sRGB 0.75

int titleSize(int tileWidth) { return std::clamp(tileWidth / 16, 11, 32); }
int subtitleSize(int tileWidth) { return std::clamp(tileWidth / 20, 10, 26); }

// DejaVuSans by name (OIIO searches /usr/share/fonts); the Debian path if the name is not found.
const std::string& fontName() {
  static const std::string name = [] {
    const std::string byName = "DejaVuSans";
    if (OIIO::ImageBufAlgo::text_size("Ag", 16, byName).defined()) return byName;
    return std::string("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  }();
  return name;
}


} // namespace

int sheetLabelHeight(int tileWidth) {
  const int t = titleSize(tileWidth), s = subtitleSize(tileWidth);
  return t + s + t / 2 + 6; // two lines plus padding above, between and below
}

ImageF contactSheet(const std::vector<SheetTile>& tiles, int columns, int tileWidth) {
  assert(tileWidth > 0);
  ImageF sheet;
  if (tiles.empty()) return sheet;
  const int n = int(tiles.size());
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(n))));
  columns = std::min(columns, n);
  const int rows = (n + columns - 1) / columns;

  // Tile heights keep each image's aspect; a row is as tall as its tallest tile.
  std::vector<int> heights(n);
  for (int i = 0; i < n; ++i) {
    const ImageF* img = tiles[i].image;
    assert(img && img->width > 0 && img->height > 0);
    heights[i] = std::max(1, int(std::lround(double(tileWidth) * img->height / img->width)));
  }
  const int label = sheetLabelHeight(tileWidth);
  std::vector<int> rowTop(rows + 1, kGap);
  for (int r = 0; r < rows; ++r) {
    int h = 0;
    for (int c = 0; c < columns && r * columns + c < n; ++c) h = std::max(h, heights[r * columns + c]);
    rowTop[r + 1] = rowTop[r] + h + label + kGap;
  }
  const int width = kGap + columns * (tileWidth + kGap);
  const int height = rowTop[rows];

  OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
  const float background[4] = {kBackground, kBackground, kBackground, 1.0f};
  OIIO::ImageBufAlgo::fill(buf, background);

  const std::string& font = fontName();
  const float title[4] = {kTitleColor, kTitleColor, kTitleColor, 1.0f};
  const float subtitle[4] = {kSubtitleColor, kSubtitleColor, kSubtitleColor, 1.0f};
  for (int i = 0; i < n; ++i) {
    const int x0 = kGap + (i % columns) * (tileWidth + kGap);
    const int y0 = rowTop[i / columns];
    const int th = heights[i];
    const int rowImageHeight = rowTop[i / columns + 1] - y0 - label - kGap;

    // Resize in linear float, paste (opaque).
    const ImageF& img = *tiles[i].image;
    const OIIO::ImageBuf src = imageBufView(img);
    OIIO::ImageBuf scaled;
    if (img.width == tileWidth && img.height == th)
      scaled.copy(src);
    else
      // Box: an area average (fast, and it adds no ringing of its own to aliasing it shows).
      scaled = OIIO::ImageBufAlgo::resize(src, "box", 0.0f, OIIO::ROI(0, tileWidth, 0, th, 0, 1, 0, 4));
    const float opaque = 1.0f;
    OIIO::ImageBufAlgo::fill(scaled, &opaque, OIIO::ROI(0, tileWidth, 0, th, 0, 1, 3, 4));
    OIIO::ImageBufAlgo::paste(buf, x0, y0, 0, 0, scaled);

    // Labels in the strip under the row's images, clipped to this tile's strip.
    const int stripTop = y0 + rowImageHeight;
    const OIIO::ROI strip(x0, x0 + tileWidth, stripTop, stripTop + label, 0, 1, 0, 4);
    const int ts = titleSize(tileWidth), ss = subtitleSize(tileWidth);
    const int pad = ts / 4 + 2;
    OIIO::ImageBufAlgo::render_text(buf, x0 + pad, stripTop + 3 + ts, tiles[i].title, ts, font, title,
                                    OIIO::ImageBufAlgo::TextAlignX::Left,
                                    OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, strip);
    if (!tiles[i].subtitle.empty())
      OIIO::ImageBufAlgo::render_text(buf, x0 + pad, stripTop + 3 + ts + ts / 4 + ss, tiles[i].subtitle, ss,
                                      font, subtitle, OIIO::ImageBufAlgo::TextAlignX::Left,
                                      OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, strip);
  }

  sheet.width = width;
  sheet.height = height;
  sheet.pixels.resize(size_t(width) * height);
  buf.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, sheet.pixels.data());
  return sheet;
}

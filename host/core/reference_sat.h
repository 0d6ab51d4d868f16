// reference_sat.h — the summed-area table on the CPU (Crow 1984) and the CPU reference of
// shaders/include/texfilter/sat.glsl, formula for formula. The quantisation is defined here once:
// the GPU build (gpu/summed_area.cpp) uploads satQuantized's values, so the device's table and
// buildSummedArea's are the same integers.
#pragma once

#include "core/textures.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

/// The smallest scale that keeps 8-bit precision (one quantisation step <= 1/255).
constexpr uint32_t kSatMinScale = 255;

/// A w x h texture's summed-area table: (w + 1) x (h + 1) sums in row order, S(x, y) = sum over
/// x' < x, y' < y of the quantised texels; row 0 and column 0 zero.
struct SummedArea {
  int width = 0, height = 0; // the texture's size
  uint32_t scale = 0;        // satScale(width, height)
  std::vector<glm::uvec4> table;
  glm::uvec4 at(int x, int y) const { return table[size_t(y) * size_t(width + 1) + size_t(x)]; }
};

/// The quantisation scale of a w x h texture: min(65535, floor((2^32 - 1) / (w h))), so that the
/// sum of all its texels fits a uint32. (tf_sat_scale)
uint32_t satScale(int width, int height);

/// Why a w x h texture can have no table on a device whose images are at most maxDimension a
/// side, or "" if it can: more than (2^32 - 1) / 255 = 16843009 texels (4104 x 4104; the scale
/// would fall below 8 bits), or a table side (w + 1, h + 1) over maxDimension.
std::string satSizeProblem(int width, int height, int maxDimension);

/// Bytes of a w x h texture's table (RGBA32UI, (w + 1) x (h + 1)).
size_t satTableBytes(int width, int height);

/// The texels of `image` (linear, as uploaded: quantizeTexel) quantised for the table, row order:
/// round(clamp(c, 0, 1) * scale) per channel.
std::vector<glm::uvec4> satQuantized(const ImageF& image, uint32_t scale);

/// The table of `image` (linear texels as uploaded), by prefix sums over rows then columns.
SummedArea buildSummedArea(const ImageF& image);

/// The sum over the texels [x0, x1) x [y0, y1) (0 <= x0 <= x1 <= w, likewise y) from four entries.
glm::uvec4 satRectSum(const SummedArea& sat, int x0, int y0, int x1, int y1);

/// The same sum texel by texel from the quantised texels (satQuantized, row order, width a row),
/// in 64 bits: what the table must give, for its checks.
glm::u64vec4 satBruteSum(const std::vector<glm::uvec4>& texels, int width, int x0, int y0, int x1, int y1);

/// The average over the box [lo, hi] in texels (hi > lo, at most one period wide), the corners
/// interpolated bilinearly, cut into the wrap mode's pieces; writes their count. (tf_sat_box)
glm::vec4 referenceSatBox(const SummedArea& sat, glm::vec2 lo, glm::vec2 hi, WrapMode wrap, int* pieces = nullptr);

/// The sat filter's half-extent in texels: clamp(0.5 (|du/dx| + |du/dy|) w, 0.5, w / 2), likewise
/// v and h; NaN counts as 0. (tf_sat)
glm::vec2 satHalfExtent(const SummedArea& sat, glm::vec2 duvDx, glm::vec2 duvDy);

/// The sat filter: the box of half-extent clamp(0.5 (|du/dx| + |du/dy|) w, 0.5, w / 2) texels
/// (likewise v) around uv (reduced by the wrap mode); writes the texels read (16 per piece). (tf_sat)
glm::vec4 referenceSat(const SummedArea& sat, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, WrapMode wrap,
                       int* texels = nullptr);

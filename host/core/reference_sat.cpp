// reference_sat.cpp — see reference_sat.h. Formulas: F. Crow, "Summed-Area Tables for Texture
// Mapping" (SIGGRAPH 1984), sec. 3 (the table, the four-read rectangle sum); the bilinear corners,
// the nine integer rectangles and the wrap pieces as in texfilter/sat.glsl's header.
#include "core/reference_sat.h"

#include "core/reference.h"

#include <algorithm>
#include <cmath>

uint32_t satScale(int width, int height) {
  uint64_t texels = uint64_t(std::max(width, 1)) * uint64_t(std::max(height, 1));
  return uint32_t(std::min<uint64_t>(65535u, 0xFFFFFFFFull / texels));
}

std::string satSizeProblem(int width, int height, int maxDimension) {
  std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (satScale(width, height) < kSatMinScale)
    return size + " is more than (2^32 - 1) / 255 = 16843009 texels (4104x4104): its summed-area table (RGBA32UI sums) "
                  "cannot hold 8-bit values exactly";
  if (width + 1 > maxDimension || height + 1 > maxDimension)
    return size + ": its summed-area table (" + std::to_string(width + 1) + "x" + std::to_string(height + 1) +
           ") is larger than this device's maxImageDimension2D " + std::to_string(maxDimension);
  return "";
}

size_t satTableBytes(int width, int height) {
  return size_t(width + 1) * size_t(height + 1) * sizeof(glm::uvec4);
}

std::vector<glm::uvec4> satQuantized(const ImageF& image, uint32_t scale) {
  std::vector<glm::uvec4> q(image.pixels.size());
  for (size_t i = 0; i < q.size(); ++i) {
    glm::vec4 c = glm::clamp(image.pixels[i], 0.0f, 1.0f);
    for (int k = 0; k < 4; ++k) q[i][k] = std::isnan(c[k]) ? 0u : uint32_t(std::lround(double(c[k]) * scale));
  }
  return q;
}

SummedArea buildSummedArea(const ImageF& image) {
  SummedArea sat;
  sat.width = image.width;
  sat.height = image.height;
  sat.scale = satScale(image.width, image.height);
  std::vector<glm::uvec4> q = satQuantized(image, sat.scale);
  const size_t stride = size_t(sat.width + 1);
  sat.table.assign(stride * size_t(sat.height + 1), glm::uvec4(0u));
  for (int y = 1; y <= sat.height; ++y) // rows
    for (int x = 1; x <= sat.width; ++x)
      sat.table[size_t(y) * stride + size_t(x)] = sat.table[size_t(y) * stride + size_t(x - 1)] +
                                                 q[size_t(y - 1) * size_t(sat.width) + size_t(x - 1)];
  for (int y = 2; y <= sat.height; ++y) // columns
    for (int x = 1; x <= sat.width; ++x) sat.table[size_t(y) * stride + size_t(x)] += sat.table[size_t(y - 1) * stride + size_t(x)];
  return sat;
}

glm::uvec4 satRectSum(const SummedArea& sat, int x0, int y0, int x1, int y1) {
  return sat.at(x1, y1) - sat.at(x0, y1) - sat.at(x1, y0) + sat.at(x0, y0); // uint: wraps, exact
}

glm::u64vec4 satBruteSum(const std::vector<glm::uvec4>& texels, int width, int x0, int y0, int x1, int y1) {
  glm::u64vec4 sum(0);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += glm::u64vec4(texels[size_t(y) * size_t(width) + size_t(x)]);
  return sum;
}

namespace {

// The sum over the piece [p, q] of the interpolated table: per axis the ranges [X0, X1) weight 1,
// [X1, X1 + 1) weight f1, [X0, X0 + 1) weight -f0; nine integer rectangles. (tf_sat_piece)
glm::dvec4 satPiece(const SummedArea& sat, glm::vec2 p, glm::vec2 q) {
  glm::ivec2 n(sat.width, sat.height);
  glm::ivec2 c0 = glm::clamp(glm::ivec2(glm::floor(p)), glm::ivec2(0), n - 1);
  glm::ivec2 c1 = glm::clamp(glm::ivec2(glm::floor(q)), glm::ivec2(0), n - 1);
  glm::vec2 f0 = p - glm::vec2(c0), f1 = q - glm::vec2(c1);
  const glm::ivec3 xFrom(c0.x, c1.x, c0.x), xTo(c1.x, c1.x + 1, c0.x + 1);
  const glm::ivec3 yFrom(c0.y, c1.y, c0.y), yTo(c1.y, c1.y + 1, c0.y + 1);
  const glm::vec3 wx(1.0f, f1.x, -f0.x), wy(1.0f, f1.y, -f0.y);
  glm::dvec4 sum(0.0);
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a)
      sum += double(wx[a] * wy[b]) * glm::dvec4(satRectSum(sat, xFrom[a], yFrom[b], xTo[a], yTo[b]));
  return sum;
}

// One axis of the box [a, a + w] cut into pieces inside one period. (tf_sat_split)
glm::vec4 satSplit(float a, float w, int n, WrapMode wrap) {
  float fn = float(n);
  if (wrap == WrapMode::Repeat) {
    float s = a - fn * std::floor(a / fn), e = s + w;
    return e <= fn ? glm::vec4(s, e, 0.0f, 0.0f) : glm::vec4(s, fn, 0.0f, e - fn);
  }
  if (wrap == WrapMode::Mirror) {
    float s = a - 2.0f * fn * std::floor(a / (2.0f * fn)), e = s + w;
    if (s < fn) return e <= fn ? glm::vec4(s, e, 0.0f, 0.0f) : glm::vec4(s, fn, 2.0f * fn - e, fn);
    return e <= 2.0f * fn ? glm::vec4(2.0f * fn - e, 2.0f * fn - s, 0.0f, 0.0f)
                          : glm::vec4(0.0f, 2.0f * fn - s, 0.0f, e - 2.0f * fn);
  }
  return glm::vec4(a, a + w, 0.0f, 0.0f);
}

} // namespace

glm::vec4 referenceSatBox(const SummedArea& sat, glm::vec2 lo, glm::vec2 hi, WrapMode wrap, int* pieces) {
  glm::vec2 w = glm::min(hi - lo, glm::vec2(float(sat.width), float(sat.height)));
  glm::vec4 sx = satSplit(lo.x, w.x, sat.width, wrap), sy = satSplit(lo.y, w.y, sat.height, wrap);
  bool x2 = sx.w > sx.z, y2 = sy.w > sy.z;
  glm::dvec4 sum = satPiece(sat, {sx.x, sy.x}, {sx.y, sy.y});
  if (x2) sum += satPiece(sat, {sx.z, sy.x}, {sx.w, sy.y});
  if (y2) sum += satPiece(sat, {sx.x, sy.z}, {sx.y, sy.w});
  if (x2 && y2) sum += satPiece(sat, {sx.z, sy.z}, {sx.w, sy.w});
  if (pieces) *pieces = 1 + int(x2) + int(y2) + int(x2 && y2);
  return glm::vec4(sum / (double(sat.scale) * double(w.x) * double(w.y)));
}

glm::vec2 satHalfExtent(const SummedArea& sat, glm::vec2 duvDx, glm::vec2 duvDy) {
  glm::vec2 n(float(sat.width), float(sat.height));
  glm::vec2 e = 0.5f * (glm::abs(duvDx) + glm::abs(duvDy)) * n;
  for (int k = 0; k < 2; ++k) e[k] = std::isnan(e[k]) ? 0.0f : std::min(e[k], 1e30f); // tf_finite_clamp
  return glm::clamp(e, glm::vec2(0.5f), 0.5f * n);
}

glm::vec4 referenceSat(const SummedArea& sat, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, WrapMode wrap,
                       int* texels) {
  glm::vec2 n(float(sat.width), float(sat.height));
  uv = referenceReduceUv(uv, wrap);
  glm::vec2 e = satHalfExtent(sat, duvDx, duvDy);
  glm::vec2 c = uv * n;
  int pieces = 1;
  glm::vec4 color = referenceSatBox(sat, c - e, c + e, wrap, &pieces);
  if (texels) *texels = 16 * pieces;
  return color;
}

// reference.cpp — CPU reference of lod / wrap / nearest / bilinear / trilinear / ripmap / barycentric,
// formula for formula as in shaders/include/texfilter/*.glsl (see their headers for sources).
#include "core/reference.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace {

constexpr float kL2Min = 5.4210109e-20f;  // 2^-64: smallest L^2 fed to log2 (TF_LOD_L2_MIN)
constexpr float kRhoMin = 2.3283064e-10f; // 2^-32: smallest rho fed to log2 (lod.glsl TF_LOD_RHO_MIN)

// Footprint component made safe: NaN -> 0, +-Inf and huge -> +-2^32 texels (tf_lod_sanitize).
float sanitize(float v) {
  if (std::isnan(v)) return 0.0f;
  return std::clamp(v, -kReferenceFootprintMax, kReferenceFootprintMax);
}

glm::vec2 sanitize(glm::vec2 v) { return {sanitize(v.x), sanitize(v.y)}; }

float clampLod(float d) { return std::clamp(d, kReferenceLodMin, kReferenceLodMax); }

// The lecture's L^2 in texels, sanitized (tf_lod_l2).
float footprintL2(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize) {
  glm::vec2 fx = sanitize(duvDx * texSize);
  glm::vec2 fy = sanitize(duvDy * texSize);
  return std::max(glm::dot(fx, fx), glm::dot(fy, fy));
}

// Footprint lengths rho_x, rho_y (Euclidean, in texels).
void footprintLengths(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize, float& rhoMax, float& rhoMin) {
  glm::vec2 fx = sanitize(duvDx * texSize);
  glm::vec2 fy = sanitize(duvDy * texSize);
  float rx = std::sqrt(glm::dot(fx, fx));
  float ry = std::sqrt(glm::dot(fy, fy));
  rhoMax = std::max(rx, ry);
  rhoMin = std::min(rx, ry);
}

// i mod n in [0, n) for any sign of i (tf_imod).
int imod(int i, int n) {
  int r = i % n;
  return r < 0 ? r + n : r;
}

// Texel coordinate made safe for int conversion (tf_texel_coord).
float texelCoord(float s) {
  if (std::isnan(s)) return 0.0f;
  return std::clamp(s, -16777216.0f, 16777216.0f);
}

} // namespace

float referenceFastLog2(float x) {
  assert(x > 0.0f && std::isfinite(x));
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  float e = float(int((bits >> 23) & 255u) - 128);             // floor(log2 x) - 1
  uint32_t mbits = (bits & 0x007fffffu) | 0x3f800000u;        // mantissa in [1, 2)
  float m;
  std::memcpy(&m, &mbits, sizeof m);
  return e + m;
}

float referenceLod(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize) {
  float l2 = std::max(footprintL2(duvDx, duvDy, texSize), kL2Min);
  return clampLod(0.5f * std::log2(l2));
}

float referenceLodLavapipe(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize) {
  float l2 = std::max(footprintL2(duvDx, duvDy, texSize), kL2Min);
  return clampLod(0.5f * referenceFastLog2(l2));
}

float referenceLodMaxComponent(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize) {
  glm::vec2 fx = glm::abs(sanitize(duvDx * texSize));
  glm::vec2 fy = glm::abs(sanitize(duvDy * texSize));
  float rho = std::max(std::max(fx.x, fx.y), std::max(fy.x, fy.y));
  return clampLod(std::log2(std::max(rho, kRhoMin)));
}

float referenceLodAniso(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize, float maxAniso, float* etaOut) {
  float rhoMax, rhoMin;
  footprintLengths(duvDx, duvDy, texSize, rhoMax, rhoMin);
  float a = std::max(maxAniso, 1.0f);
  // Clamp the eccentricity: rho_max / eta = max(rho_min, rho_max / max_aniso).
  float rho = std::max(rhoMin, rhoMax / a);
  if (etaOut) *etaOut = rho > 0.0f ? std::clamp(rhoMax / rho, 1.0f, a) : 1.0f;
  return clampLod(std::log2(std::max(rho, kRhoMin)));
}

float referenceAnisotropy(glm::vec2 duvDx, glm::vec2 duvDy, glm::vec2 texSize) {
  float rhoMax, rhoMin;
  footprintLengths(duvDx, duvDy, texSize, rhoMax, rhoMin);
  if (rhoMax <= 0.0f) return 1.0f;
  return std::clamp(rhoMax / std::max(rhoMin, rhoMax * 2.3283064e-10f), 1.0f, 4294967296.0f);
}

float referenceLodBiasClamp(float lambda, float bias, float minLod, float maxLod) {
  return std::clamp(lambda + bias, minLod, maxLod);
}

float referenceLodQuantize(float lambda, int fractionBits) {
  if (fractionBits <= 0) return lambda;
  float scale = std::exp2(float(std::min(fractionBits, 23)));
  float base = std::floor(lambda);
  return base + std::floor((lambda - base) * scale) / scale;
}

int referenceWrap(int i, int n, WrapMode mode) {
  assert(n > 0);
  switch (mode) {
  case WrapMode::Clamp:
    return std::clamp(i, 0, n - 1);
  case WrapMode::Mirror: {
    // (n - 1) - mirror((i mod 2n) - n), mirror(a) = a >= 0 ? a : -(1 + a)
    int a = imod(i, 2 * n) - n;
    return (n - 1) - (a >= 0 ? a : -(1 + a));
  }
  case WrapMode::Repeat:
  default:
    return imod(i, n);
  }
}

glm::vec4 referenceNearest(const ImageF& image, glm::vec2 uv, WrapMode wrap) {
  assert(image.width > 0 && image.height > 0);
  int i = int(std::floor(texelCoord(uv.x * float(image.width))));
  int j = int(std::floor(texelCoord(uv.y * float(image.height))));
  return image.at(referenceWrap(i, image.width, wrap), referenceWrap(j, image.height, wrap));
}

glm::vec2 referenceReduceUv(glm::vec2 uv, WrapMode wrap) {
  for (int k = 0; k < 2; ++k) {
    float& c = uv[k];
    if (std::isnan(c)) c = 0.0f;
    c = std::clamp(c, -16384.0f, 16384.0f);
    if (wrap == WrapMode::Repeat)
      c -= std::floor(c);
    else if (wrap == WrapMode::Mirror)
      c -= 2.0f * std::floor(0.5f * c);
    else
      c = std::clamp(c, -1.0f, 2.0f);
  }
  return uv;
}

namespace {

// Bilinear of a width x height grid of texels read through fetch(x, y) (wrapped indices).
template <typename Fetch>
glm::vec4 bilinearOf(int width, int height, glm::vec2 uv, WrapMode wrap, Fetch&& fetch) {
  // Texel space with centres at integers: st = uv * size - 0.5.
  float s = texelCoord(uv.x * float(width) - 0.5f);
  float t = texelCoord(uv.y * float(height) - 0.5f);
  float bs = std::floor(s), bt = std::floor(t);
  float alpha = s - bs, beta = t - bt;
  int i0 = int(bs), j0 = int(bt);
  int x0 = referenceWrap(i0, width, wrap), x1 = referenceWrap(i0 + 1, width, wrap);
  int y0 = referenceWrap(j0, height, wrap), y1 = referenceWrap(j0 + 1, height, wrap);
  // Lerp twice horizontally, once vertically.
  glm::vec4 top = glm::mix(fetch(x0, y0), fetch(x1, y0), alpha);
  glm::vec4 bottom = glm::mix(fetch(x0, y1), fetch(x1, y1), alpha);
  return glm::mix(top, bottom, beta);
}

} // namespace

glm::vec4 referenceBilinear(const ImageF& image, glm::vec2 uv, WrapMode wrap) {
  assert(image.width > 0 && image.height > 0);
  return bilinearOf(image.width, image.height, uv, wrap, [&](int x, int y) { return image.at(x, y); });
}

int referenceMipLevelNearest(float lambda, int levelCount) {
  int q = std::max(levelCount - 1, 0);
  if (!(lambda > 0.5f)) return 0;
  float d = std::ceil(std::min(lambda, float(q)) + 0.5f) - 1.0f;
  return std::clamp(int(d), 0, q);
}

glm::vec4 referenceMipNearest(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda, WrapMode wrap) {
  assert(!levels.empty());
  return referenceBilinear(levels[size_t(referenceMipLevelNearest(lambda, int(levels.size())))], uv, wrap);
}

glm::vec4 referenceTrilinear(const std::vector<ImageF>& levels, glm::vec2 uv, float lambda, WrapMode wrap,
                             int fractionBits) {
  assert(!levels.empty());
  int q = int(levels.size()) - 1;
  if (!(lambda > 0.0f)) return referenceBilinear(levels[0], uv, wrap); // magnification (and NaN)
  float l = referenceLodQuantize(std::min(lambda, float(q)), fractionBits);
  float d0 = std::floor(l);
  float f = l - d0;
  int level0 = int(d0);
  if (level0 >= q) return referenceBilinear(levels[size_t(q)], uv, wrap);
  glm::vec4 c0 = referenceBilinear(levels[size_t(level0)], uv, wrap);
  if (f <= 0.0f) return c0;
  glm::vec4 c1 = referenceBilinear(levels[size_t(level0 + 1)], uv, wrap);
  return glm::mix(c0, c1, f);
}

glm::vec4 referenceTrilinear(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy,
                             WrapMode wrap) {
  assert(!levels.empty());
  glm::vec2 size(float(levels[0].width), float(levels[0].height));
  return referenceTrilinear(levels, uv, referenceLod(duvDx, duvDy, size), wrap);
}

glm::vec2 referenceRipmapLevel(glm::vec2 duvDx, glm::vec2 duvDy, glm::ivec2 baseSize) {
  glm::ivec2 n = glm::max(baseSize, glm::ivec2(1));
  glm::vec2 extent = glm::max(glm::abs(duvDx), glm::abs(duvDy)) * glm::vec2(n);
  glm::vec2 level;
  for (int k = 0; k < 2; ++k) // false for NaN: level 0
    level[k] = extent[k] > 1.0f ? std::log2(std::min(extent[k], 1e30f)) : 0.0f;
  glm::vec2 last(float(glm::findMSB(n.x)), float(glm::findMSB(n.y)));
  return glm::min(level, last);
}

glm::vec4 referenceRipmapBilinear(const Ripmap& ripmap, int i, int j, glm::vec2 uv, WrapMode wrap) {
  assert(i >= 0 && i < ripmap.levelsX && j >= 0 && j < ripmap.levelsY);
  int ox = ripmap.offsetX[size_t(i)], oy = ripmap.offsetY[size_t(j)];
  return bilinearOf(ripmap.sizeX[size_t(i)], ripmap.sizeY[size_t(j)], uv, wrap,
                    [&](int x, int y) { return ripmap.atlas.at(ox + x, oy + y); });
}

RipmapBlend referenceRipmapBlend(glm::vec2 level, glm::ivec2 last) {
  glm::ivec2 i0 = glm::ivec2(glm::floor(level));
  glm::vec2 f = level - glm::vec2(i0);
  glm::ivec2 i1 = glm::min(i0 + 1, last);
  return {{{i0.x, i0.y}, {i1.x, i0.y}, {i0.x, i1.y}, {i1.x, i1.y}},
          {(1.0f - f.x) * (1.0f - f.y), f.x * (1.0f - f.y), (1.0f - f.x) * f.y, f.x * f.y}};
}

glm::vec4 referenceRipmap(const Ripmap& ripmap, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, WrapMode wrap,
                          glm::vec2* levelOut, int* texelsOut) {
  assert(ripmap.levelsX > 0 && ripmap.levelsY > 0);
  glm::ivec2 base(ripmap.sizeX[0], ripmap.sizeY[0]);
  uv = referenceReduceUv(uv, wrap);
  // The x level from the extent along u, the y level from the extent along v
  glm::vec2 level = referenceRipmapLevel(duvDx, duvDy, base);
  // Quadrilinear: the four neighbouring levels
  RipmapBlend blend = referenceRipmapBlend(level, glm::ivec2(ripmap.levelsX - 1, ripmap.levelsY - 1));
  glm::vec4 sum(0.0f);
  int texels = 0;
  for (int k = 0; k < 4; ++k) {
    sum += blend.weight[k] * referenceRipmapBilinear(ripmap, blend.level[k].x, blend.level[k].y, uv, wrap);
    texels += blend.weight[k] > 0.0f ? 4 : 0;
  }
  if (levelOut) *levelOut = level;
  if (texelsOut) *texelsOut = texels;
  return sum;
}

glm::vec3 referenceBarycentric(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  auto signedArea = [](glm::vec2 p0, glm::vec2 p1, glm::vec2 p2) {
    glm::vec2 e1 = p1 - p0, e2 = p2 - p0;
    return 0.5f * (e1.x * e2.y - e2.x * e1.y);
  };
  float area = signedArea(a, b, c);
  glm::vec2 e1 = b - a, e2 = c - a, e3 = c - b;
  float scale = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
  if (!(std::abs(2.0f * area) > 1e-7f * scale)) return glm::vec3(1.0f / 3.0f);
  float alpha = signedArea(p, b, c) / area;
  float beta = signedArea(a, p, c) / area;
  return {alpha, beta, 1.0f - alpha - beta};
}

glm::vec3 referencePerspectiveWeights(glm::vec3 screenBary, glm::vec3 invW) {
  glm::vec3 v = screenBary * invW;
  float s = v.x + v.y + v.z;
  if (!(std::abs(s) > 0.0f) || std::isinf(s)) return screenBary;
  return v / s;
}

// testkit.cpp — see testkit.h.
#include "testkit.h"

#include "scene_rays.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <regex>

namespace {

// Candidate coordinates on one axis of the coordinate box [c - e, c + e]: the ends and every
// texel-centre line inside (where the piecewise-linear interpolation has its kinks).
std::vector<double> axisCandidates(double c, double e) {
  std::vector<double> v = {c - e, c + e};
  for (double k = std::ceil(c - e - 0.5); k + 0.5 < c + e; k += 1.0)
    if (k + 0.5 > c - e) v.push_back(k + 0.5);
  return v;
}

} // namespace

void bilinearRange(const ImageF& level, glm::dvec2 uv, glm::dvec2 err, WrapMode wrap, glm::vec4& lo, glm::vec4& hi) {
  double s = uv.x * level.width, t = uv.y * level.height;
  lo = glm::vec4(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (double ss : axisCandidates(s, err.x))
    for (double tt : axisCandidates(t, err.y)) {
      glm::vec4 c = glm::vec4(bilinearTexelExact(level, ss, tt, wrap));
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
}


std::vector<PixelGeometry> scenePixelGeometry(const Scene& scene, int width, int height) {
  SceneRays rays = buildSceneRays(scene, width, height);
  std::vector<PixelGeometry> out(size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      RayHit hit = castRay(rays, x + 0.5, y + 0.5);
      PixelGeometry& g = out[size_t(y) * width + x];
      if (hit.triangle < 0) continue;
      g.hit = true;
      g.uv = hit.uv;
      // The Jacobian: central differences on the triangle's (unbounded) plane.
      const double h = 1.0 / 64.0;
      auto uvThrough = [&](double px, double py) {
        glm::dvec2 uv;
        if (!triangleUv(rays, hit.triangle, px, py, uv)) return glm::dvec2(std::numeric_limits<double>::infinity());
        return uv;
      };
      g.duvDx = (uvThrough(x + 0.5 + h, y + 0.5) - uvThrough(x + 0.5 - h, y + 0.5)) / (2.0 * h);
      g.duvDy = (uvThrough(x + 0.5, y + 0.5 + h) - uvThrough(x + 0.5, y + 0.5 - h)) / (2.0 * h);
    }
  return out;
}

size_t countNonFinite(const ImageF& image) {
  size_t n = 0;
  for (const glm::vec4& p : image.pixels)
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) || !std::isfinite(p.a)) ++n;
  return n;
}

std::vector<ImageF> quantizedLevels(const TextureData& texture) {
  std::vector<ImageF> levels = texture.levels;
  for (ImageF& level : levels)
    for (glm::vec4& p : level.pixels) p = quantizeTexel(p, texture.format);
  return levels;
}

glm::dvec2 specLodBounds(glm::dvec2 duvDx, glm::dvec2 duvDy, glm::dvec2 texSize, int lodBits) {
  glm::dvec2 dx = glm::abs(duvDx * texSize), dy = glm::abs(duvDy * texSize);
  double mu = std::max(dx.x, dy.x), mv = std::max(dx.y, dy.y);
  double rhoMin = std::max(mu, mv);
  double rhoMax = std::max(std::sqrt(2.0) * std::max(dx.x + dx.y, dy.x + dy.y), mu + mv);
  double err = std::ldexp(1.0, -lodBits);
  // log2(0) = -inf: a zero footprint is magnification, which the caller clamps.
  return glm::dvec2(std::log2(rhoMin) - err, std::log2(rhoMax) + err);
}

void trilinearColorRange(const std::vector<ImageF>& levels, glm::dvec2 uv, double lodMin, double lodMax,
                         WrapMode wrap, int uvwBits, glm::vec4& lo, glm::vec4& hi, glm::dvec2 uvError) {
  const int last = int(levels.size()) - 1;
  const double err = std::ldexp(1.0, -uvwBits);
  double a = std::clamp(lodMin, 0.0, double(last)), b = std::clamp(lodMax, 0.0, double(last));
  lo = glm::vec4(std::numeric_limits<float>::infinity());
  hi = -lo;
  std::vector<glm::vec4> levelLo(levels.size()), levelHi(levels.size());
  std::vector<bool> done(levels.size(), false);
  auto range = [&](int k) {
    glm::dvec2 box = err + uvError * glm::dvec2(levels[size_t(k)].width, levels[size_t(k)].height);
    if (!done[size_t(k)]) bilinearRange(levels[size_t(k)], uv, box, wrap, levelLo[size_t(k)], levelHi[size_t(k)]);
    done[size_t(k)] = true;
  };
  int k0 = int(std::floor(a)), k1 = std::min(int(std::floor(b)), last);
  for (int k = k0; k <= k1; ++k) {
    range(k);
    if (k == last) { // clamped at the last level: no blend
      lo = glm::min(lo, levelLo[size_t(k)]);
      hi = glm::max(hi, levelHi[size_t(k)]);
      continue;
    }
    range(k + 1);
    // Fractions of the pair (k, k + 1) the LOD range covers; the blend is linear in f.
    double f0 = std::clamp(a - k, 0.0, 1.0), f1 = std::clamp(b - k, 0.0, 1.0);
    for (double f : {f0, f1}) {
      float ff = float(f);
      lo = glm::min(lo, glm::mix(levelLo[size_t(k)], levelLo[size_t(k + 1)], ff));
      hi = glm::max(hi, glm::mix(levelHi[size_t(k)], levelHi[size_t(k + 1)], ff));
    }
  }
}

std::string driverIdentity(const std::string& description) {
  return std::regex_replace(description, std::regex(", [0-9]+ bits\\)"), ")");
}


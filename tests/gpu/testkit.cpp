// testkit.cpp — see testkit.h.
#include "testkit.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <regex>

namespace {

struct Triangle {
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
};

// Ray o + t d against the triangle's plane: barycentrics (b0, b1, b2) and t; false when parallel.
bool intersectPlane(const Triangle& tri, glm::dvec3 o, glm::dvec3 d, glm::dvec3& bary, double& t) {
  glm::dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
  glm::dvec3 pv = glm::cross(d, e2);
  double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-300) return false;
  double inv = 1.0 / det;
  glm::dvec3 tv = o - tri.p[0];
  double b1 = glm::dot(tv, pv) * inv;
  glm::dvec3 qv = glm::cross(tv, e1);
  double b2 = glm::dot(d, qv) * inv;
  t = glm::dot(e2, qv) * inv;
  bary = glm::dvec3(1.0 - b1 - b2, b1, b2);
  return true;
}

glm::dvec2 uvAt(const Triangle& tri, glm::dvec3 bary) {
  return bary.x * tri.uv[0] + bary.y * tri.uv[1] + bary.z * tri.uv[2];
}

// The ray through image position (x, y) in pixels (pixel centres at i + 0.5).
void pixelRay(const glm::dmat4& invViewProj, int width, int height, double x, double y, glm::dvec3& o,
              glm::dvec3& d) {
  double nx = 2.0 * x / width - 1.0, ny = 2.0 * y / height - 1.0; // Vulkan NDC: y down, z in [0, 1]
  glm::dvec4 a = invViewProj * glm::dvec4(nx, ny, 0.0, 1.0);
  glm::dvec4 b = invViewProj * glm::dvec4(nx, ny, 1.0, 1.0);
  o = glm::dvec3(a) / a.w;
  d = glm::dvec3(b) / b.w - o;
}

int wrapIndex(int i, int n, WrapMode mode) {
  switch (mode) {
  case WrapMode::Clamp: return std::clamp(i, 0, n - 1);
  case WrapMode::Mirror: {
    int period = 2 * n;
    int m = ((i % period) + period) % period;
    return m < n ? m : period - 1 - m;
  }
  default: return ((i % n) + n) % n;
  }
}

// Bilinear at texel-space (s, t) (texel centres at i + 0.5).
glm::vec4 bilinearTexel(const ImageF& level, double s, double t, WrapMode wrap) {
  double x = s - 0.5, y = t - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  int x0 = int(fx), y0 = int(fy);
  double ax = x - fx, ay = y - fy;
  auto texel = [&](int i, int j) {
    return glm::dvec4(level.at(wrapIndex(i, level.width, wrap), wrapIndex(j, level.height, wrap)));
  };
  glm::dvec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax);
  glm::dvec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax);
  return glm::vec4(glm::mix(top, bottom, ay));
}

// Candidate coordinates on one axis of the coordinate box [c - e, c + e]: the ends and every
// texel-centre line inside (where the piecewise-linear interpolation has its kinks).
std::vector<double> axisCandidates(double c, double e) {
  std::vector<double> v = {c - e, c + e};
  for (double k = std::ceil(c - e - 0.5); k + 0.5 < c + e; k += 1.0)
    if (k + 0.5 > c - e) v.push_back(k + 0.5);
  return v;
}

// Per-channel range of bilinear on one level over the coordinate box around uv.
void bilinearRange(const ImageF& level, glm::dvec2 uv, double err, WrapMode wrap, glm::vec4& lo, glm::vec4& hi) {
  double s = uv.x * level.width, t = uv.y * level.height;
  lo = glm::vec4(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (double ss : axisCandidates(s, err))
    for (double tt : axisCandidates(t, err)) {
      glm::vec4 c = bilinearTexel(level, ss, tt, wrap);
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
}

} // namespace

std::vector<PixelGeometry> scenePixelGeometry(const Scene& scene, int width, int height) {
  std::vector<Vertex> vertices;
  std::vector<DrawBatch> batches; // every texture's triangles alike: the geometry is what counts here
  buildDrawList(scene, vertices, batches);
  std::vector<Triangle> triangles(vertices.size() / 3);
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      triangles[i].p[k] = glm::dvec3(vertices[3 * i + k].position);
      triangles[i].uv[k] = glm::dvec2(vertices[3 * i + k].uv);
    }
  glm::dmat4 viewProj = glm::dmat4(cameraViewProj(scene.camera, float(width) / float(height)));
  glm::dmat4 inv = glm::inverse(viewProj);
  const double nearT = 0.0, farT = 1.0; // t in [0, 1] spans the near plane to the far plane
  std::vector<PixelGeometry> out(size_t(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 o, d;
      pixelRay(inv, width, height, x + 0.5, y + 0.5, o, d);
      int best = -1;
      double bestT = farT;
      glm::dvec3 bestBary(0.0);
      for (size_t i = 0; i < triangles.size(); ++i) {
        glm::dvec3 bary;
        double t;
        if (!intersectPlane(triangles[i], o, d, bary, t)) continue;
        const double eps = -1e-9;
        if (bary.x < eps || bary.y < eps || bary.z < eps || t < nearT || t > bestT) continue;
        best = int(i);
        bestT = t;
        bestBary = bary;
      }
      PixelGeometry& g = out[size_t(y) * width + x];
      if (best < 0) continue;
      const Triangle& tri = triangles[size_t(best)];
      g.hit = true;
      g.uv = uvAt(tri, bestBary);
      // The Jacobian: central differences on the triangle's (unbounded) plane.
      const double h = 1.0 / 64.0;
      auto uvThrough = [&](double px, double py) {
        glm::dvec3 oo, dd, bary;
        double t;
        pixelRay(inv, width, height, px, py, oo, dd);
        if (!intersectPlane(tri, oo, dd, bary, t)) return glm::dvec2(std::numeric_limits<double>::infinity());
        return uvAt(tri, bary);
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

glm::vec4 quantizeTexel(glm::vec4 linear, TexelFormat format) {
  if (format == TexelFormat::Float32) return linear;
  auto code = [](float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f; };
  glm::vec4 q;
  for (int c = 0; c < 3; ++c)
    q[c] = format == TexelFormat::Srgb8 ? srgbToLinear(code(linearToSrgb(linear[c]))) : code(linear[c]);
  q.a = code(linear.a);
  return q;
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
                         WrapMode wrap, int uvwBits, glm::vec4& lo, glm::vec4& hi) {
  const int last = int(levels.size()) - 1;
  const double err = std::ldexp(1.0, -uvwBits);
  double a = std::clamp(lodMin, 0.0, double(last)), b = std::clamp(lodMax, 0.0, double(last));
  lo = glm::vec4(std::numeric_limits<float>::infinity());
  hi = -lo;
  std::vector<glm::vec4> levelLo(levels.size()), levelHi(levels.size());
  std::vector<bool> done(levels.size(), false);
  auto range = [&](int k) {
    if (!done[size_t(k)]) bilinearRange(levels[size_t(k)], uv, err, wrap, levelLo[size_t(k)], levelHi[size_t(k)]);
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


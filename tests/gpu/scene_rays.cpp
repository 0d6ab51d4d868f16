// scene_rays.cpp — see scene_rays.h.
#include "scene_rays.h"

#include "core/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

// Ray o + t d against the triangle's plane: barycentrics (b0, b1, b2) and t; false when parallel.
bool intersectPlane(const SceneTriangle& tri, glm::dvec3 o, glm::dvec3 d, glm::dvec3& bary, double& t) {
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

glm::dvec2 uvAt(const SceneTriangle& tri, glm::dvec3 bary) {
  return bary.x * tri.uv[0] + bary.y * tri.uv[1] + bary.z * tri.uv[2];
}

// The ray through image position (x, y) in pixels, from the near plane (t = 0) to the far plane
// (t = 1). Vulkan NDC: y down, z in [0, 1].
void pixelRay(const SceneRays& r, double x, double y, glm::dvec3& o, glm::dvec3& d) {
  double nx = 2.0 * x / r.width - 1.0, ny = 2.0 * y / r.height - 1.0;
  glm::dvec4 a = r.invViewProj * glm::dvec4(nx, ny, 0.0, 1.0);
  glm::dvec4 b = r.invViewProj * glm::dvec4(nx, ny, 1.0, 1.0);
  o = glm::dvec3(a) / a.w;
  d = glm::dvec3(b) / b.w - o;
}

// In-plane barycentrics of p (on or near the plane of tri), unbounded.
glm::dvec3 planeBarycentrics(const SceneTriangle& tri, glm::dvec3 p) {
  glm::dvec3 v0 = tri.p[1] - tri.p[0], v1 = tri.p[2] - tri.p[0], v2 = p - tri.p[0];
  double d00 = glm::dot(v0, v0), d01 = glm::dot(v0, v1), d11 = glm::dot(v1, v1);
  double d20 = glm::dot(v2, v0), d21 = glm::dot(v2, v1);
  double denom = d00 * d11 - d01 * d01;
  double b1 = (d11 * d20 - d01 * d21) / denom, b2 = (d00 * d21 - d01 * d20) / denom;
  return glm::dvec3(1.0 - b1 - b2, b1, b2);
}

// Whether b lies in a's plane with a's affine uv map (so a renderer extending one over the other
// gives the same uv): b's vertices on a's plane and a's uv there equal to b's.
bool sameMapping(const SceneTriangle& a, const SceneTriangle& b, double scale) {
  glm::dvec3 n = glm::normalize(glm::cross(a.p[1] - a.p[0], a.p[2] - a.p[0]));
  for (int k = 0; k < 3; ++k) {
    if (std::abs(glm::dot(b.p[k] - a.p[0], n)) > 1e-9 * scale) return false;
    glm::dvec2 uv = uvAt(a, planeBarycentrics(a, b.p[k]));
    glm::dvec2 d = glm::abs(uv - b.uv[k]);
    if (std::max(d.x, d.y) > 1e-9 * (1.0 + std::max(a.uvMagnitude, b.uvMagnitude))) return false;
  }
  return true;
}

// The triangle clipped at the near plane (clip z >= 0, Vulkan), in screen pixels.
std::vector<glm::dvec2> screenPolygon(const SceneRays& r, const SceneTriangle& tri) {
  glm::dvec4 c[3];
  for (int k = 0; k < 3; ++k) c[k] = r.viewProj * glm::dvec4(tri.p[k], 1.0);
  std::vector<glm::dvec4> clipped;
  for (int k = 0; k < 3; ++k) { // Sutherland-Hodgman against z >= 0
    glm::dvec4 a = c[k], b = c[(k + 1) % 3];
    if (a.z >= 0.0) clipped.push_back(a);
    if ((a.z >= 0.0) != (b.z >= 0.0)) clipped.push_back(glm::mix(a, b, a.z / (a.z - b.z)));
  }
  std::vector<glm::dvec2> poly;
  for (const glm::dvec4& v : clipped)
    poly.push_back({(v.x / v.w + 1.0) * 0.5 * r.width, (v.y / v.w + 1.0) * 0.5 * r.height});
  return poly;
}

// Separating-axis test of a convex polygon against the square [x0, x1] x [y0, y1].
bool polygonOverlapsBox(const std::vector<glm::dvec2>& poly, double x0, double y0, double x1, double y1) {
  const glm::dvec2 box[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (size_t k = 0; k < poly.size(); ++k) {
    glm::dvec2 e = poly[(k + 1) % poly.size()] - poly[k];
    glm::dvec2 n(-e.y, e.x);
    double pmin = 1e300, pmax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const glm::dvec2& p : poly) { pmin = std::min(pmin, glm::dot(n, p)); pmax = std::max(pmax, glm::dot(n, p)); }
    for (const glm::dvec2& p : box) { bmin = std::min(bmin, glm::dot(n, p)); bmax = std::max(bmax, glm::dot(n, p)); }
    if (pmax < bmin || bmax < pmin) return false;
  }
  return true; // the box's own axes were tested by the caller's bounding-box loop
}

void addCandidates(SceneRays& r, int index) {
  const std::vector<glm::dvec2>& poly = r.screen[size_t(index)];
  if (poly.size() < 3) return;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const glm::dvec2& p : poly) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  const double margin = 0.01; // pixels: conservative against rounding of the projection
  int x0 = std::max(int(std::floor(lo.x - margin)), 0), x1 = std::min(int(std::floor(hi.x + margin)), r.width - 1);
  int y0 = std::max(int(std::floor(lo.y - margin)), 0), y1 = std::min(int(std::floor(hi.y + margin)), r.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (polygonOverlapsBox(poly, x - margin, y - margin, x + 1 + margin, y + 1 + margin))
        r.candidates[size_t(y) * r.width + x].push_back(index);
}

// Where triangle `index`'s plane meets the ray through (x, y): uv and the hit's clip w and depth.
bool planeHit(const SceneRays& r, int index, double x, double y, glm::dvec2& uv, double& w, double& depth) {
  const SceneTriangle& tri = r.triangles[size_t(index)];
  glm::dvec3 o, d, bary;
  double t;
  pixelRay(r, x, y, o, d);
  if (!intersectPlane(tri, o, d, bary, t)) return false;
  glm::dvec4 c = r.viewProj * glm::dvec4(o + t * d, 1.0);
  uv = uvAt(tri, bary);
  w = c.w;
  depth = c.z / c.w;
  return std::isfinite(uv.x) && std::isfinite(uv.y);
}

// A hash of 32 bits (Chris Wellons' "lowbias32", from his hash-prospector write-up), for jitter.
uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

} // namespace

SceneRays buildSceneRays(const Scene& scene, int width, int height) {
  SceneRays r;
  r.width = width;
  r.height = height;
  std::vector<Vertex> vertices;
  std::vector<DrawBatch> batches; // every texture's triangles alike: the geometry is what counts here
  buildDrawList(scene, vertices, batches);
  r.triangles.resize(vertices.size() / 3);
  double scale = 1.0;
  for (size_t i = 0; i < r.triangles.size(); ++i) {
    SceneTriangle& t = r.triangles[i];
    for (int k = 0; k < 3; ++k) {
      t.p[k] = glm::dvec3(vertices[3 * i + k].position);
      t.uv[k] = glm::dvec2(vertices[3 * i + k].uv);
      t.uvMagnitude = std::max({t.uvMagnitude, std::abs(t.uv[k].x), std::abs(t.uv[k].y)});
      scale = std::max({scale, std::abs(t.p[k].x), std::abs(t.p[k].y), std::abs(t.p[k].z)});
    }
  }
  for (size_t i = 0; i < r.triangles.size(); ++i) {
    r.triangles[i].mapping = int(i);
    for (size_t j = 0; j < i; ++j)
      if (r.triangles[j].mapping == int(j) && sameMapping(r.triangles[j], r.triangles[i], scale)) {
        r.triangles[i].mapping = int(j);
        break;
      }
  }
  r.viewProj = glm::dmat4(cameraViewProj(scene.camera, float(width) / float(height)));
  r.invViewProj = glm::inverse(r.viewProj);
  r.candidates.assign(size_t(width) * height, {});
  for (size_t i = 0; i < r.triangles.size(); ++i) r.screen.push_back(screenPolygon(r, r.triangles[i]));
  for (size_t i = 0; i < r.triangles.size(); ++i) addCandidates(r, int(i));
  return r;
}

RayHit castRay(const SceneRays& r, double x, double y) {
  RayHit hit;
  int px = std::clamp(int(std::floor(x)), 0, r.width - 1), py = std::clamp(int(std::floor(y)), 0, r.height - 1);
  glm::dvec3 o, d;
  pixelRay(r, x, y, o, d);
  double bestT = 1.0; // t in [0, 1] spans the near plane to the far plane
  for (int i : r.candidates[size_t(py) * r.width + px]) {
    const SceneTriangle& tri = r.triangles[size_t(i)];
    glm::dvec3 bary;
    double t;
    if (!intersectPlane(tri, o, d, bary, t)) continue;
    const double eps = -1e-9;
    if (bary.x < eps || bary.y < eps || bary.z < eps || t < 0.0 || t > bestT) continue;
    hit.triangle = i;
    hit.uv = uvAt(tri, bary);
    bestT = t;
  }
  return hit;
}

bool triangleUv(const SceneRays& r, int triangle, double x, double y, glm::dvec2& uv) {
  double w, depth;
  return planeHit(r, triangle, x, y, uv, w, depth) && w > 0.0 && depth <= 1.0;
}

namespace {

// Screen-space barycentrics of p in the 2D triangle (a, b, c), unbounded; false when degenerate.
bool screenBarycentrics(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 p, glm::dvec3& l) {
  double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (!(std::abs(det) > 1e-300)) return false;
  double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
  double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
  l = glm::dvec3(1.0 - l1 - l2, l1, l2);
  return true;
}

// Vertex snapping (each rasterized vertex moved by delta_i, |delta_i| <= 2^-subPixelPrecisionBits
// per axis) changes what an invocation at a fixed screen point p interpolates, to first order, by
// -sum_i lambda_i(p) grad(uv)(p) . delta_i (the screen barycentrics lambda shift as if p had moved
// by -lambda_i delta_i), so |d uv| <= snap (|duv/dx| + |duv/dy|) sum_i |lambda_i(p)|: 1 inside the
// triangle, more for a helper invocation outside a thin one. The difference of two points (a
// derivative) moves by at most snap |grad uv| sum_i |lambda_i(p1) - lambda_i(p0)| plus the change
// of the gradient between them. A triangle clipped at the near plane is rasterized as the fan of
// its clipped polygon (new vertices, snapped too); the pixel and its helpers belong to the fan
// triangle that covers the pixel centre: the one with the least sum |lambda| there (1 inside).
struct SnapTriangle {
  glm::dvec2 v[3];
  bool valid = false;
};

SnapTriangle snapTriangle(const SceneRays& r, int triangle, glm::dvec2 centre) {
  const std::vector<glm::dvec2>& poly = r.screen[size_t(triangle)];
  SnapTriangle best;
  double least = 1e300;
  for (size_t k = 1; k + 1 < poly.size(); ++k) {
    glm::dvec3 l;
    if (!screenBarycentrics(poly[0], poly[k], poly[k + 1], centre, l)) continue;
    double sum = std::abs(l.x) + std::abs(l.y) + std::abs(l.z);
    if (sum < least) {
      least = sum;
      best = {{poly[0], poly[k], poly[k + 1]}, true};
    }
  }
  return best;
}

// sum_i |lambda_i(p0)| (step = false) or sum_i |lambda_i(p1) - lambda_i(p0)| (step = true).
double snapGain(const SnapTriangle& t, glm::dvec2 p0, glm::dvec2 p1, bool step) {
  glm::dvec3 l0, l1;
  if (!t.valid || !screenBarycentrics(t.v[0], t.v[1], t.v[2], p0, l0) ||
      !screenBarycentrics(t.v[0], t.v[1], t.v[2], p1, l1))
    return 1e30; // degenerate: no bound (the pixel fails rather than pass unchecked)
  glm::dvec3 v = step ? glm::abs(l1 - l0) : glm::abs(l0);
  return v.x + v.y + v.z;
}

TriangleFootprint triangleFootprint(const SceneRays& r, int triangle, int x, int y) {
  TriangleFootprint f;
  f.triangle = triangle;
  f.uvMagnitude = r.triangles[size_t(triangle)].uvMagnitude;
  double cx = x + 0.5, cy = y + 0.5;
  int qx = x & ~1, qy = y & ~1;
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 2; ++col)
      if (!triangleUv(r, triangle, qx + col + 0.5, qy + row + 0.5, f.quad[row][col])) f.quadOutside = true;
  // uv and its second derivatives (central differences, h = 1/2 pixel) at the centre.
  const double h = 0.5;
  glm::dvec2 s[3][3];
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i)
      if (!triangleUv(r, triangle, cx + i * h, cy + j * h, s[j + 1][i + 1])) f.quadOutside = true;
  f.uv = s[1][1];
  auto centre = [&](int row, int col) { return glm::dvec2(qx + col + 0.5, qy + row + 0.5); };
  const SnapTriangle snapped = snapTriangle(r, triangle, glm::dvec2(cx, cy));
  f.gainCentre = snapGain(snapped, glm::dvec2(cx, cy), glm::dvec2(cx, cy), false);
  f.gainQuad = f.gainCentre;
  for (int k = 0; k < 2; ++k) {
    for (int m = 0; m < 2; ++m) f.gainQuad = std::max(f.gainQuad, snapGain(snapped, centre(k, m), centre(k, m), false));
    f.gainStepX[k] = snapGain(snapped, centre(k, 0), centre(k, 1), true);
    f.gainStepY[k] = snapGain(snapped, centre(0, k), centre(1, k), true);
  }
  f.uvxx = (s[1][2] - 2.0 * s[1][1] + s[1][0]) / (h * h);
  f.uvyy = (s[2][1] - 2.0 * s[1][1] + s[0][1]) / (h * h);
  f.uvxy = (s[2][2] - s[0][2] - s[2][0] + s[0][0]) / (4.0 * h * h);
  return f;
}

} // namespace

std::vector<PixelFootprint> scenePixelFootprints(const SceneRays& r, double edgeMargin) {
  std::vector<PixelFootprint> out(size_t(r.width) * r.height);
  const double kPi = 3.14159265358979323846;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      PixelFootprint& f = out[size_t(y) * r.width + x];
      double cx = x + 0.5, cy = y + 0.5;
      RayHit hit = castRay(r, cx, cy);
      if (hit.triangle < 0) continue;
      f.hit = true;
      f.candidates.push_back(triangleFootprint(r, hit.triangle, x, y));
      std::vector<int> mappings = {r.triangles[size_t(hit.triangle)].mapping};
      for (int k = 0; k < 16; ++k) { // rays around the centre at the margin
        double a = k * kPi / 8;
        RayHit h = castRay(r, cx + edgeMargin * std::cos(a), cy + edgeMargin * std::sin(a));
        if (h.triangle < 0) {
          f.nearEdge = f.background = true;
          continue;
        }
        int mapping = r.triangles[size_t(h.triangle)].mapping;
        if (std::find(mappings.begin(), mappings.end(), mapping) != mappings.end()) continue;
        f.nearEdge = true;
        mappings.push_back(mapping);
        f.candidates.push_back(triangleFootprint(r, h.triangle, x, y));
      }
    }
  return out;
}

void quadDerivatives(const TriangleFootprint& f, int x, int y, bool coarse, glm::dvec2& duvDx, glm::dvec2& duvDy) {
  int col = coarse ? 0 : (x & 1), row = coarse ? 0 : (y & 1);
  duvDx = f.quad[row][1] - f.quad[row][0];
  duvDy = f.quad[1][col] - f.quad[0][col];
}

glm::dvec4 bilinearTexelExact(const ImageF& level, double s, double t, WrapMode wrap) {
  double x = s - 0.5, y = t - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  int x0 = int(fx), y0 = int(fy);
  double ax = x - fx, ay = y - fy;
  auto texel = [&](int i, int j) {
    return glm::dvec4(level.at(referenceWrap(i, level.width, wrap), referenceWrap(j, level.height, wrap)));
  };
  glm::dvec4 top = glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax);
  glm::dvec4 bottom = glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax);
  return glm::mix(top, bottom, ay);
}

ImageF cpuTruth(const SceneRays& r, const ImageF& level0, WrapMode wrap, int n, uint32_t seed, bool extendCentre) {
  ImageF out = makeImage(r.width, r.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      int centre = extendCentre ? castRay(r, x + 0.5, y + 0.5).triangle : -1;
      if (extendCentre && centre < 0) continue; // not rasterized: the background
      glm::dvec4 sum(0.0);
      int count = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          uint32_t h = hash32(seed ^ hash32(uint32_t(x) + hash32(uint32_t(y) + hash32(uint32_t(j * n + i)))));
          double sx = x + (i + double(h & 0xffffu) / 65536.0) / n, sy = y + (j + double(h >> 16) / 65536.0) / n;
          glm::dvec2 uv;
          bool seen;
          if (extendCentre) {
            double w, depth;
            seen = planeHit(r, centre, sx, sy, uv, w, depth) && w > 0.0;
            if (!seen) continue; // a sample behind the eye is dropped
          } else {
            RayHit hit = castRay(r, sx, sy);
            seen = hit.triangle >= 0;
            uv = hit.uv;
          }
          if (seen) sum += bilinearTexelExact(level0, uv.x * level0.width, uv.y * level0.height, wrap);
          ++count; // a ray that sees nothing adds the background, 0
        }
      if (count > 0) out.at(x, y) = glm::vec4(glm::vec3(sum / double(count)), 1.0f);
    }
  return out;
}

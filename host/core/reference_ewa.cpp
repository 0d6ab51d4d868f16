// reference_ewa.cpp — CPU reference of the EWA filter (see reference_ewa.h and
// shaders/include/texfilter/ewa.glsl, whose steps this follows one to one).
#include "core/reference_ewa.h"

#include "core/reference.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace {

/// The shader's tf_ewa_sanitize: NaN components -> 0, Inf / huge clamped, then scaled to 1e8 texels.
void sanitize(glm::vec2& jx, glm::vec2& jy) {
  float* v[4] = {&jx.x, &jx.y, &jy.x, &jy.y};
  float m = 0.0f;
  for (float* c : v) {
    if (std::isnan(*c)) *c = 0.0f;
    *c = std::clamp(*c, -1e30f, 1e30f);
    m = std::max(m, std::fabs(*c));
  }
  if (m > 1e8f) {
    jx *= 1e8f / m;
    jy *= 1e8f / m;
  }
}

/// Row spans of the scan (shared by ewaScan and ewaSampleLevel): calls visit(x, y, r2) per texel.
template <typename Visit>
int scanConic(const EwaConic& k, glm::vec2 c, int budget, Visit&& visit) {
  const float invF = 1.0f / k.f;
  const float a = k.a * invF, b = k.b * invF, cc = k.c * invF;
  const float halfV = std::sqrt(k.a);
  const int y0 = int(std::ceil(c.y - halfV));
  const int y1 = int(std::floor(c.y + halfV));
  const float invA = 1.0f / k.a;
  int read = 0;
  for (int y = y0; y <= y1 && read < budget; ++y) {
    const float V = float(y) - c.y;
    // Span of this row inside the ellipse: Q(U, V) <= F
    const float h = std::max(k.a - V * V, 0.0f);
    const float mid = c.x - 0.5f * k.b * V * invA;
    const float halfU = std::sqrt(k.f * h) * invA;
    const int x0 = int(std::ceil(mid - halfU));
    const int x1 = std::min(int(std::floor(mid + halfU)), x0 + (budget - read) - 1);
    for (int x = x0; x <= x1; ++x) {
      const float U = float(x) - c.x;
      visit(x, y, (a * U + b * V) * U + cc * V * V);
    }
    read += std::max(x1 - x0 + 1, 0);
  }
  return read;
}

} // namespace

EwaConic ewaConic(glm::vec2 jx, glm::vec2 jy, float reconstruction) {
  EwaConic k;
  k.a = jx.y * jx.y + jy.y * jy.y + reconstruction;
  k.b = -2.0f * (jx.x * jx.y + jy.x * jy.y);
  k.c = jx.x * jx.x + jy.x * jy.x + reconstruction;
  k.f = k.a * k.c - 0.25f * k.b * k.b;
  return k;
}

EwaAxes ewaAxes(glm::vec2 jx, glm::vec2 jy) {
  sanitize(jx, jy);
  // Compute the footprint's covariance J J^T
  const float suu = jx.x * jx.x + jy.x * jy.x;
  const float suv = jx.x * jx.y + jy.x * jy.y;
  const float svv = jx.y * jx.y + jy.y * jy.y;
  // Compute EWA ellipse axes: eigenvalues major^2, minor^2 (minor^2 = det^2 / major^2)
  const float mean = 0.5f * (suu + svv);
  const float radius = std::hypot(0.5f * (suu - svv), suv);
  const float major2 = mean + radius;
  const float det = jx.x * jy.y - jy.x * jx.y;
  const float minor2 = major2 > 0.0f ? std::min(det * det / major2, major2) : 0.0f;
  // Major direction: eigenvector of major^2 from the better conditioned formula
  const glm::vec2 e1(major2 - svv, suv);
  const glm::vec2 e2(suv, major2 - suu);
  const glm::vec2 e = glm::dot(e1, e1) >= glm::dot(e2, e2) ? e1 : e2;
  const float len = glm::length(e);
  EwaAxes axes;
  axes.majorDir = len > 0.0f ? e / len : glm::vec2(1.0f, 0.0f);
  axes.major = std::sqrt(major2);
  axes.minor = std::sqrt(minor2);
  return axes;
}

EwaAxes ewaClampEccentricity(const EwaAxes& axes, float maxAniso) {
  const float k = maxAniso >= 1.0f ? maxAniso : 1.0f;
  EwaAxes out = axes;
  if (out.major > k * out.minor) out.minor = out.major / k;
  return out;
}

float ewaLevel(const EwaAxes& axes, int levelCount) {
  assert(levelCount >= 1);
  const float lod = axes.minor > 1.0f ? std::log2(axes.minor) : 0.0f;
  return std::min(lod, float(levelCount - 1));
}

EwaConic ewaLevelConic(const EwaAxes& axes, glm::vec2 levelScale) {
  const glm::vec2 a = axes.majorDir * axes.major * levelScale;
  const glm::vec2 b = glm::vec2(-axes.majorDir.y, axes.majorDir.x) * axes.minor * levelScale;
  const float suu = a.x * a.x + b.x * b.x + 1.0f;
  const float suv = a.x * a.y + b.x * b.y;
  const float svv = a.y * a.y + b.y * b.y + 1.0f;
  EwaConic k;
  k.a = svv;
  k.b = -2.0f * suv;
  k.c = suu;
  k.f = k.a * k.c - 0.25f * k.b * k.b;
  return k;
}

float ewaWeight(float r2) {
  return std::exp(-kEwaAlpha * std::clamp(r2, 0.0f, 1.0f));
}

float ewaEstimateTexels(const EwaConic& conic) {
  return 3.14159265f * std::sqrt(conic.f) + 2.0f * std::sqrt(conic.a) + 2.0f;
}

std::vector<EwaTexel> ewaScan(const EwaConic& conic, glm::vec2 center, int maxTexels) {
  std::vector<EwaTexel> texels;
  float sum = 0.0f;
  scanConic(conic, center, maxTexels, [&](int x, int y, float r2) {
    const float w = ewaWeight(r2);
    texels.push_back({x, y, w});
    sum += w;
  });
  for (EwaTexel& t : texels) t.weight /= sum;
  return texels;
}

glm::vec4 ewaSampleLevel(const ImageF& level, glm::vec2 uv, const EwaConic& conic, WrapMode wrap,
                         int maxTexels, int* texels) {
  assert(level.width > 0 && level.height > 0);
  const glm::vec2 c = uv * glm::vec2(level.width, level.height) - 0.5f;
  glm::vec4 sum(0.0f);
  float wsum = 0.0f;
  const int read = scanConic(conic, c, maxTexels, [&](int x, int y, float r2) {
    const float w = ewaWeight(r2);
    sum += w * level.at(referenceWrap(x, level.width, wrap), referenceWrap(y, level.height, wrap));
    wsum += w;
  });
  if (texels) *texels += read;
  if (wsum > 0.0f) return sum / wsum;
  // Nothing read (a zero budget): the nearest texel
  if (texels) *texels += 1;
  const int nx = int(std::floor(c.x + 0.5f)), ny = int(std::floor(c.y + 0.5f));
  return level.at(referenceWrap(nx, level.width, wrap), referenceWrap(ny, level.height, wrap));
}

glm::vec4 ewaSample(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy,
                    float maxAniso, WrapMode wrap, EwaStats* stats, float radius) {
  assert(!levels.empty());
  uv = referenceReduceUv(uv, wrap);
  // Convert the derivatives to texels of level 0: the image of the circle of `radius` px
  const glm::vec2 base(levels[0].width, levels[0].height);
  glm::vec2 jx = duvDx * (base * radius), jy = duvDy * (base * radius); // as tf_ewa_footprint
  sanitize(jx, jy);

  // Compute EWA ellipse axes, clamp ellipse eccentricity
  const EwaAxes axes = ewaClampEccentricity(ewaAxes(jx, jy), maxAniso);

  // Choose the level from the minor axis
  const int last = int(levels.size()) - 1;
  float lod = ewaLevel(axes, int(levels.size()));

  // Bound the cost: coarser levels while the estimate is above the cap
  auto levelScale = [&](int l) { return glm::vec2(levels[l].width, levels[l].height) / base; };
  int l0 = 0, l1 = 0;
  float f = 0.0f;
  EwaConic conic0, conic1;
  for (int guard = 0; guard < 32; ++guard) {
    l0 = int(std::floor(lod));
    f = lod - float(l0);
    l1 = std::min(l0 + 1, last);
    if (l1 == l0) f = 0.0f;
    conic0 = ewaLevelConic(axes, levelScale(l0));
    conic1 = ewaLevelConic(axes, levelScale(l1));
    const float estimate = ewaEstimateTexels(conic0) + (f > 0.0f ? ewaEstimateTexels(conic1) : 0.0f);
    if (estimate <= float(kEwaMaxTexels) || l0 >= last) break;
    lod = std::min(lod + 1.0f, float(last));
  }

  // EWA on the two neighbouring levels, blended by the fraction
  int texels = 0;
  const int budget1 = f > 0.0f ? std::min(int(ewaEstimateTexels(conic1)), kEwaMaxTexels / 2) : 0;
  glm::vec4 color = ewaSampleLevel(levels[l0], uv, conic0, wrap, std::max(kEwaMaxTexels - budget1, 1), &texels);
  if (f > 0.0f) {
    const glm::vec4 c1 = ewaSampleLevel(levels[l1], uv, conic1, wrap, std::max(kEwaMaxTexels - texels, 1), &texels);
    color = glm::mix(color, c1, f);
  }
  if (stats) {
    stats->texels = texels;
    stats->lod = lod;
  }
  return color;
}

EwaApproxPlan ewaApproxPlan(glm::vec2 base, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy, float maxAniso,
                            float radius) {
  // uv finite and bounded (tf_finite_clamp(uv, 16384))
  for (int k = 0; k < 2; ++k) uv[k] = std::isnan(uv[k]) ? 0.0f : std::clamp(uv[k], -16384.0f, 16384.0f);
  // Convert the derivatives to texels of level 0
  glm::vec2 jx = duvDx * (base * radius), jy = duvDy * (base * radius);
  sanitize(jx, jy);

  // Compute EWA ellipse axes, clamp ellipse eccentricity
  const EwaAxes axes = ewaClampEccentricity(ewaAxes(jx, jy), maxAniso);

  // Number of probes from the clamped eccentricity, capped; their level from major / N
  const float ratio = axes.minor > 0.0f ? axes.major / axes.minor : 1.0f;
  const int n = std::clamp(int(std::ceil(ratio - 1e-3f)), 1, kEwaApproxMaxProbes);
  const float probeRadius = std::max(axes.major / float(n), axes.minor);
  EwaApproxPlan plan;
  plan.lod = probeRadius > 0.0f ? std::log2(probeRadius) : -16.0f;

  // Probes along the major axis with Gaussian weights
  const glm::vec2 axis = axes.majorDir * axes.major / base; // major semi-axis vector in uv
  for (int k = 0; k < n; ++k) {
    const float s = float(2 * k + 1 - n) / float(n);
    const float w = std::exp(-kEwaApproxAlpha * s * s);
    plan.probes.push_back({uv + s * axis, w});
    plan.weightSum += w;
  }
  plan.texels = n * (plan.lod > 0.0f ? 8 : 4);
  return plan;
}

glm::vec4 ewaApproxSample(const std::vector<ImageF>& levels, glm::vec2 uv, glm::vec2 duvDx, glm::vec2 duvDy,
                          float maxAniso, WrapMode wrap, EwaStats* stats, float radius) {
  assert(!levels.empty());
  const EwaApproxPlan plan =
      ewaApproxPlan(glm::vec2(levels[0].width, levels[0].height), uv, duvDx, duvDy, maxAniso, radius);
  glm::vec4 sum(0.0f);
  for (const EwaApproxProbe& p : plan.probes) sum += p.weight * referenceTrilinear(levels, p.uv, plan.lod, wrap);
  if (stats) {
    stats->texels = plan.texels;
    stats->lod = plan.lod;
  }
  return sum / plan.weightSum;
}

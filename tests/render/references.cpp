// references.cpp — the filters that have a CPU reference, for `kind = "reference"` checks: each
// turns the CPU reference of host/core (reference.h, reference_ewa.h) into the colour range (and
// LOD range) the filter may give for one set of inputs. A filter computed in the shader with
// texelFetch gives one value (lo = hi); a filter that reads through a hardware sampler gives the
// range of the sampler's allowed rounding (trilinearColorRange: coordinates within
// 2^-subTexelPrecisionBits texel, the level blend within 2^-mipmapPrecisionBits).
//
// To add a filter: write its CPU reference in host/core (the shader's formula, step by step), add
// an evaluate function and a row to kReferenceFilters below, and a case.toml with
// `kind = "reference"` (docs/testing.md, "Reference checks").
#include "reference_check.h"

#include "core/reference.h"
#include "core/reference_ewa.h"
#include "core/reference_sat.h"
#include "testkit.h"

#include <cmath>

namespace {

constexpr int kExactCoordinates = 64; // "uvwBits" of a shader computing in float: no sampler snap

glm::vec2 levelSize(const ReferenceTexture& t) { return glm::vec2(float(t.levels[0].width), float(t.levels[0].height)); }

// The D the classic filters use (classic.frag): tf_lod_exact plus the bias.
float classicLod(const ReferenceTexture& t, const RenderSettings& s, const ReferenceInput& in) {
  return referenceLod(in.duvDx, in.duvDy, levelSize(t)) + s.lodBias;
}

ReferenceResult withLod(ReferenceResult r, float lod) {
  r.lodLo = r.lodHi = lod;
  r.hasLod = true;
  return r;
}

void include(ReferenceResult& r, glm::vec4 c, bool first) {
  r.lo = first ? c : glm::min(r.lo, c);
  r.hi = first ? c : glm::max(r.hi, c);
}

// Trilinear over the uv box and the LOD interval [lodLo, lodHi], the coordinates also within
// 2^-coordinateBits texel of each level (a sampler's snap; kExactCoordinates for the shader's).
ReferenceResult trilinearRange(const ReferenceTexture& t, const ReferenceInput& in, glm::vec2 uv, double lodLo,
                               double lodHi, int coordinateBits) {
  ReferenceResult r;
  trilinearColorRange(t.levels, glm::dvec2(uv), lodLo, lodHi, t.wrap, coordinateBits, r.lo, r.hi, in.uvError);
  return r;
}

// A hardware trilinear lookup (textureLod) at lambda: its level blend may snap by
// 2^-mipmapPrecisionBits, its coordinates by 2^-subTexelPrecisionBits texel.
ReferenceResult samplerTrilinear(const ReferenceTexture& t, const DeviceLimits& limits, const ReferenceInput& in,
                                 glm::vec2 uv, float lambda) {
  double snap = std::ldexp(1.0, -limits.mipmapBits);
  return trilinearRange(t, in, uv, lambda - snap, lambda + snap, limits.subTexelBits);
}

ReferenceResult nearestRef(const ReferenceTexture& t, const RenderSettings&, const DeviceLimits&, const ReferenceInput& in) {
  // Every texel whose square the uv box touches.
  const ImageF& level = t.levels[0];
  glm::dvec2 lo = (glm::dvec2(in.uv) - in.uvError) * glm::dvec2(level.width, level.height);
  glm::dvec2 hi = (glm::dvec2(in.uv) + in.uvError) * glm::dvec2(level.width, level.height);
  ReferenceResult r;
  bool first = true;
  for (int j = int(std::floor(lo.y)); j <= int(std::floor(hi.y)); ++j)
    for (int i = int(std::floor(lo.x)); i <= int(std::floor(hi.x)); ++i, first = false)
      include(r, level.at(referenceWrap(i, level.width, t.wrap), referenceWrap(j, level.height, t.wrap)), first);
  return r;
}

ReferenceResult bilinearRef(const ReferenceTexture& t, const RenderSettings&, const DeviceLimits&, const ReferenceInput& in) {
  return trilinearRange(t, in, in.uv, 0.0, 0.0, kExactCoordinates);
}

ReferenceResult mipNearestRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits&,
                              const ReferenceInput& in) {
  float d = classicLod(t, s, in);
  double level = referenceMipLevelNearest(d, int(t.levels.size()));
  return withLod(trilinearRange(t, in, in.uv, level, level, kExactCoordinates), d);
}

ReferenceResult trilinearRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits&, const ReferenceInput& in) {
  float d = classicLod(t, s, in);
  return withLod(trilinearRange(t, in, in.uv, d, d, kExactCoordinates), d);
}

ReferenceResult trilinearLodRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits& limits,
                                const ReferenceInput& in) {
  float d = classicLod(t, s, in);
  return withLod(samplerTrilinear(t, limits, in, in.uv, d), d);
}

// aniso.frag applies the bias to the aniso family by scaling the derivatives by 2^bias.
ReferenceResult ripmapRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits&, const ReferenceInput& in) {
  const Ripmap& rip = t.ripmap;
  float scale = std::exp2(s.lodBias);
  glm::vec2 level = referenceRipmapLevel(in.duvDx * scale, in.duvDy * scale, glm::ivec2(rip.sizeX[0], rip.sizeY[0]));
  RipmapBlend blend = referenceRipmapBlend(level, glm::ivec2(rip.levelsX - 1, rip.levelsY - 1));
  glm::dvec2 uv = glm::dvec2(referenceReduceUv(in.uv, t.wrap)); // exact: an integer (or 2) less
  // Each level's bilinear over the uv box (the sum of the ranges contains the range of the sum).
  ReferenceResult r;
  for (int k = 0; k < 4; ++k) {
    const ImageF& image = t.ripmapLevels[size_t(blend.level[k].y * rip.levelsX + blend.level[k].x)];
    glm::vec4 lo, hi;
    bilinearRange(image, uv, in.uvError * glm::dvec2(image.width, image.height), t.wrap, lo, hi);
    r.lo += blend.weight[k] * lo;
    r.hi += blend.weight[k] * hi;
  }
  return withLod(r, std::max(level.x, level.y));
}

ReferenceResult ewaRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits&, const ReferenceInput& in) {
  float scale = std::exp2(s.lodBias);
  ReferenceResult r;
  EwaStats stats;
  for (int m = 0; m < 4; ++m) { // EWA is smooth in uv but for texels crossing the ellipse: the corners
    glm::dvec2 sign((m & 1) ? 1.0 : -1.0, (m & 2) ? 1.0 : -1.0);
    glm::vec2 uv = glm::vec2(glm::dvec2(in.uv) + sign * in.uvError);
    include(r, ewaSample(t.levels, uv, in.duvDx * scale, in.duvDy * scale, s.maxAniso, t.wrap, &stats, s.ewaRadius), m == 0);
  }
  return withLod(r, stats.lod);
}

ReferenceResult ewaApproxRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits& limits,
                             const ReferenceInput& in) {
  float scale = std::exp2(s.lodBias);
  EwaApproxPlan plan = ewaApproxPlan(levelSize(t), in.uv, in.duvDx * scale, in.duvDy * scale, s.maxAniso, s.ewaRadius);
  ReferenceResult r; // the weights are exact: the probes' ranges add up
  for (const EwaApproxProbe& p : plan.probes) {
    ReferenceResult probe = samplerTrilinear(t, limits, in, p.uv, plan.lod);
    r.lo += p.weight / plan.weightSum * probe.lo;
    r.hi += p.weight / plan.weightSum * probe.hi;
  }
  return withLod(r, plan.lod);
}

// sat (classic.frag, texfilter/sat.glsl; bias as a 2^bias derivative scale): one value at the
// given inputs. Over the uv box it moves by at most the box's shift over its width per axis (the
// average of values in [0, 1] over a box w >= 1 texel wide, shifted by d texels, changes by at
// most d / w), so the range is that much wider; the nine-rectangle float sum is within kArithmetic.
ReferenceResult satRef(const ReferenceTexture& t, const RenderSettings& s, const DeviceLimits&, const ReferenceInput& in) {
  float scale = std::exp2(s.lodBias);
  glm::vec4 c = referenceSat(t.sat, in.uv, in.duvDx * scale, in.duvDy * scale, t.wrap);
  glm::dvec2 width = 2.0 * glm::dvec2(satHalfExtent(t.sat, in.duvDx * scale, in.duvDy * scale));
  glm::dvec2 shift = in.uvError * glm::dvec2(t.sat.width, t.sat.height) / width;
  ReferenceResult r;
  r.lo = c - float(shift.x + shift.y);
  r.hi = c + float(shift.x + shift.y);
  return r;
}

const ReferenceFilter kReferenceFilters[] = {
    // filter, texel decode, through a hardware sampler, evaluate
    {"nearest", TexelDecode::Driver, false, nearestRef},
    {"bilinear", TexelDecode::Driver, false, bilinearRef},
    {"mip-nearest", TexelDecode::Driver, false, mipNearestRef},
    {"trilinear", TexelDecode::Driver, false, trilinearRef},
    {"trilinear-lod", TexelDecode::Driver, true, trilinearLodRef},
    {"ripmap", TexelDecode::Shader, false, ripmapRef},
    {"ewa", TexelDecode::Driver, false, ewaRef},
    {"ewa-approx", TexelDecode::Driver, true, ewaApproxRef},
    {"sat", TexelDecode::Host, false, satRef},
};

} // namespace

const ReferenceFilter* findReferenceFilter(const std::string& filter) {
  for (const ReferenceFilter& f : kReferenceFilters)
    if (filter == f.filter) return &f;
  return nullptr;
}

std::string referenceFilterNames() {
  std::string names;
  for (const ReferenceFilter& f : kReferenceFilters) names += (names.empty() ? "" : ", ") + std::string(f.filter);
  return names;
}

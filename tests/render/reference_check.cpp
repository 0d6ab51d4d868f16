// reference_check.cpp — see reference_check.h.
//
// Why a range, and which one. The shader's filter is a formula of its inputs: uv interpolated at
// the pixel centre and the uv derivatives of the pixel's 2x2 quad (Vulkan spec "Derivative
// Operations": fine derivatives are the differences along the pixel's own row and column of the
// quad, coarse ones the top-left pixel's). The CPU computes those exactly (scenePixelFootprints:
// ray casting in double precision, the pixel's own triangle's plane at the quad's pixel centres,
// as its helper invocations interpolate it). The GPU's inputs differ from them by
//   - vertex snapping: positions snap to 2^-subPixelPrecisionBits pixel, which moves what a point
//     interpolates by |d uv| <= 2^-bits (|duv/dx| + |duv/dy|) sum_i |lambda_i| (its screen
//     barycentrics: 1 inside the triangle, more for a helper invocation outside a thin one), and a
//     derivative by 2^-bits times the gradient times sum_i |d lambda_i| along the quad's row or
//     column, plus the second derivatives' part (scene_rays.cpp snapGain);
//   - float rounding of the interpolation: kUvUlps units in the last place of the triangle's
//     largest |uv| on uv, twice that on each derivative (a difference of two interpolated uv);
// so the reference is evaluated at every corner of the derivatives' box (4 components: 16
// corners), each time over the whole uv box (ReferenceFilter::evaluate), and the GPU's colour must
// lie in the union of the results, widened by
//   - the texel decode: the driver's measured sRGB decode error (measureSrgbDecodeError) for
//     textures the driver decodes, srgb.glsl's documented 5.7e-6 for the ripmap's own decode;
//   - the float arithmetic of a normalised weighted sum: kArithmetic;
//   - for filters that read through a hardware sampler, its filtering precision: the reference
//     itself spans the coordinate snap (2^-subTexelPrecisionBits texel) and the level-blend snap
//     (2^-mipmapPrecisionBits), and kSamplerRounding covers the arithmetic of the filter.
// Sampling the corners bounds a function that is monotone or multilinear over the (tiny) box,
// and covers a jump (EWA's ellipse edge, mip-nearest's rounding) that crosses it, since corners
// lie on both sides; bilinear-based references take the uv box's texel-centre lines too. The
// verifier of VK-GL-CTS (tcuTexLookupVerifier) bounds lookups the same way.
// The LOD a filter reports (stats.y) is checked against the reference's LOD range the same way.
#include "reference_check.h"

#include "core/image_io.h"
#include "gpu/filters.h"
#include "testkit.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

constexpr double kUvUlps = 4.0;                 // interpolation rounding, ulps of max |uv|
constexpr double kArithmetic = 1.0 / 32768.0;   // 2^-15: a normalised float sum of <= 512 terms
                                                //   (512 x 2^-24) with margin
constexpr double kShaderSrgbDecode = 6e-6;      // srgb.glsl: at most 5.7e-6 off the curve
constexpr double kSamplerRounding = 1.0 / 128.0; // VK-GL-CTS's colour threshold for 8-bit formats:
                                                 //   computeFixedPointThreshold(8 - 1) = 2^-7
constexpr double kLodRounding = 1.0 / 65536.0;  // log2 (GLSL: 3 ulp) and the D arithmetic

// The inputs the GPU may have used: centre (exact) and half-widths, per component.
struct InputBox {
  glm::dvec2 uv, dx, dy;
  glm::dvec2 duv, ddx, ddy;
};

InputBox inputBox(const TriangleFootprint& f, int x, int y, bool coarse, const DeviceLimits& limits) {
  InputBox b;
  b.uv = f.uv;
  quadDerivatives(f, x, y, coarse, b.dx, b.dy);
  int row = coarse ? 0 : (y & 1), col = coarse ? 0 : (x & 1);
  double ulp = kUvUlps * std::ldexp(std::max(f.uvMagnitude, 1e-30), -23);
  double snap = std::ldexp(1.0, -limits.subPixelBits);
  glm::dvec2 gradient = glm::abs(b.dx) + glm::abs(b.dy); // per uv component: |d/dx| + |d/dy|
  b.duv = snap * gradient * f.gainCentre + ulp;
  b.ddx = 2.0 * ulp + snap * (gradient * f.gainStepX[row] + (glm::abs(f.uvxx) + glm::abs(f.uvxy)) * f.gainQuad);
  b.ddy = 2.0 * ulp + snap * (gradient * f.gainStepY[col] + (glm::abs(f.uvxy) + glm::abs(f.uvyy)) * f.gainQuad);
  return b;
}

void merge(ReferenceResult& total, const ReferenceResult& r, bool first) {
  total.lo = first ? r.lo : glm::min(total.lo, r.lo);
  total.hi = first ? r.hi : glm::max(total.hi, r.hi);
  total.lodLo = first ? r.lodLo : std::min(total.lodLo, r.lodLo);
  total.lodHi = first ? r.lodHi : std::max(total.lodHi, r.lodHi);
  total.hasLod = r.hasLod;
}

// The union of the reference's results over the 16 corners and the centre of the derivatives'
// box, each over the whole uv box, and at the exact inputs (a discontinuous reference such as
// EWA's may jump between the centre and every corner).
ReferenceResult rangeOverBox(const ReferenceFilter& filter, const ReferenceTexture& texture, const RenderSettings& settings,
                             const DeviceLimits& limits, const InputBox& b, ReferenceResult& nominal) {
  ReferenceInput in;
  in.uv = glm::vec2(b.uv);
  in.duvDx = glm::vec2(b.dx);
  in.duvDy = glm::vec2(b.dy);
  nominal = filter.evaluate(texture, settings, limits, in);
  ReferenceResult total = nominal;
  in.uvError = b.duv;
  merge(total, filter.evaluate(texture, settings, limits, in), false);
  for (int m = 0; m < 16; ++m) {
    auto sign = [&](int bit) { return (m >> bit) & 1 ? 1.0 : -1.0; };
    in.duvDx = glm::vec2(b.dx + glm::dvec2(sign(0), sign(1)) * b.ddx);
    in.duvDy = glm::vec2(b.dy + glm::dvec2(sign(2), sign(3)) * b.ddy);
    merge(total, filter.evaluate(texture, settings, limits, in), false);
  }
  return total;
}

// How far the GPU's pixel lies outside one candidate's ranges (<= 0: inside), colour and LOD.
struct Excess {
  double color = 0.0, lod = 0.0;
  double nominal = 0.0, width = 0.0;
};

Excess candidateExcess(const ReferenceFilter& filter, const ReferenceTexture& texture, const RenderSettings& settings,
                       const DeviceLimits& limits, const TriangleFootprint& f, int x, int y, glm::vec4 c, double lod,
                       double fixed) {
  InputBox box = inputBox(f, x, y, settings.derivMode == 1, limits);
  ReferenceResult nominal;
  ReferenceResult range = rangeOverBox(filter, texture, settings, limits, box, nominal);
  Excess e;
  e.color = std::max({range.lo.r - c.r, range.lo.g - c.g, range.lo.b - c.b, c.r - range.hi.r, c.g - range.hi.g,
                      c.b - range.hi.b}) - fixed;
  if (!std::isfinite(c.r + c.g + c.b)) e.color = 1e30;
  e.lod = range.hasLod ? std::max(range.lodLo - lod, lod - range.lodHi) - kLodRounding : -1.0;
  if (!std::isfinite(e.lod)) e.lod = 1e30;
  e.nominal = std::abs(c.r - 0.5f * (nominal.lo.r + nominal.hi.r));
  for (int k = 1; k < 3; ++k) e.nominal = std::max(e.nominal, double(std::abs(c[k] - 0.5f * (nominal.lo[k] + nominal.hi[k]))));
  e.width = std::max({range.hi.r - range.lo.r, range.hi.g - range.lo.g, range.hi.b - range.lo.b});
  return e;
}

double maxChannel(glm::vec4 v) { return std::max({v.r, v.g, v.b}); }

// The fixed widening of the colour range (see the header of this file).
double fixedTolerance(const ReferenceFilter& filter, const ReferenceTexture& texture, const DeviceLimits& limits) {
  double decode = 0.0;
  if (texture.format == TexelFormat::Srgb8 && filter.decode != TexelDecode::Host)
    decode = filter.decode == TexelDecode::Shader ? kShaderSrgbDecode : limits.srgbDecodeError;
  return decode + kArithmetic + (filter.sampler ? kSamplerRounding : 0.0);
}

} // namespace

DeviceLimits deviceLimits(const Device& device, double srgbDecodeError) {
  const VkPhysicalDeviceLimits& l = device.properties.limits;
  DeviceLimits limits;
  limits.subPixelBits = int(l.subPixelPrecisionBits);
  limits.subTexelBits = int(l.subTexelPrecisionBits);
  limits.mipmapBits = int(l.mipmapPrecisionBits);
  limits.srgbDecodeError = srgbDecodeError;
  return limits;
}

bool measureSrgbDecodeError(Device& device, const std::string& workDir, double& maxError, std::string& error) {
  // A 16 x 16 texture of every code (R: code, G: 255 - code, B: 37 code mod 256), seen
  // orthographically so that pixel (x, y)'s centre is texel (x, y)'s centre.
  ImageF codes = makeImage(16, 16, glm::vec4(1.0f));
  for (int i = 0; i < 256; ++i) {
    int c[3] = {i, 255 - i, (37 * i) % 256};
    for (int k = 0; k < 3; ++k) codes.at(i % 16, i / 16)[k] = srgbToLinear(float(c[k]) / 255.0f);
  }
  std::filesystem::create_directories(workDir);
  std::string path = (std::filesystem::path(workDir) / "srgb-codes.png").string();
  if (!writeImage(codes, path, error)) return false;
  Scene scene;
  scene.name = "srgb-codes";
  scene.camera.eye = {0.0f, 0.0f, 1.0f};
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHeight = 2.0f;
  scene.camera.nearPlane = 0.1f;
  scene.camera.farPlane = 10.0f;
  scene.texture.kind = TextureKind::File;
  scene.texture.path = path;
  scene.texture.wrap = WrapMode::Clamp;
  MeshDesc quad;
  quad.kind = MeshKind::Quad;
  quad.extent = {2.0f, 2.0f};
  scene.meshes.push_back(quad);
  TextureData texture;
  if (!buildSceneTexture(texture, scene.texture, error)) return false;
  std::vector<ImageF> uploaded = quantizedLevels(texture);
  Renderer renderer;
  RenderOutput out;
  bool ok = createRenderer(renderer, device, scene, 16, 16, error, false) &&
            renderFilter(renderer, *findFilter("hw-nearest"), RenderSettings{}, out, error);
  destroyRenderer(renderer);
  if (!ok) return false;
  maxError = 0.0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      maxError = std::max(maxError, maxChannel(glm::abs(out.color.at(x, y) - uploaded[0].at(x, y))));
  return true;
}

ReferenceTexture referenceTexture(const TextureData& texture) {
  ReferenceTexture t;
  t.levels = quantizedLevels(texture);
  t.ripmap = buildRipmap(texture.levels[0]);
  for (glm::vec4& p : t.ripmap.atlas.pixels) p = quantizeTexel(p, texture.format);
  for (int j = 0; j < t.ripmap.levelsY; ++j)
    for (int i = 0; i < t.ripmap.levelsX; ++i) t.ripmapLevels.push_back(ripmapLevel(t.ripmap, i, j));
  t.sat = buildSummedArea(t.levels[0]);
  t.format = texture.format;
  t.wrap = texture.wrap;
  return t;
}

ReferenceCheckResult checkAgainstReference(const ReferenceFilter& filter, const ReferenceTexture& texture,
                                           const std::vector<PixelFootprint>& footprints, const RenderSettings& settings,
                                           const DeviceLimits& limits, const RenderOutput& gpu) {
  ReferenceCheckResult res;
  const int w = gpu.color.width, h = gpu.color.height;
  const double fixed = fixedTolerance(filter, texture, limits);
  res.mask = gpu.color;
  double widthSum = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelFootprint& f = footprints[size_t(y) * w + x];
      glm::vec4& m = res.mask.at(x, y);
      m = glm::vec4(glm::vec3(m) * 0.3f, 1.0f);
      if (!f.hit) continue;
      bool outside = false;
      for (const TriangleFootprint& t : f.candidates) outside |= t.quadOutside;
      if (outside) {
        ++res.quadOutside;
        continue;
      }
      res.nearEdge += f.nearEdge;
      ++res.considered;
      glm::vec4 c = gpu.color.at(x, y);
      double lod = gpu.stats.at(x, y).y;
      // Near an edge the pixel may come from either side (or stay undrawn, stats.x < 0, where the
      // background is a side): it passes if it matches one of them.
      if (f.background && gpu.stats.at(x, y).x < 0.0f) continue;
      Excess best{1e30, 1e30, 0.0, 0.0};
      for (const TriangleFootprint& t : f.candidates) {
        Excess e = candidateExcess(filter, texture, settings, limits, t, x, y, c, lod, fixed);
        if (&t == &f.candidates[0]) {
          widthSum += e.width;
          res.maxNominal = std::max(res.maxNominal, e.nominal);
        }
        if (std::max(e.color, e.lod) < std::max(best.color, best.lod)) best = e;
      }
      if (best.color > 0.0) {
        ++res.failing;
        m = glm::vec4(1.0f);
        if (best.color > res.worstExcess) { res.worstExcess = best.color; res.worstX = x; res.worstY = y; }
      }
      if (best.lod > 0.0) {
        ++res.lodFailing;
        m = glm::vec4(1.0f, 1.0f, 0.0f, 1.0f);
        res.worstLodExcess = std::max(res.worstLodExcess, best.lod);
      }
    }
  res.meanWidth = res.considered ? widthSum / double(res.considered) : 0.0;
  return res;
}

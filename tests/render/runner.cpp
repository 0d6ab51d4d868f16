// runner.cpp — texfilter_render_case: runs one image-diff case of tests/render/<case>/.
//
//   texfilter_render_case <case-dir> [--update] [--out DIR]
//
// Reads <case-dir>/case.toml (format: docs/testing.md, case_file.h), renders every filter it names
// in-process on the Vulkan device (lavapipe by default; $TEXFILTER_DEVICE picks another,
// $TEXFILTER_VALIDATION is honoured and any validation message fails the case), on each of its
// scenes, then
//  - counts NaN/Inf pixels (any fails),
//  - runs the known-answer checks ([[check]]: fixed answers, the CPU references of
//    reference_check.h, the CPU truth of truth_check.h) and the manual-vs-twin checks ([[twin]]):
//    these run on any driver,
//  - compares each image with ref/<filter>.exr (idiff-style diffImages, the case's tolerance):
//    only when ref/DRIVER matches the current driver (driverIdentity), otherwise it says so and the
//    case exits 77 (CTest SKIP_RETURN_CODE) after the other checks passed.
// On an image failure it writes <out>/<filter>.actual.exr/.png, .diff.png (4 x |a - b|) and
// .heat.png (error heat map) and prints their paths and the metrics; a failing case also gets
// <out>/index.html (failure_page.h: those images to flip between, the thresholds, every FAIL line).
// --update rewrites ref/<filter>.exr (linear half RGB, zip) and ref/DRIVER, and prints which
// references changed. Exit: 0 pass, 1 fail, 2 bad case file, 77 skipped (driver or no device).
#include "case_file.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "core/reference.h"
#include "core/scene.h"
#include "core/textures.h"
#include "gpu/device.h"
#include "gpu/filters.h"
#include "gpu/render.h"
#include "reference_check.h"
#include "scene_rays.h"
#include "shared.h"
#include "testkit.h"
#include "failure_page.h"
#include "truth_check.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

#ifndef TEXFILTER_SOURCE_DIR
#error TEXFILTER_SOURCE_DIR must name the source tree (scene paths are relative to it)
#endif

namespace {

constexpr int kExitSkip = 77;

// A pixel centre this close (pixels) to an edge to another mapping or the background may be drawn
// from either side. Vertices snap to 2^-subPixelPrecisionBits pixel, which moves an edge by up to
// sqrt(2) times that; the margin takes Vulkan's minimum precision (4 bits) whatever the device
// reports, 2 x 2^-4: lavapipe reports 8 bits but was measured drawing an edge 0.015 px off the
// exact one (tunnel at 96x54, a facet clipped at the near plane). Such pixels are still checked,
// against every side (reference checks), so a wide margin costs little.
constexpr double kEdgeMargin = 0.125;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// RGB with alpha forced to 1: the renders are opaque and the references store RGB only.
ImageF opaque(const ImageF& image) {
  ImageF out = image;
  for (glm::vec4& p : out.pixels) p.a = 1.0f;
  return out;
}

bool writeHalfExr(const ImageF& image, const std::string& path, std::string& error) {
  std::string tmp = path + ".tmp.exr";
  auto out = OIIO::ImageOutput::create(tmp);
  if (!out) { error = path + ": " + OIIO::geterror(); return false; }
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::HALF);
  spec.attribute("compression", "zip");
  std::vector<float> rgb(size_t(image.width) * image.height * 3);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = image.pixels[i][c];
  if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close()) {
    error = path + ": " + out->geterror();
    fs::remove(tmp);
    return false;
  }
  fs::rename(tmp, path);
  return true;
}

struct Runner {
  CaseSpec spec;
  bool caseAffineUv = false; // the case's own `affine` option (spec.settings holds the scene's too)
  fs::path outDir;
  Device device;
  DeviceLimits limits;
  // The scene being run (one at a time; reset by setUpScene):
  std::string sceneName;
  Renderer renderer;
  bool haveRenderer = false;
  Scene scene;
  TextureData texture;         // as the CPU builds it (for the reference checks)
  std::vector<ImageF> uploaded; // the levels as quantized by the upload
  std::vector<PixelGeometry> geometry;
  ReferenceTexture reference;  // for kind = "reference" and "truth"
  SceneRays rays;
  std::vector<PixelFootprint> footprints;
  std::map<std::string, RenderOutput> cache;
  int failures = 0;
  int validationSeen = 0;
  FailedCase failed; // for the failure page

  bool setUpScene(const std::string& relative, std::string& error); // loads, builds, renders nothing
  void tearDownScene();
  bool measureDevice(); // limits and the sRGB decode, for reference and truth checks

  void fail(const char* fmt, const std::string& a, const std::string& b = "") {
    char message[1024];
    std::snprintf(message, sizeof message, fmt, a.c_str(), b.c_str());
    std::printf("FAIL %s\n", message);
    failed.messages.push_back(message);
    ++failures;
  }

  // Renders (cached by filter and settings) and checks validation messages and finiteness.
  const RenderOutput* render(const std::string& name, const RenderSettings& s) {
    char key[256];
    std::snprintf(key, sizeof key, "%s|%d|%g|%g|%d|%d|%d|%d", name.c_str(), s.derivMode, s.lodBias, s.maxAniso, s.spp,
                  s.emulation, int(s.affineUv), s.costOf);
    auto found = cache.find(key);
    if (found != cache.end()) return &found->second;
    RenderOutput out;
    std::string error;
    auto t0 = std::chrono::steady_clock::now();
    if (!renderFilter(renderer, *findFilter(name), s, out, error)) {
      fail("%s: render failed: %s", name, error);
      return nullptr;
    }
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (device.validationMessages > validationSeen) {
      fail("%s: %s validation message(s)", name, std::to_string(device.validationMessages - validationSeen));
      validationSeen = device.validationMessages;
    }
    size_t bad = countNonFinite(out.color);
    if (bad) fail("%s: %s NaN/Inf pixels", name, std::to_string(bad));
    std::printf("  rendered %-40s %7.1f ms\n", key, ms);
    return &(cache[key] = std::move(out));
  }

  void runCheck(const CheckSpec& c) {
    if (c.kind == "reference") return runReferenceCheck(c);
    if (c.kind == "truth") return runTruthCheck(c);
    const RenderOutput* out = render(c.filter, spec.settings);
    if (!out) return;
    size_t bad = 0, considered = 0;
    double worst = 0.0;
    int worstX = -1, worstY = -1;
    const ImageF& color = out->color;
    for (int y = 0; y < color.height; ++y)
      for (int x = 0; x < color.width; ++x) {
        double err = 0.0;
        if (c.kind == "lod") {
          err = std::abs(double(out->stats.at(x, y).y) - c.value);
        } else if (c.kind == "miplevel" || c.kind == "miplevel-blend" || c.kind == "color") {
          glm::vec4 want = c.kind == "color" ? c.color : quantizeTexel(miplevelColor(c.level), texture.format);
          if (c.kind == "miplevel-blend") { // levels floor(value) and floor(value) + 1, lerped by the fraction
            int l0 = int(std::floor(c.value));
            float f = float(c.value - l0);
            want = glm::mix(quantizeTexel(miplevelColor(l0), texture.format),
                            quantizeTexel(miplevelColor(l0 + 1), texture.format), f);
          }
          glm::vec4 d = glm::abs(color.at(x, y) - want);
          err = std::max({d.r, d.g, d.b});
        } else { // reference-*: against the CPU reference at the exact uv of the pixel centre
          const PixelGeometry& g = geometry[size_t(y) * color.width + x];
          if (!g.hit) continue;
          const ImageF& level0 = uploaded[0];
          glm::vec2 uv = glm::vec2(g.uv);
          glm::vec4 want;
          if (c.kind == "reference-nearest") {
            // Only where the texel is unambiguous: at least 0.01 texel from a texel boundary.
            glm::dvec2 st = g.uv * glm::dvec2(level0.width, level0.height);
            glm::dvec2 f = st - glm::floor(st);
            if (std::min({f.x, 1.0 - f.x, f.y, 1.0 - f.y}) < 0.01) continue;
            want = referenceNearest(level0, uv, texture.wrap);
          } else {
            want = referenceBilinear(level0, uv, texture.wrap);
          }
          glm::vec4 d = glm::abs(color.at(x, y) - want);
          err = std::max({d.r, d.g, d.b});
        }
        ++considered;
        if (!(err <= c.eps)) ++bad;
        if (!(err <= worst)) { worst = err; worstX = x; worstY = y; }
      }
    char msg[256];
    std::snprintf(msg, sizeof msg, "%s on %zu pixels: %zu outside eps %g (max error %.3g at %d,%d)", c.kind.c_str(),
                  considered, bad, c.eps, worst, worstX, worstY);
    if (bad || considered == 0) fail("check %s: %s", c.filter, msg);
    else std::printf("ok   check %s: %s\n", c.filter.c_str(), msg);
  }

  // Writes a check's mask image into outDir and prints its path.
  void writeMask(const ImageF& mask, const std::string& name) {
    std::string path = (outDir / (name + ".png")).string(), error;
    if (writeImage(mask, path, error)) std::printf("     wrote %s\n", path.c_str());
    else std::printf("     cannot write %s: %s\n", path.c_str(), error.c_str());
  }

  void runReferenceCheck(const CheckSpec& c) {
    const ReferenceFilter* filter = findReferenceFilter(c.filter);
    const RenderOutput* out = render(c.filter, spec.settings);
    if (!filter || !out) return;
    auto t0 = std::chrono::steady_clock::now();
    ReferenceCheckResult r = checkAgainstReference(*filter, reference, footprints, spec.settings, limits, *out);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    char msg[600];
    std::snprintf(msg, sizeof msg,
                  "%s: %zu pixels (%zu of them near an edge: either side passes; %zu with a quad past the view left "
                  "out): %zu outside the "
                  "allowed range (worst by %.3g at %d,%d), %zu with the LOD outside (worst by %.3g); mean range "
                  "width %.2g, max |GPU - reference at the exact inputs| %.3g; CPU %.0f ms",
                  sceneName.c_str(), r.considered, r.nearEdge, r.quadOutside, r.failing, r.worstExcess, r.worstX,
                  r.worstY, r.lodFailing, r.worstLodExcess, r.meanWidth, r.maxNominal, ms);
    bool ok = r.failing == 0 && r.lodFailing == 0 && r.considered > 0;
    if (ok) {
      std::printf("ok   reference %s: %s\n", c.filter.c_str(), msg);
      return;
    }
    fail("reference %s: %s", c.filter, msg);
    writeMask(r.mask, "reference-" + c.filter + "-" + sceneName);
  }

  void runTruthCheck(const CheckSpec& c) {
    const RenderOutput* out = render(c.filter, spec.settings);
    if (!out) return;
    auto t0 = std::chrono::steady_clock::now();
    TruthCheckResult r = checkTruth(c, rays, footprints, reference, limits, spec.settings.spp, out->color);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    char msg[700];
    std::snprintf(msg, sizeof msg,
                  "%s: CPU truth %dx%d rays; sampling difference (CPU %dx%d vs truth) max %.4f, rms %.5f; "
                  "GPU vs truth: max %.4f (bound %.4f: %zu of %zu compared pixels over), rms %.5f (bound %.5f); "
                  "%zu pixels hold an edge%s; fixed terms %.2g; CPU %.0f ms",
                  sceneName.c_str(), c.truthSpp, c.truthSpp, spec.settings.spp, spec.settings.spp, r.maxSampling,
                  r.rmsSampling, r.maxError, r.maxBound, r.failing, r.compared, r.rmsError, r.rmsBound, r.edgePixels,
                  c.edgesExact ? "" : " (extend-centre allowance, left out of the rms)", r.fixed, ms);
    writeMask(r.truth, "truth-" + sceneName);
    std::string mask = "truth-" + sceneName + "-" + c.filter + "-failing";
    if (c.expectOutside) writeMask(r.mask, mask); // where it is wrong: the point of the check
    if (r.pass != c.expectOutside) {
      std::printf("ok   truth %s%s: %s\n", c.filter.c_str(), c.expectOutside ? " (outside, as expected)" : "", msg);
      return;
    }
    fail("truth %s: %s", c.filter, std::string(c.expectOutside ? "expected outside the bounds, but within: " : "") + msg);
    if (!c.expectOutside) writeMask(r.mask, mask);
  }

  void runTwin(const TwinSpec& t) {
    const RenderOutput* a = render(t.filter, t.settings);
    const RenderOutput* b = render(t.against, t.againstSettings);
    if (!a || !b) return;
    ImageMetrics m = compareImages(a->color, b->color);
    size_t inside = 0;
    double within = t.within >= 0.0 ? t.within : 2.0 / 255.0;
    for (size_t i = 0; i < a->color.pixels.size(); ++i) {
      glm::vec4 d = glm::abs(a->color.pixels[i] - b->color.pixels[i]);
      if (std::max({d.r, d.g, d.b}) <= within) ++inside;
    }
    double fraction = m.pixels ? double(inside) / double(m.pixels) : 0.0;
    bool ok = m.nonFinite == 0;
    std::string why;
    auto need = [&](bool cond, const std::string& what) { if (!cond) { ok = false; why += " [" + what + "]"; } };
    char buf[160];
    if (t.maxAbs >= 0.0) { std::snprintf(buf, sizeof buf, "max %.5f > %.5f", m.max, t.maxAbs); need(m.max <= t.maxAbs, buf); }
    if (t.psnrMin >= 0.0) { std::snprintf(buf, sizeof buf, "psnr %.2f < %.2f", m.psnr, t.psnrMin); need(m.psnr >= t.psnrMin, buf); }
    if (t.withinFraction >= 0.0) {
      std::snprintf(buf, sizeof buf, "%.4f%% within %.5f < %.4f%%", 100 * fraction, within, 100 * t.withinFraction);
      need(fraction >= t.withinFraction, buf);
    }
    char msg[400];
    std::snprintf(msg, sizeof msg, "psnr %.2f dB, rmse %.6f, max %.6f (%.2f/255), p99 %.6f, %.4f%% of pixels within %.5f",
                  m.psnr, m.rmse, m.max, m.max * 255.0, m.p99, 100.0 * fraction, within);
    if (ok) std::printf("%s twin %s: %s\n", t.report ? "report" : "ok  ", t.label.c_str(), msg);
    else fail("twin %s: %s", t.label, std::string(msg) + " -- FAILED:" + why);
  }

  // Image diff against ref/<filter>.exr; writes the failure images into outDir.
  void runImage(const std::string& name, const fs::path& outDir, bool update) {
    const RenderOutput* out = render(name, spec.settings);
    if (!out) return;
    fs::path ref = spec.dir / "ref" / (name + ".exr");
    std::string error;
    ImageF actual = opaque(out->color);
    if (update) {
      ImageF old;
      bool had = fs::exists(ref) && readImage(old, ref.string(), error);
      fs::path tmp = outDir / (name + ".new.exr");
      if (!writeHalfExr(actual, tmp.string(), error)) { fail("%s: %s", name, error); return; }
      ImageF fresh;
      readImage(fresh, tmp.string(), error);
      if (had && old.width == fresh.width && old.height == fresh.height && old.pixels == fresh.pixels) {
        std::printf("unchanged  %s\n", ref.string().c_str());
        fs::remove(tmp);
        return;
      }
      fs::create_directories(ref.parent_path());
      fs::copy_file(tmp, ref, fs::copy_options::overwrite_existing);
      fs::remove(tmp);
      if (had && old.width == fresh.width && old.height == fresh.height) {
        DiffStats d = diffImages(fresh, opaque(old), DiffTolerance{0.0f, 0.0, 1e30f});
        std::printf("CHANGED    %s (%zu pixels differ, max %.5f)\n", ref.string().c_str(), d.failCount, d.maxError);
      } else {
        std::printf("%s %s\n", had ? "CHANGED   " : "NEW       ", ref.string().c_str());
      }
      return;
    }
    ImageF expected;
    if (!fs::exists(ref)) { fail("%s: no reference %s (run tools/update-refs.sh)", name, ref.string()); return; }
    if (!readImage(expected, ref.string(), error)) { fail("%s: %s", name, error); return; }
    expected = opaque(expected);
    auto found = spec.filterTolerance.find(name);
    DiffTolerance tol = found != spec.filterTolerance.end() ? found->second : spec.tolerance;
    DiffStats d = diffImages(actual, expected, tol);
    ImageMetrics m = compareImages(actual, expected);
    char msg[400];
    std::snprintf(msg, sizeof msg,
                  "%zu of %zu pixels (%.4f%%) over %.4f (allowed %.4f%%), max %.6f (hardfail %.4f), rmse %.6f, psnr %.2f dB",
                  d.failCount, d.pixels, d.failPercent, tol.fail, tol.failPercent, d.maxError, tol.hardFail, m.rmse, m.psnr);
    if (d.pass) {
      std::printf("ok   image %s: %s\n", name.c_str(), msg);
      return;
    }
    fail("image %s: %s", name, msg);
    fs::create_directories(outDir);
    std::string base = (outDir / name).string();
    std::vector<std::pair<std::string, ImageF>> files = {{base + ".actual.exr", actual},
                                                         {base + ".actual.png", actual},
                                                         {base + ".ref.png", expected},
                                                         {base + ".diff.png", absDiffImage(actual, expected)},
                                                         {base + ".heat.png", errorHeatMap(actual, expected)}};
    for (auto& [path, image] : files) {
      if (writeImage(image, path, error)) std::printf("     wrote %s\n", path.c_str());
      else std::printf("     cannot write %s: %s\n", path.c_str(), error.c_str());
    }
    failed.images.push_back({name, d, tol, m, name + ".actual.exr", name + ".ref.png", name + ".actual.png", name + ".diff.png",
                             name + ".heat.png"});
  }
};

// The largest sRGB decode error (linear) a driver may have for these checks: half an 8-bit step,
// 1/510. Vulkan leaves the decode's precision to the implementation (lavapipe 22.3: 1.2e-3, at
// codes near 218); the reference and truth checks widen their ranges by the measured error, so a
// broken decode (or a broken hw-nearest, which measures it) must fail here instead of loosening them.
constexpr double kSrgbDecodeCap = 1.0 / 510.0;

bool needsFootprints(const CaseSpec& spec) {
  for (const CheckSpec& c : spec.checks)
    if (c.kind == "reference" || c.kind == "truth") return true;
  return false;
}

// Case-level errors the case file's syntax cannot catch: unknown references, unsupported options.
bool validateChecks(const CaseSpec& spec, std::string& error) {
  std::string file = (spec.dir / "case.toml").string();
  for (const CheckSpec& c : spec.checks) {
    if (c.kind != "reference" && c.kind != "truth") continue;
    if (c.kind == "reference" && !findReferenceFilter(c.filter)) {
      error = file + ":" + std::to_string(c.line) + ": reference: no CPU reference for '" + c.filter +
              "' (filters with one: " + referenceFilterNames() + ")";
      return false;
    }
    if (spec.settings.emulation != 0 || spec.settings.affineUv) {
      error = file + ":" + std::to_string(c.line) + ": " + c.kind +
              ": the CPU references model the exact filters: no emulate_lavapipe, mip_fraction_bits or affine";
      return false;
    }
    // The CPU truth is the box's; a reference check reads no truth (pixel_filter only sets EWA's radius).
    if (c.kind == "truth" && spec.settings.pixelFilter != 0) {
      error = file + ":" + std::to_string(c.line) + ": truth: the CPU truth models the box pixel filter only";
      return false;
    }
  }
  return true;
}

} // namespace

bool Runner::setUpScene(const std::string& relative, std::string& error) {
  fs::path scenePath = fs::path(TEXFILTER_SOURCE_DIR) / relative;
  scene = Scene{};
  if (!loadScene(scene, scenePath.string(), error)) return false;
  sceneName = scenePath.stem().string();
  spec.settings.affineUv = caseAffineUv || scene.affineUv; // per scene: a scene may ask for it
  if (scene.affineUv && needsFootprints(spec)) {
    error = relative + ": [render] affine_uv = true, but the reference and truth checks model perspective-correct uv";
    return false;
  }
  texture = TextureData{};
  if (!buildSceneTexture(texture, scene.texture, error)) return false;
  uploaded = quantizedLevels(texture);
  bool needGeometry = false;
  for (const CheckSpec& c : spec.checks) needGeometry |= c.kind.rfind("reference-", 0) == 0;
  geometry = needGeometry ? scenePixelGeometry(scene, spec.width, spec.height) : std::vector<PixelGeometry>{};
  if (needsFootprints(spec)) {
    reference = referenceTexture(texture);
    rays = buildSceneRays(scene, spec.width, spec.height);
    footprints = scenePixelFootprints(rays, kEdgeMargin);
  }
  cache.clear();
  if (!createRenderer(renderer, device, scene, spec.width, spec.height, error)) return false;
  haveRenderer = true;
  std::printf("scene %s (%s) at %dx%d\n", sceneName.c_str(), relative.c_str(), spec.width, spec.height);
  return true;
}

void Runner::tearDownScene() {
  if (haveRenderer) destroyRenderer(renderer);
  haveRenderer = false;
  cache.clear();
}

bool Runner::measureDevice() {
  if (!needsFootprints(spec)) return true;
  double decode = 0.0;
  std::string error;
  if (!measureSrgbDecodeError(device, outDir.string(), decode, error)) {
    fail("%s: %s", "sRGB decode measurement", error);
    return false;
  }
  if (device.validationMessages > validationSeen) {
    fail("%s: %s validation message(s)", "sRGB decode measurement", std::to_string(device.validationMessages - validationSeen));
    validationSeen = device.validationMessages;
  }
  limits = deviceLimits(device, decode);
  std::printf("limits: subPixelPrecisionBits %d, subTexelPrecisionBits %d, mipmapPrecisionBits %d; sRGB decode of "
              "the 256 codes: max error %.3g (cap %.3g)\n",
              limits.subPixelBits, limits.subTexelBits, limits.mipmapBits, decode, kSrgbDecodeCap);
  if (!(decode <= kSrgbDecodeCap)) {
    fail("%s: the driver's decode is off by %s, more than the cap: reference checks would loosen", "sRGB decode",
         std::to_string(decode));
    return false;
  }
  return true;
}

int main(int argc, char** argv) {
  std::string caseDir, outDir;
  bool update = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--update") update = true;
    else if (a == "--out" && i + 1 < argc) outDir = argv[++i];
    else if (caseDir.empty() && a[0] != '-') caseDir = a;
    else {
      std::fprintf(stderr, "usage: texfilter_render_case <case-dir> [--update] [--out DIR]\n");
      return kExitBadInput;
    }
  }
  if (caseDir.empty()) {
    std::fprintf(stderr, "usage: texfilter_render_case <case-dir> [--update] [--out DIR]\n");
    return kExitBadInput;
  }
  Runner r;
  std::string error;
  if (!loadCase(r.spec, fs::path(caseDir), error) || !validateChecks(r.spec, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return kExitBadInput;
  }
  if (outDir.empty()) outDir = (fs::temp_directory_path() / "texfilter-render" / r.spec.name).string();
  fs::create_directories(outDir);
  r.outDir = outDir;
  r.caseAffineUv = r.spec.settings.affineUv;
  std::error_code ec;
  fs::remove(fs::path(outDir) / "index.html", ec); // an earlier failure's page: not this run's
  std::printf("case %s: %s\n", r.spec.name.c_str(), r.spec.description.c_str());

  DeviceOptions options;
  if (const char* name = std::getenv("TEXFILTER_DEVICE")) options.deviceName = name;
  if (!createDevice(r.device, options, error)) {
    std::printf("SKIP: no usable Vulkan device: %s\n", error.c_str());
    destroyDevice(r.device);
    return kExitSkip;
  }
  std::string driver = deviceDescription(r.device);
  fs::path driverFile = r.spec.dir / "ref" / "DRIVER";
  bool imagesHere = !r.spec.filters.empty();
  bool driverMatches = true;
  if (imagesHere && !update) {
    std::string recorded = fs::exists(driverFile) ? readText(driverFile) : "";
    driverMatches = driverIdentity(recorded) == driverIdentity(driver);
    if (!driverMatches)
      std::printf("NOTICE: references were made with '%s', this driver is '%s': image comparisons skipped "
                  "(probe and twin checks still run; tools/update-refs.sh makes references for this driver)\n",
                  recorded.empty() ? "(no ref/DRIVER)" : recorded.c_str(), driver.c_str());
  }
  std::printf("device: %s\n", driver.c_str());

  if (r.measureDevice())
    for (const std::string& scenePath : r.spec.scenes) {
      if (!r.setUpScene(scenePath, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        r.tearDownScene();
        destroyDevice(r.device);
        return kExitBadInput;
      }
      for (const CheckSpec& c : r.spec.checks) r.runCheck(c);
      for (const TwinSpec& t : r.spec.twins) r.runTwin(t);
      if (driverMatches || update)
        for (const std::string& f : r.spec.filters) r.runImage(f, fs::path(outDir), update);
      r.tearDownScene();
    }
  if (update && imagesHere) {
    fs::create_directories(driverFile.parent_path());
    std::string recorded = fs::exists(driverFile) ? readText(driverFile) : "";
    if (recorded != driver) {
      std::ofstream(driverFile) << driver << "\n";
      std::printf("%s %s: %s\n", recorded.empty() ? "NEW       " : "CHANGED   ", driverFile.string().c_str(), driver.c_str());
    }
  }
  int messages = r.device.validationMessages;
  destroyDevice(r.device);
  if (messages > r.validationSeen) {
    std::printf("FAIL %d validation message(s) at teardown\n", messages - r.validationSeen);
    ++r.failures;
  }
  if (r.failures) {
    r.failed.name = r.spec.name;
    r.failed.description = r.spec.description;
    r.failed.device = driver;
    r.failed.referenceDriver = imagesHere ? (fs::exists(driverFile) ? readText(driverFile) : "(no ref/DRIVER)") : "(no image comparisons)";
    if (writeFailurePage(outDir, r.failed, error)) std::printf("     report: %s\n", (fs::path(outDir) / "index.html").c_str());
    else std::printf("     cannot write the report page: %s\n", error.c_str());
    std::printf("case %s: FAILED (%d failure(s)); outputs in %s\n", r.spec.name.c_str(), r.failures, outDir.c_str());
    return kExitFailure;
  }
  if (!driverMatches) {
    std::printf("case %s: checks passed; image comparisons SKIPPED (driver differs)\n", r.spec.name.c_str());
    return kExitSkip;
  }
  std::printf("case %s: passed\n", r.spec.name.c_str());
  return kExitOk;
}

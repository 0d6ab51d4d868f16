// runner.cpp — texfilter_render_case: runs one image-diff case of tests/render/<case>/.
//
//   texfilter_render_case <case-dir> [--update] [--out DIR]
//
// Reads <case-dir>/case.toml (format: docs/testing.md), renders every filter it names in-process
// on the Vulkan device (lavapipe by default; $TEXFILTER_DEVICE picks another, $TEXFILTER_VALIDATION
// is honoured and any validation message fails the case), then
//  - counts NaN/Inf pixels (any fails),
//  - runs the known-answer checks ([[check]]) and the manual-vs-twin checks ([[twin]]): these run
//    on any driver,
//  - compares each image with ref/<filter>.exr (idiff-style diffImages, the case's tolerance):
//    only when ref/DRIVER matches the current driver (driverIdentity), otherwise it says so and the
//    case exits 77 (CTest SKIP_RETURN_CODE) after the other checks passed.
// On an image failure it writes <out>/<filter>.actual.exr/.png, .diff.png (4 x |a - b|) and
// .heat.png (error heat map) and prints their paths and the metrics; a failing case also gets
// <out>/index.html (failure_page.h: those images to flip between, the thresholds, every FAIL line).
// --update rewrites ref/<filter>.exr (linear half RGB, zip) and ref/DRIVER, and prints which
// references changed. Exit: 0 pass, 1 fail, 2 bad case file, 77 skipped (driver or no device).
#include "gpu/device.h"
#include "gpu/filters.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "core/reference.h"
#include "gpu/render.h"
#include "core/scene.h"
#include "shared.h"
#include "testkit.h"
#include "core/textures.h"
#include "failure_page.h"

#include <OpenImageIO/imageio.h>
#include <toml++/toml.h>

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

struct CheckSpec {
  std::string kind;   // lod | miplevel | miplevel-blend | color | reference-bilinear | reference-nearest
  std::string filter;
  double value = 0.0; // lod; miplevel-blend: the fractional level
  int level = 0;      // miplevel
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  double eps = 1e-4;
};

struct TwinSpec {
  std::string filter, against;
  RenderSettings settings, againstSettings;
  std::string label;          // for messages: "trilinear(coarse) vs hw-trilinear"
  double maxAbs = -1.0;       // largest |a - b| allowed (linear); < 0: not checked
  double psnrMin = -1.0;      // PSNR >= this (dB)
  double within = -1.0;       // with withinFraction: at least that fraction of pixels has a
  double withinFraction = -1.0; //   max-channel error <= within
  bool report = false;        // report = true: no criterion, only printed (and checked finite)
};

struct CaseSpec {
  fs::path dir;
  std::string name, description, scene;
  int width = 128, height = 72;
  std::vector<std::string> filters; // image-diff filters (ref/<filter>.exr)
  RenderSettings settings;
  DiffTolerance tolerance;
  std::map<std::string, DiffTolerance> filterTolerance;
  std::vector<CheckSpec> checks;
  std::vector<TwinSpec> twins;
};

bool caseError(std::string& error, const fs::path& file, const toml::node& node, const std::string& message) {
  error = file.string() + ":" + std::to_string(node.source().begin.line) + ": " + message;
  return false;
}

bool parseSettings(RenderSettings& s, const toml::table& t, const fs::path& file, std::string& error) {
  for (auto&& [key, node] : t) {
    std::string k(key.str());
    if (k == "derivs") {
      std::string v = node.value_or(std::string());
      if (v == "fine") s.derivMode = 0;
      else if (v == "coarse") s.derivMode = 1;
      else return caseError(error, file, node, "derivs: expected \"fine\" or \"coarse\"");
    } else if (k == "lod_bias") s.lodBias = float(node.value_or(0.0));
    else if (k == "max_aniso") s.maxAniso = float(node.value_or(16.0));
    else if (k == "spp") s.spp = int(node.value_or(int64_t(16)));
    else if (k == "emulate_lavapipe") {
      s.emulation &= ~tf::kEmulateLavapipe;
      if (node.value_or(false)) s.emulation |= tf::kEmulateLavapipe;
    } else if (k == "mip_fraction_bits") {
      int bits = int(node.value_or(int64_t(0)));
      if (bits < 0 || bits > 15) return caseError(error, file, node, "mip_fraction_bits: expected 0..15");
      s.emulation = (s.emulation & ~(15 << tf::kEmulateFractionShift)) | (bits << tf::kEmulateFractionShift);
    }
    else if (k == "affine") s.affineUv = node.value_or(false);
    else if (k == "cost_of") {
      const FilterInfo* f = findFilter(node.value_or(std::string()));
      if (!f) return caseError(error, file, node, "cost_of: unknown filter");
      s.costOf = f->shaderId;
    } else return caseError(error, file, node, "unknown option '" + k + "'");
  }
  return true;
}

bool parseTolerance(DiffTolerance& tol, const toml::table& t, const fs::path& file, std::string& error) {
  for (auto&& [key, node] : t) {
    std::string k(key.str());
    if (node.is_table()) continue; // per-filter overrides, read by the caller
    std::optional<double> v = node.value<double>();
    if (!v) return caseError(error, file, node, "tolerance." + k + ": expected a number");
    if (k == "fail") tol.fail = float(*v);
    else if (k == "failpercent") tol.failPercent = *v;
    else if (k == "hardfail") tol.hardFail = float(*v);
    else return caseError(error, file, node, "unknown tolerance key '" + k + "'");
  }
  return true;
}

bool knownFilter(const std::string& name, const fs::path& file, const toml::node& node, std::string& error) {
  if (findFilter(name)) return true;
  return caseError(error, file, node, "unknown filter '" + name + "'");
}

bool loadCase(CaseSpec& c, const fs::path& dir, std::string& error) {
  c.dir = dir;
  c.name = dir.filename().string();
  fs::path file = dir / "case.toml";
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    error = file.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
    return false;
  }
  for (auto&& [key, node] : root) {
    std::string k(key.str());
    if (k == "description") c.description = node.value_or(std::string());
    else if (k == "label") {} // read by render.cmake
    else if (k == "scene") c.scene = node.value_or(std::string());
    else if (k == "width") c.width = int(node.value_or(int64_t(0)));
    else if (k == "height") c.height = int(node.value_or(int64_t(0)));
    else if (k == "filters") {
      const toml::array* a = node.as_array();
      if (!a) return caseError(error, file, node, "filters: expected an array of filter names");
      for (auto&& f : *a) {
        std::string name = f.value_or(std::string());
        if (!knownFilter(name, file, f, error)) return false;
        c.filters.push_back(name);
      }
    } else if (k == "options") {
      if (!node.is_table() || !parseSettings(c.settings, *node.as_table(), file, error))
        return error.empty() ? caseError(error, file, node, "options: expected a table") : false;
    } else if (k == "tolerance") {
      if (!node.is_table()) return caseError(error, file, node, "tolerance: expected a table");
      if (!parseTolerance(c.tolerance, *node.as_table(), file, error)) return false;
    } else if (k == "check" || k == "twin") {
      // read below, after options and tolerance (TOML tables may come in any order)
    } else return caseError(error, file, node, "unknown key '" + k + "'");
  }
  if (c.scene.empty()) return caseError(error, file, root, "scene: missing");
  if (c.width < 1 || c.height < 1 || c.width > 4096 || c.height > 4096)
    return caseError(error, file, root, "width/height: expected 1..4096");
  if (const toml::table* tol = root["tolerance"].as_table())
    for (auto&& [key, node] : *tol)
      if (node.is_table()) {
        if (!knownFilter(std::string(key.str()), file, node, error)) return false;
        DiffTolerance t = c.tolerance;
        if (!parseTolerance(t, *node.as_table(), file, error)) return false;
        c.filterTolerance[std::string(key.str())] = t;
      }
  if (const toml::array* checks = root["check"].as_array())
    for (auto&& n : *checks) {
      const toml::table* t = n.as_table();
      if (!t) return caseError(error, file, n, "[[check]]: expected a table");
      CheckSpec s;
      for (auto&& [key, node] : *t) {
        std::string k(key.str());
        if (k == "kind") s.kind = node.value_or(std::string());
        else if (k == "filter") {
          s.filter = node.value_or(std::string());
          if (!knownFilter(s.filter, file, node, error)) return false;
        } else if (k == "value") s.value = node.value_or(0.0);
        else if (k == "level") s.level = int(node.value_or(int64_t(0)));
        else if (k == "eps") s.eps = node.value_or(1e-4);
        else if (k == "color") {
          const toml::array* a = node.as_array();
          if (!a || a->size() < 3) return caseError(error, file, node, "color: expected [r, g, b]");
          for (int i = 0; i < 3; ++i) s.color[i] = float((*a)[size_t(i)].value_or(0.0));
        } else return caseError(error, file, node, "unknown check key '" + k + "'");
      }
      static const char* kinds[] = {"lod", "miplevel", "miplevel-blend", "color", "reference-bilinear", "reference-nearest"};
      if (std::find(std::begin(kinds), std::end(kinds), s.kind) == std::end(kinds))
        return caseError(error, file, n,
                         "check kind: expected lod, miplevel, miplevel-blend, color, reference-bilinear or reference-nearest");
      if (s.filter.empty()) return caseError(error, file, n, "check: filter missing");
      c.checks.push_back(s);
    }
  if (const toml::array* twins = root["twin"].as_array())
    for (auto&& n : *twins) {
      const toml::table* t = n.as_table();
      if (!t) return caseError(error, file, n, "[[twin]]: expected a table");
      TwinSpec s;
      s.settings = s.againstSettings = c.settings;
      for (auto&& [key, node] : *t) {
        std::string k(key.str());
        if (k == "filter" || k == "against") {
          std::string name = node.value_or(std::string());
          if (!knownFilter(name, file, node, error)) return false;
          (k == "filter" ? s.filter : s.against) = name;
        } else if (k == "options" || k == "against_options") {
          if (!node.is_table()) return caseError(error, file, node, k + ": expected a table");
          if (!parseSettings(k == "options" ? s.settings : s.againstSettings, *node.as_table(), file, error)) return false;
        } else if (k == "max_abs") s.maxAbs = node.value_or(-1.0);
        else if (k == "psnr_min") s.psnrMin = node.value_or(-1.0);
        else if (k == "within") s.within = node.value_or(-1.0);
        else if (k == "within_fraction") s.withinFraction = node.value_or(-1.0);
        else if (k == "report") {
          if (!node.is_boolean()) return caseError(error, file, node, "report: expected true or false");
          s.report = node.value_or(false);
        } else return caseError(error, file, node, "unknown twin key '" + k + "'");
      }
      if (s.filter.empty() || s.against.empty()) return caseError(error, file, n, "twin: filter and against are required");
      bool criterion = s.maxAbs >= 0.0 || s.psnrMin >= 0.0 || s.withinFraction >= 0.0;
      if (!criterion && !s.report)
        return caseError(error, file, n,
                         "twin: no criterion (max_abs, psnr_min or within + within_fraction); "
                         "say report = true for a twin that is only reported");
      if (criterion && s.report)
        return caseError(error, file, n, "twin: report = true and a criterion: a reported twin asserts nothing");
      auto desc = [](const std::string& f, const RenderSettings& r) {
        const FilterInfo* info = findFilter(f);
        return f + (info->manual ? (r.derivMode ? "(coarse)" : "(fine)") : "") + (r.emulation & tf::kEmulateLavapipe ? "(emulate-lavapipe)" : "") +
               ((r.emulation >> tf::kEmulateFractionShift) & 15 ? "(mip-fraction-bits " + std::to_string((r.emulation >> tf::kEmulateFractionShift) & 15) + ")" : "");
      };
      s.label = desc(s.filter, s.settings) + " vs " + desc(s.against, s.againstSettings);
      c.twins.push_back(s);
    }
  return true;
}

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
  Device device;
  Renderer renderer;
  Scene scene;
  TextureData texture;         // as the CPU builds it (for the reference checks)
  std::vector<ImageF> uploaded; // the levels as quantized by the upload
  std::vector<PixelGeometry> geometry;
  std::map<std::string, RenderOutput> cache;
  int failures = 0;
  int validationSeen = 0;
  FailedCase failed; // for the failure page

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

} // namespace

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
  if (!loadCase(r.spec, fs::path(caseDir), error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return kExitBadInput;
  }
  if (outDir.empty()) outDir = (fs::temp_directory_path() / "texfilter-render" / r.spec.name).string();
  fs::create_directories(outDir);
  std::error_code ec;
  fs::remove(fs::path(outDir) / "index.html", ec); // an earlier failure's page: not this run's
  std::printf("case %s: %s\n", r.spec.name.c_str(), r.spec.description.c_str());

  fs::path scenePath = fs::path(TEXFILTER_SOURCE_DIR) / r.spec.scene;
  if (!loadScene(r.scene, scenePath.string(), error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return kExitBadInput;
  }
  r.spec.settings.affineUv = r.spec.settings.affineUv || r.scene.affineUv;
  if (!buildSceneTexture(r.texture, r.scene.texture, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return kExitBadInput;
  }
  r.uploaded = quantizedLevels(r.texture);
  bool needGeometry = false;
  for (const CheckSpec& c : r.spec.checks) needGeometry |= c.kind.rfind("reference-", 0) == 0;
  if (needGeometry) r.geometry = scenePixelGeometry(r.scene, r.spec.width, r.spec.height);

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

  if (!createRenderer(r.renderer, r.device, r.scene, r.spec.width, r.spec.height, error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    destroyDevice(r.device);
    return kExitBadInput;
  }
  for (const CheckSpec& c : r.spec.checks) r.runCheck(c);
  for (const TwinSpec& t : r.spec.twins) r.runTwin(t);
  if (driverMatches || update)
    for (const std::string& f : r.spec.filters) r.runImage(f, fs::path(outDir), update);
  if (update && imagesHere) {
    fs::create_directories(driverFile.parent_path());
    std::string recorded = fs::exists(driverFile) ? readText(driverFile) : "";
    if (recorded != driver) {
      std::ofstream(driverFile) << driver << "\n";
      std::printf("%s %s: %s\n", recorded.empty() ? "NEW       " : "CHANGED   ", driverFile.string().c_str(), driver.c_str());
    }
  }
  destroyRenderer(r.renderer);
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

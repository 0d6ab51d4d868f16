// case_file.cpp — see case_file.h.
#include "case_file.h"

#include "core/pixel_filter.h"
#include "gpu/filters.h"
#include "shared.h"

#include <toml++/toml.h>

#include <algorithm>

namespace fs = std::filesystem;

namespace {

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
    else if (k == "pixel_filter") { // the truth's, and EWA's radius matched to it as the commands do
      std::string v = node.value_or(std::string());
      if (v != "box" && v != "gaussian") return caseError(error, file, node, "pixel_filter: expected \"box\" or \"gaussian\"");
      s.pixelFilter = v == "gaussian" ? tf::kPixelFilterGaussian : tf::kPixelFilterBox;
      s.ewaRadius = ewaRadiusForPixelFilter(s.pixelFilter);
    }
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

bool parseScenes(std::vector<std::string>& scenes, const toml::node& node, const fs::path& file, std::string& error) {
  if (node.is_string()) {
    scenes.push_back(node.value_or(std::string()));
    return true;
  }
  const toml::array* a = node.as_array();
  if (!a || a->empty()) return caseError(error, file, node, "scenes: expected a scene path or an array of them");
  for (auto&& s : *a) {
    if (!s.is_string()) return caseError(error, file, s, "scenes: expected scene paths (strings)");
    scenes.push_back(s.value_or(std::string()));
  }
  return true;
}

bool parseCheck(CheckSpec& s, const toml::node& n, const fs::path& file, std::string& error) {
  const toml::table* t = n.as_table();
  if (!t) return caseError(error, file, n, "[[check]]: expected a table");
  s.line = int(n.source().begin.line);
  for (auto&& [key, node] : *t) {
    std::string k(key.str());
    if (k == "kind") s.kind = node.value_or(std::string());
    else if (k == "filter") {
      s.filter = node.value_or(std::string());
      if (!knownFilter(s.filter, file, node, error)) return false;
    } else if (k == "value") s.value = node.value_or(0.0);
    else if (k == "level") s.level = int(node.value_or(int64_t(0)));
    else if (k == "eps") s.eps = node.value_or(1e-4);
    else if (k == "truth_spp") s.truthSpp = int(node.value_or(int64_t(0)));
    else if (k == "max_factor") s.maxFactor = node.value_or(0.0);
    else if (k == "rms_factor") s.rmsFactor = node.value_or(0.0);
    else if (k == "edges") {
      std::string v = node.value_or(std::string());
      if (v != "exact" && v != "extend-centre")
        return caseError(error, file, node, "edges: expected \"exact\" or \"extend-centre\"");
      s.edgesExact = v == "exact";
    } else if (k == "expect") {
      std::string v = node.value_or(std::string());
      if (v != "within" && v != "outside")
        return caseError(error, file, node, "expect: expected \"within\" or \"outside\"");
      s.expectOutside = v == "outside";
    }
    else if (k == "color") {
      const toml::array* a = node.as_array();
      if (!a || a->size() < 3) return caseError(error, file, node, "color: expected [r, g, b]");
      for (int i = 0; i < 3; ++i) s.color[i] = float((*a)[size_t(i)].value_or(0.0));
    } else return caseError(error, file, node, "unknown check key '" + k + "'");
  }
  static const char* kinds[] = {"lod", "miplevel", "miplevel-blend", "color", "reference-bilinear", "reference-nearest",
                                "reference", "truth"};
  if (std::find(std::begin(kinds), std::end(kinds), s.kind) == std::end(kinds))
    return caseError(error, file, n,
                     "check kind: expected lod, miplevel, miplevel-blend, color, reference-bilinear, "
                     "reference-nearest, reference or truth");
  if (s.filter.empty()) return caseError(error, file, n, "check: filter missing");
  if (s.kind == "truth") {
    if (s.filter != "supersample" && s.filter != "supersample-single")
      return caseError(error, file, n, "truth: the filter is supersample or supersample-single");
    if (s.truthSpp < 2 || s.truthSpp > 256) return caseError(error, file, n, "truth_spp: expected 2..256");
    if (!(s.maxFactor > 0.0) || !(s.rmsFactor > 0.0))
      return caseError(error, file, n, "truth: max_factor and rms_factor (> 0) are required");
  }
  return true;
}

bool parseTwin(TwinSpec& s, const toml::node& n, const RenderSettings& defaults, const fs::path& file,
               std::string& error) {
  const toml::table* t = n.as_table();
  if (!t) return caseError(error, file, n, "[[twin]]: expected a table");
  s.settings = s.againstSettings = defaults;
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
  return true;
}

} // namespace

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
    else if (k == "scene" || k == "scenes") {
      if (!parseScenes(c.scenes, node, file, error)) return false;
    }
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
  if (c.scenes.empty()) return caseError(error, file, root, "scene: missing (scene = \"...\" or scenes = [...])");
  if (root.contains("scene") && root.contains("scenes"))
    return caseError(error, file, root, "scene and scenes: give one of them");
  if (!c.filters.empty() && c.scenes.size() > 1)
    return caseError(error, file, root, "filters: image diffs need a single scene (ref/<filter>.exr)");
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
      CheckSpec s;
      if (!parseCheck(s, n, file, error)) return false;
      c.checks.push_back(s);
    }
  if (const toml::array* twins = root["twin"].as_array())
    for (auto&& n : *twins) {
      TwinSpec s;
      if (!parseTwin(s, n, c.settings, file, error)) return false;
      c.twins.push_back(s);
    }
  return true;
}

// case_file.h — tests/render/<case>/case.toml: what one case renders and checks (format:
// docs/testing.md). Every bad key or value is a "case.toml:line: message" error.
#pragma once

#include "core/metrics.h"
#include "gpu/render.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

struct CheckSpec {
  std::string kind;   // lod | miplevel | miplevel-blend | color | reference-bilinear | reference-nearest
                      // | reference | truth
  std::string filter;
  int line = 0;       // of the [[check]] in case.toml, for messages
  double value = 0.0; // lod; miplevel-blend: the fractional level
  int level = 0;      // miplevel
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
  double eps = 1e-4;
  // truth: the CPU ray-cast truth (tests/render/truth_check.h)
  int truthSpp = 32;            // its rays per pixel: truthSpp x truthSpp
  bool edgesExact = false;      // edges = "exact": the GPU truth must be exact at edges too
  double maxFactor = 0.0;       // per-pixel bound: maxFactor x the largest sampling difference
  double rmsFactor = 0.0;       // aggregate bound: rmsFactor x the RMS sampling difference
  bool expectOutside = false;   // expect = "outside": passes only if the render is outside the bounds
                                // (shows that a model is measurably wrong, e.g. supersample-single at edges)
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
  std::filesystem::path dir;
  std::string name, description;
  std::vector<std::string> scenes; // `scene = "..."` or `scenes = [...]`, relative to the source tree
  int width = 128, height = 72;
  std::vector<std::string> filters; // image-diff filters (ref/<filter>.exr); one scene only
  RenderSettings settings;
  DiffTolerance tolerance;
  std::map<std::string, DiffTolerance> filterTolerance;
  std::vector<CheckSpec> checks;
  std::vector<TwinSpec> twins;
};

/// Reads <dir>/case.toml. False with "file:line: message" in error for any bad key or value.
bool loadCase(CaseSpec& c, const std::filesystem::path& dir, std::string& error);

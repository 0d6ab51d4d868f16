// compare.cpp — `texfilter compare`. Renders everything first, then writes every output into a
// staged folder (core/files.h) published all at once at the end: a failure leaves nothing
// half-written, and no empty DIR.
#include "commands/compare.h"

#include "commands/plots.h"
#include "commands/report_pages.h"
#include "gpu/filters.h"
#include "core/files.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "shared.h"
#include "core/sheet.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

static constexpr int kSheetColumns = 4;    // image, heat map, image, heat map
static constexpr int kSheetTileWidth = 320;

struct FilterResult {
  const FilterInfo* filter = nullptr;
  std::string name;             // the filter's, or "<filter>@<N>" for a stochastic one's mean of N frames
  int accumulated = 0;          // frames averaged (0: one frame)
  RenderOutput output;
  ImageMetrics vsReference;
  bool hasTwin = false;
  ImageMetrics vsTwin;
  double texelsPerPixel = -1.0; // mean over covered pixels; -1 where the filter does not count
};

/// Mean texels read over the pixels the scene covers (the stats target is cleared to x = -1).
static double meanTexels(const ImageF& stats) {
  double sum = 0.0;
  size_t covered = 0;
  for (const glm::vec4& s : stats.pixels)
    if (s.x >= 0.0f) { sum += s.x; covered++; }
  return covered ? sum / double(covered) : 0.0;
}

static json metricsJson(const ImageMetrics& m) {
  // JSON has no infinity: identical images get "psnr": null.
  return {{"rmse", m.rmse}, {"psnr", finiteOrNull(m.psnr)}, {"max", m.max}, {"p99", m.p99}, {"non_finite", m.nonFinite}};
}

static bool renderOne(Renderer& renderer, const FilterInfo& filter, const RenderSettings& base, int frames,
                      RenderOutput& output, std::string& error) {
  RenderSettings settings = base;
  settings.time = renderer.device->timestamps;
  settings.frames = filter.family == FilterFamily::Supersample ? 1 : frames; // the truth is slow: once
  return renderFilter(renderer, filter, settings, output, error);
}

static void progress(const CompareCommand& c, size_t i, size_t n, const char* name, double ms, double wall) {
  if (!c.quiet) std::fprintf(stderr, "compare: [%zu/%zu] %-15s %9.2f ms gpu  (%.1f s)\n", i, n, name, ms, wall);
}

static std::string subtitle(const FilterResult& r) {
  char text[128];
  if (r.filter->debug)
    std::snprintf(text, sizeof text, "%.2f ms", r.output.gpuMs);
  else
    std::snprintf(text, sizeof text, "RMSE %.4f  %.2f ms", r.vsReference.rmse, r.output.gpuMs);
  return text;
}

/// The heat maps' colour scale as a tile: error 0 on the left to kHeatMapScaleMax on the right.
static ImageF heatMapLegend(int width, int height) {
  ImageF zero = makeImage(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  ImageF ramp = zero;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) ramp.at(x, y) = glm::vec4(glm::vec3(kHeatMapScaleMax * float(x) / float(width - 1)), 1.0f);
  return errorHeatMap(ramp, zero);
}

static bool writeOutputs(const std::string& staging, const RenderOutput& reference, const std::vector<FilterResult>& results,
                         std::string& error) {
  std::vector<ImageF> heatMaps(results.size());
  std::vector<SheetTile> tiles;
  ImageF legend = heatMapLegend(reference.color.width, reference.color.height);
  char scale[96];
  std::snprintf(scale, sizeof scale, "|error| 0 (left) .. %.2f (right), linear", kHeatMapScaleMax);
  tiles.push_back({&reference.color, "supersample (truth)", std::to_string(reference.color.width) + "x" +
                                                              std::to_string(reference.color.height)});
  tiles.push_back({&legend, "error heat map scale", scale});
  for (size_t i = 0; i < results.size(); ++i) {
    const FilterResult& r = results[i];
    std::string base = staging + "/" + r.name;
    if (!writeImage(r.output.color, base + ".png", error) || !writeImage(r.output.color, base + ".exr", error)) return false;
    if (r.filter->debug) {
      tiles.push_back({&r.output.color, r.name, subtitle(r)});
      continue;
    }
    heatMaps[i] = errorHeatMap(r.output.color, reference.color);
    if (!writeImage(heatMaps[i], base + ".err.png", error)) return false;
    tiles.push_back({&r.output.color, r.name, subtitle(r)});
    tiles.push_back({&heatMaps[i], r.name + " error", ""});
  }
  if (!writeImage(reference.color, staging + "/supersample.png", error) ||
      !writeImage(reference.color, staging + "/supersample.exr", error))
    return false;
  ImageF sheet = contactSheet(tiles, kSheetColumns, kSheetTileWidth);
  return writeImage(sheet, staging + "/sheet.png", error);
}

/// The texture memory a filter reads: level 0 only, the mip chain, the ripmap's atlas, or the
/// summed-area table.
static size_t textureBytesRead(const FilterInfo& f, const Renderer& renderer) {
  if (f.shaderId == tf::kFilterRipmap) return renderer.ripmapBytes;
  if (f.shaderId == tf::kFilterSat) return renderer.satBytes;
  bool level0 = f.sampler.levelZeroOnly || f.shaderId == tf::kFilterNearest || f.shaderId == tf::kFilterBilinear ||
                f.shaderId == tf::kFilterStfBilinear || f.shaderId == tf::kFilterStfBicubic;
  return level0 ? renderer.level0Bytes : renderer.textureBytes;
}

static json reportJson(const Scene& scene, const Renderer& renderer, const CompareCommand& c,
                       const std::vector<FilterResult>& results, double referenceMs, double wallSeconds) {
  json filters = json::array();
  for (const FilterResult& r : results) {
    json entry = {{"name", r.name}, {"filter", r.filter->name}, {"manual", r.filter->manual}, {"gpu_ms", r.output.gpuMs}};
    if (r.accumulated > 0) entry["accumulated_frames"] = r.accumulated; // gpu_ms: one frame's
    entry["vs_reference"] = r.filter->debug ? json(nullptr) : metricsJson(r.vsReference);
    if (r.hasTwin) {
      entry["vs_twin"] = metricsJson(r.vsTwin);
      entry["vs_twin"]["twin"] = r.filter->twin;
    } else {
      entry["vs_twin"] = nullptr;
    }
    entry["texels_per_pixel"] = r.texelsPerPixel >= 0.0 ? json(r.texelsPerPixel) : json(nullptr);
    entry["texture_bytes"] = r.filter->debug ? json(nullptr) : json(textureBytesRead(*r.filter, renderer));
    filters.push_back(entry);
  }
  const RenderSettings& s = c.common.settings;
  return {{"command", "compare"},
          {"scene", scene.name},
          {"scene_file", scene.path},
          {"width", renderer.width},
          {"height", renderer.height},
          {"device", deviceDescription(*renderer.device)},
          {"reference", "supersample"},
          {"spp", s.spp},
          {"pixel_filter", c.common.pixelFilter},
          {"reference_gpu_ms", referenceMs},
          {"derivs", c.common.derivs},
          {"max_aniso", s.maxAniso},
          {"ewa_radius", s.ewaRadius},
          {"lod_bias", s.lodBias},
          {"affine_uv", s.affineUv},
          {"noise", noiseName(s.noise)},
          {"accumulate", c.accumulate},
          {"memory", {{"level0_bytes", renderer.level0Bytes},
                      {"mip_chain_bytes", renderer.textureBytes},
                      {"ripmap_bytes", renderer.ripmapBytes},
                      {"sat_bytes", renderer.satBytes},
                      {"mip_chain_over_level0", double(renderer.textureBytes) / double(renderer.level0Bytes)},
                      {"ripmap_over_level0", double(renderer.ripmapBytes) / double(renderer.level0Bytes)},
                      {"sat_over_level0", double(renderer.satBytes) / double(renderer.level0Bytes)}}},
          {"render_wall_s", wallSeconds}, // rendering and metrics, before the files are written
          {"filters", filters}};
}

/// Renders the filters (and any twin not in the list, for vs_twin) and fills the metrics.
static bool renderAll(Renderer& renderer, const CompareCommand& c, const std::vector<const FilterInfo*>& filters,
                      const RenderOutput& reference, std::vector<FilterResult>& results, Clock::time_point start,
                      std::string& error) {
  std::map<std::string, const RenderOutput*> rendered;
  std::map<std::string, RenderOutput> extraTwins;
  size_t n = filters.size() + 1;
  results.clear();
  results.reserve(2 * filters.size()); // no reallocation: `rendered` points into it
  for (size_t i = 0; i < filters.size(); ++i) {
    const FilterInfo* f = filters[i];
    bool accumulated = f->family == FilterFamily::Stochastic && c.accumulate > 0;
    for (int pass = 0; pass < (accumulated ? 2 : 1); ++pass) {
      FilterResult& r = results.emplace_back();
      r.filter = f;
      r.name = pass == 0 ? f->name : std::string(f->name) + "@" + std::to_string(c.accumulate);
      r.accumulated = pass == 0 ? 0 : c.accumulate;
      bool ok = pass == 0 ? renderOne(renderer, *f, c.common.settings, c.frames, r.output, error)
                          : renderAccumulated(renderer, *f, c.common.settings, c.accumulate, 0.0, r.output, error);
      if (!ok) return false;
      if (pass == 1) r.output.gpuMs = results[results.size() - 2].output.gpuMs; // one frame's draw
      progress(c, i + 2, n, r.name.c_str(), r.output.gpuMs, secondsSince(start));
      if (f->manual && !f->debug) r.texelsPerPixel = meanTexels(r.output.stats);
      r.output.stats = ImageF{}; // not needed any more: keep memory down
      if (pass == 0) rendered[f->name] = &r.output;
      if (!f->debug) r.vsReference = compareImages(r.output.color, reference.color);
    }
  }
  for (FilterResult& r : results) {
    if (!r.filter->twin[0]) continue;
    if (!rendered.count(r.filter->twin)) {
      RenderOutput& twin = extraTwins[r.filter->twin];
      if (!renderOne(renderer, *findFilter(r.filter->twin), c.common.settings, 1, twin, error)) return false;
      rendered[r.filter->twin] = &twin;
    }
    r.hasTwin = true;
    r.vsTwin = compareImages(r.output.color, rendered[r.filter->twin]->color);
  }
  return true;
}

int runCompare(CompareCommand& c, const std::string& deviceName) {
  Clock::time_point start = Clock::now();
  std::vector<const FilterInfo*> filters;
  std::string error;
  if (!parseFilterList(filters, c.filters, error)) {
    printError("--filters: " + error);
    return kExitBadInput;
  }
  std::erase_if(filters, [](const FilterInfo* f) { return f->family == FilterFamily::Supersample; });
  // Nothing appears in DIR until everything is written; a failure (or an exception) discards it all.
  StagedFolder out;
  RenderSession session;
  int code = openRendererWithOutput(session, out, c.outDir, c.common, deviceName, {}, error);
  if (code != kExitOk) return code;
  Renderer& renderer = session.renderer;

  RenderOutput reference;
  std::vector<FilterResult> results;
  if (!renderOne(renderer, *findFilter("supersample"), c.common.settings, 1, reference, error)) {
    code = kExitBadInput;
  } else if (int bad = checkRenderOutput(reference, session.scene, error); bad != kExitOk) {
    code = bad;
  } else {
    progress(c, 1, filters.size() + 1, "supersample", reference.gpuMs,
             secondsSince(start));
    if (!renderAll(renderer, c, filters, reference, results, start, error)) code = kExitBadInput;
  }
  double wall = secondsSince(start);
  if (code == kExitOk) {
    json report = reportJson(session.scene, renderer, c, results, reference.gpuMs, wall);
    if (!writeOutputs(out.staging, reference, results, error) ||
        !writeReportAndPlots(out.staging, "compare", out.staging, {"pareto.png"}, report, error) ||
        !writeComparePage(out.staging, report, error))
      code = kExitFailure;
  }
  code = finishOutput(out, code, error);
  if (code == kExitOk && !c.quiet)
    std::fprintf(stderr, "compare: wrote %s (%zu filters, %.1f s to render and measure, %.1f s in all)\n",
                 c.outDir.c_str(), results.size(), wall, secondsSince(start));
  return closeRenderer(session, code);
}

// compare.cpp — `texfilter compare`. Renders everything first, then writes every output into a
// staging folder inside DIR (commands/staging.h) and moves the files in at the end: a failure leaves nothing half-written.
#include "commands/compare.h"

#include "gpu/filters.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "shared.h"
#include "core/sheet.h"
#include "commands/staging.h"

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
    std::string base = staging + "/" + r.filter->name;
    if (!writeImage(r.output.color, base + ".png", error) || !writeImage(r.output.color, base + ".exr", error)) return false;
    if (r.filter->debug) {
      tiles.push_back({&r.output.color, r.filter->name, subtitle(r)});
      continue;
    }
    heatMaps[i] = errorHeatMap(r.output.color, reference.color);
    if (!writeImage(heatMaps[i], base + ".err.png", error)) return false;
    tiles.push_back({&r.output.color, r.filter->name, subtitle(r)});
    tiles.push_back({&heatMaps[i], std::string(r.filter->name) + " error", ""});
  }
  if (!writeImage(reference.color, staging + "/supersample.png", error) ||
      !writeImage(reference.color, staging + "/supersample.exr", error))
    return false;
  ImageF sheet = contactSheet(tiles, kSheetColumns, kSheetTileWidth);
  return writeImage(sheet, staging + "/sheet.png", error);
}

static json reportJson(const Scene& scene, const Renderer& renderer, const CompareCommand& c,
                       const std::vector<FilterResult>& results, double referenceMs, double wallSeconds) {
  json filters = json::array();
  for (const FilterResult& r : results) {
    json entry = {{"name", r.filter->name}, {"gpu_ms", r.output.gpuMs}};
    entry["vs_reference"] = r.filter->debug ? json(nullptr) : metricsJson(r.vsReference);
    if (r.hasTwin) {
      entry["vs_twin"] = metricsJson(r.vsTwin);
      entry["vs_twin"]["twin"] = r.filter->twin;
    } else {
      entry["vs_twin"] = nullptr;
    }
    entry["texels_per_pixel"] = r.texelsPerPixel >= 0.0 ? json(r.texelsPerPixel) : json(nullptr);
    filters.push_back(entry);
  }
  const RenderSettings& s = c.common.settings;
  return {{"scene", scene.name},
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
          {"lod_bias", s.lodBias},
          {"affine_uv", s.affineUv},
          {"memory", {{"level0_bytes", renderer.level0Bytes},
                      {"mip_chain_bytes", renderer.textureBytes},
                      {"ripmap_bytes", renderer.ripmapBytes},
                      {"mip_chain_over_level0", double(renderer.textureBytes) / double(renderer.level0Bytes)},
                      {"ripmap_over_level0", double(renderer.ripmapBytes) / double(renderer.level0Bytes)}}},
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
  results.resize(filters.size());
  for (size_t i = 0; i < filters.size(); ++i) {
    FilterResult& r = results[i];
    r.filter = filters[i];
    if (!renderOne(renderer, *r.filter, c.common.settings, c.frames, r.output, error)) return false;
    progress(c, i + 2, n, r.filter->name, r.output.gpuMs, secondsSince(start));
    if (r.filter->manual && !r.filter->debug) r.texelsPerPixel = meanTexels(r.output.stats);
    r.output.stats = ImageF{}; // not needed any more: keep memory down
    rendered[r.filter->name] = &r.output;
    if (!r.filter->debug) r.vsReference = compareImages(r.output.color, reference.color);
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
  Staging staging;
  RendererRequest request;
  request.beforeDevice = [&](DeviceOptions&) { // the output folder once the scene is known good
    if (beginStaging(staging, c.outDir, error)) return int(kExitOk);
    printError(error);
    return int(kExitBadInput);
  };
  RenderSession session;
  int code = openRenderer(session, c.common, deviceName, request);
  if (code != kExitOk) {
    discardStaging(staging);
    return code;
  }
  auto fail = [&](int failure) {
    discardStaging(staging);
    printError(error);
    return failure;
  };
  Renderer& renderer = session.renderer;

  RenderOutput reference;
  std::vector<FilterResult> results;
  if (!renderOne(renderer, *findFilter("supersample"), c.common.settings, 1, reference, error)) {
    code = fail(kExitBadInput);
  } else {
    progress(c, 1, filters.size() + 1, "supersample", reference.gpuMs,
             secondsSince(start));
    if (!renderAll(renderer, c, filters, reference, results, start, error)) code = fail(kExitBadInput);
  }
  if (code == kExitOk) {
    double wall = secondsSince(start);
    json report = reportJson(session.scene, renderer, c, results, reference.gpuMs, wall);
    if (!writeOutputs(staging.folder, reference, results, error) ||
        !writeJsonFile(staging.folder + "/report.json", report, error) || !publishStaging(staging, error))
      code = fail(kExitFailure);
    else if (!c.quiet)
      std::fprintf(stderr, "compare: wrote %s (%zu filters, %.1f s to render and measure, %.1f s in all)\n",
                   c.outDir.c_str(), results.size(), wall,
                   secondsSince(start));
  }
  return closeRenderer(session, code);
}

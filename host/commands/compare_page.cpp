// compare_page.cpp — lays out compare's report page: which columns, header lines and pictures.
#include "commands/compare_page.h"

#include "core/metrics.h"
#include "core/report_page.h"
#include "gpu/filters.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using json = nlohmann::json;

static std::string number(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

static std::vector<ReportColumn> compareColumns() {
  auto column = [](const char* label, const char* path, int decimals) {
    ReportColumn c;
    c.label = label;
    c.path = path;
    c.decimals = decimals;
    return c;
  };
  ReportColumn psnr = column("PSNR", "vs_reference.psnr", 2);
  psnr.nullText = "∞"; // report.json writes the PSNR of identical images as null
  psnr.nullIsInfinity = true;
  ReportColumn twinPsnr = psnr;
  twinPsnr.label = "PSNR vs twin";
  twinPsnr.path = "vs_twin.psnr";
  ReportColumn ratio = column("ratio", "gpu_ms", 2);
  ratio.relativeTo = "hw-trilinear";
  ratio.suffix = "×";
  ReportColumn memory = column("memory", "texture_bytes", 2);
  memory.scale = 1.0 / (1024.0 * 1024.0);
  memory.suffix = " MiB";
  return {column("filter", "name", -1), column("RMSE", "vs_reference.rmse", 4), psnr, column("twin", "vs_twin.twin", -1),
          twinPsnr, column("GPU ms", "gpu_ms", 2), ratio, column("texels/pixel", "texels_per_pixel", 1), memory};
}

static std::vector<std::pair<std::string, std::string>> compareHeader(const json& r) {
  const json& m = r["memory"];
  std::string options = "derivs " + r["derivs"].get<std::string>() + " · max aniso " + number(r["max_aniso"], "%g") +
                        " · LOD bias " + number(r["lod_bias"], "%g") + " · uv " + (r["affine_uv"].get<bool>() ? "affine" : "perspective-correct");
  return {{"scene", r["scene"].get<std::string>() + " (" + r["scene_file"].get<std::string>() + ")"},
          {"size", std::to_string(r["width"].get<int>()) + "×" + std::to_string(r["height"].get<int>())},
          {"device / driver", r["device"].get<std::string>()},
          {"truth", "supersample, " + std::to_string(r["spp"].get<int>()) + "×" + std::to_string(r["spp"].get<int>()) +
                        " samples per pixel, " + r["pixel_filter"].get<std::string>() + " pixel filter"},
          {"options", options},
          {"texture", number(double(m["level0_bytes"]) / (1024.0 * 1024.0), "%.2f MiB") + " level 0 · mip chain " +
                          number(m["mip_chain_over_level0"], "%.2f×") + " · ripmap " + number(m["ripmap_over_level0"], "%.2f×")},
          {"render and measure", number(r["render_wall_s"], "%.1f s")}};
}

/// The viewer's layers of one filter: itself, the truth, its twin (when in dir), its heat map.
static void filterLayers(const fs::path& dir, const json& filter, std::vector<ReportImage>& images) {
  std::string name = filter["name"];
  const FilterInfo* info = findFilter(name);
  images.push_back({name + ".png", name, "filter", "f", info ? info->description : ""});
  images.push_back({"supersample.png", name, "truth", "t", "the truth: supersampled, the reference of every metric"});
  if (filter["vs_twin"].is_object()) {
    std::string twin = filter["vs_twin"]["twin"];
    if (fs::is_regular_file(dir / (twin + ".png")))
      images.push_back({twin + ".png", name, "twin", "w", "its hardware twin, " + twin});
  }
  if (fs::is_regular_file(dir / (name + ".err.png")))
    images.push_back({name + ".err.png", name, "heat map", "h",
                      "|error| against the truth, max over R, G, B, linear: 0 .. " + number(kHeatMapScaleMax, "%.2f") +
                          " through " + kHeatMapColorMap});
}

bool writeComparePage(const std::string& dir, const json& report, std::string& error) {
  ReportPage page;
  page.title = "texfilter compare: " + report["scene"].get<std::string>();
  page.header = compareHeader(report);
  page.data = report;
  page.rowsKey = "filters";
  page.columns = compareColumns();
  for (const json& filter : report["filters"]) filterLayers(dir, filter, page.images);
  addFolderFiles(page, dir, {{"sheet.png", "the contact sheet (sheet.png)"}});
  return writeReportPage((fs::path(dir) / "index.html").string(), page, error);
}

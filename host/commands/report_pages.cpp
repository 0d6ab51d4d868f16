// report_pages.cpp — lays out the report pages of compare and sequence (host/core/report_page.h writes
// them): their columns, header lines and viewer layers; every other picture of the folder is a
// figure through addFolderFiles.
#include "commands/report_pages.h"

#include "core/metrics.h"
#include "core/report_page.h"
#include "gpu/filters.h"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string number(double value, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

ReportColumn column(const char* label, const char* path, int decimals) {
  ReportColumn c;
  c.label = label;
  c.path = path;
  c.decimals = decimals;
  return c;
}

/// GPU time as a ratio to hw-trilinear's at the same path ("–" when hw-trilinear is not a row).
ReportColumn ratioColumn(const char* path) {
  ReportColumn ratio = column("ratio", path, 2);
  ratio.relativeTo = "hw-trilinear";
  ratio.suffix = "×";
  return ratio;
}

std::vector<ReportColumn> compareColumns() {
  ReportColumn psnr = column("PSNR", "vs_reference.psnr", 2);
  psnr.nullText = "∞"; // report.json writes the PSNR of identical images as null
  psnr.nullIsInfinity = true;
  ReportColumn twinPsnr = psnr;
  twinPsnr.label = "PSNR vs twin";
  twinPsnr.path = "vs_twin.psnr";
  ReportColumn memory = column("memory", "texture_bytes", 2);
  memory.scale = 1.0 / (1024.0 * 1024.0);
  memory.suffix = " MiB";
  return {column("filter", "name", -1), column("RMSE", "vs_reference.rmse", 4), psnr, column("twin", "vs_twin.twin", -1),
          twinPsnr, column("GPU ms", "gpu_ms", 2), ratioColumn("gpu_ms"), column("texels/pixel", "texels_per_pixel", 1), memory};
}

/// The lines both commands' headers share: scene, size, device, the truth and the options.
std::vector<std::pair<std::string, std::string>> renderHeader(const json& r) {
  std::string options = "derivs " + r["derivs"].get<std::string>() + " · max aniso " + number(r["max_aniso"], "%g") +
                        " · EWA radius " + number(r["ewa_radius"], "%g px") +
                        " · LOD bias " + number(r["lod_bias"], "%g") + " · uv " + (r["affine_uv"].get<bool>() ? "affine" : "perspective-correct");
  return {{"scene", r["scene"].get<std::string>() + " (" + r["scene_file"].get<std::string>() + ")"},
          {"size", std::to_string(r["width"].get<int>()) + "×" + std::to_string(r["height"].get<int>())},
          {"device / driver", r["device"].get<std::string>()},
          {"truth", "supersample, " + std::to_string(r["spp"].get<int>()) + "×" + std::to_string(r["spp"].get<int>()) +
                        " samples per pixel, " + r["pixel_filter"].get<std::string>() + " pixel filter"},
          {"options", options}};
}

std::vector<std::pair<std::string, std::string>> compareHeader(const json& r) {
  const json& m = r["memory"];
  auto header = renderHeader(r);
  header.push_back({"texture", number(double(m["level0_bytes"]) / (1024.0 * 1024.0), "%.2f MiB") + " level 0 · mip chain " +
                                   number(m["mip_chain_over_level0"], "%.2f×") + " · ripmap " + number(m["ripmap_over_level0"], "%.2f×")});
  header.push_back({"render and measure", number(r["render_wall_s"], "%.1f s")});
  return header;
}

std::string filterDescription(const std::string& name) {
  const FilterInfo* info = findFilter(name);
  return info ? info->description : "";
}

/// compare's layers of one filter: itself, the truth, its twin (when in dir), its heat map.
void compareLayers(const fs::path& dir, const json& filter, std::vector<ReportImage>& images) {
  std::string name = filter["name"];
  images.push_back({name + ".png", name, "filter", "f", filterDescription(name)});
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

std::vector<ReportColumn> sequenceColumns() {
  return {column("filter", "name", -1),
          column("RMSE mean", "summary.rmse_mean", 4),
          column("RMSE worst", "summary.rmse_worst", 4),
          column("worst frame", "summary.rmse_worst_frame", -1),
          column("flicker", "summary.flicker", 5),
          column("change", "summary.change", 5),
          column("GPU ms/frame", "summary.gpu_ms_median", 2),
          ratioColumn("summary.gpu_ms_median"),
          column("non-finite", "summary.non_finite", -1)};
}

std::vector<std::pair<std::string, std::string>> sequenceHeader(const json& r) {
  auto header = renderHeader(r);
  std::string path = r["path"]["kind"].get<std::string>();
  header.push_back({"frames", std::to_string(r["frames"].get<int>()) + " (camera path: " + path + ") · GIFs at " +
                                  std::to_string(r["gif_frames_per_second"].get<int>()) + " frames per second"});
  header.push_back({"render and measure", number(r["render_wall_s"], "%.1f s")});
  return header;
}

/// Why a page has no plots (report.json's "plots", commands/plots.h), as a note.
void addPlotsNote(ReportPage& page, const json& report) {
  if (report["plots"]["status"] != "drawn") page.notes.push_back("no plots: " + report["plots"]["message"].get<std::string>());
}

std::string pathIn(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

} // namespace

bool writeComparePage(const std::string& dir, const json& report, std::string& error) {
  ReportPage page;
  page.title = "texfilter compare: " + report["scene"].get<std::string>();
  page.header = compareHeader(report);
  page.data = report;
  page.rowsKey = "filters";
  page.columns = compareColumns();
  addPlotsNote(page, report);
  for (const json& filter : report["filters"]) compareLayers(dir, filter, page.images);
  addFolderFiles(page, dir, {{"sheet.png", "the contact sheet (sheet.png)"},
                             {"pareto.png", "error against cost: RMSE vs the truth over GPU ms, the Pareto front drawn (pareto.png)"}});
  return writeReportPage(pathIn(dir, "index.html"), page, error);
}

bool writeSequencePage(const std::string& dir, const json& report, std::string& error) {
  ReportPage page;
  page.title = "texfilter sequence: " + report["scene"].get<std::string>();
  page.header = sequenceHeader(report);
  const json& truthChange = report["truth"]["summary"]["change"];
  page.notes = {"flicker: " + report["flicker_definition"].get<std::string>(),
                "change: mean |I_t - I_t-1| of a filter's own frames; the truth's is " +
                    (truthChange.is_number() ? number(truthChange, "%.5f") : std::string("–")),
                // Browsers give each GIF its own clock and no control over it.
                "The GIFs play on their own clocks: after a flip or across the split two of them may show "
                "different frames. strip.png shows the same frames side by side."};
  addPlotsNote(page, report);
  page.data = report;
  page.rowsKey = "filters";
  page.columns = sequenceColumns();
  for (const json& filter : report["filters"]) {
    std::string name = filter["name"];
    page.images.push_back({name + ".gif", name, "filter", "f", filterDescription(name) + ": every frame"});
    page.images.push_back({"supersample.gif", name, "truth", "t", "the truth: supersampled, every frame"});
  }
  addFolderFiles(page, dir, {{"strip.png", "frames spread over the path, a row per filter, the truth first (strip.png)"},
                             {"error.png", "RMSE against the truth per frame (error.png)"},
                             {"flicker.png", "flicker per filter, the truth's own change dashed (flicker.png)"}});
  return writeReportPage(pathIn(dir, "index.html"), page, error);
}

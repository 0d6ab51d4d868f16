// failure_page.cpp — lays out a failing image-diff case's page (failure_page.h).
#include "failure_page.h"

#include "core/report_page.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

using json = nlohmann::json;

namespace {

// Which of the case's thresholds failed, as idiff reads them (diffImages, core/metrics.h).
std::string failedThresholds(const ImageFailure& f) {
  char text[256] = "";
  std::string out;
  if (!(f.diff.failPercent <= f.tolerance.failPercent)) {
    std::snprintf(text, sizeof text, "failpercent: %.4f%% of pixels over %.4f > %.4f%%", f.diff.failPercent, f.tolerance.fail,
                  f.tolerance.failPercent);
    out += text;
  }
  if (!(f.diff.maxError <= f.tolerance.hardFail)) {
    std::snprintf(text, sizeof text, "hardfail: max %.6f > %.4f", f.diff.maxError, f.tolerance.hardFail);
    out += (out.empty() ? "" : "; ") + std::string(text);
  }
  return out;
}

json failureJson(const ImageFailure& f) {
  json psnr = std::isfinite(f.metrics.psnr) ? json(f.metrics.psnr) : json(nullptr);
  return {{"filter", f.filter},
          {"fail_count", f.diff.failCount},
          {"pixels", f.diff.pixels},
          {"fail_percent", f.diff.failPercent},
          {"max_error", f.diff.maxError},
          {"tolerance", {{"fail", f.tolerance.fail}, {"failpercent", f.tolerance.failPercent}, {"hardfail", f.tolerance.hardFail}}},
          {"rmse", f.metrics.rmse},
          {"psnr", psnr},
          {"failed", failedThresholds(f)}};
}

ReportColumn column(const char* label, const char* path, int decimals, const char* suffix = "") {
  ReportColumn c;
  c.label = label;
  c.path = path;
  c.decimals = decimals;
  c.suffix = suffix;
  return c;
}

} // namespace

bool writeFailurePage(const std::string& outDir, const FailedCase& failed, std::string& error) {
  ReportPage page;
  page.title = "texfilter image-diff case " + failed.name + ": FAILED";
  page.header = {{"case", failed.name}, {"description", failed.description}, {"device / driver", failed.device},
                 {"references made with", failed.referenceDriver}};
  page.notes = failed.messages;
  json images = json::array();
  for (const ImageFailure& f : failed.images) {
    images.push_back(failureJson(f));
    page.images.push_back({f.actual, f.filter, "actual", "a", "this run's render"});
    page.images.push_back({f.expected, f.filter, "expected", "e", "the reference, ref/" + f.filter + ".exr"});
    char text[160];
    std::snprintf(text, sizeof text, "%g x |actual - expected|, linear", kAbsDiffScale);
    page.images.push_back({f.diffImage, f.filter, "diff", "d", text});
    std::snprintf(text, sizeof text, "|actual - expected|, max over R, G, B: 0 .. %.2f through %s", kHeatMapScaleMax, kHeatMapColorMap);
    page.images.push_back({f.heatMap, f.filter, "heat map", "h", text});
    for (const std::string* file : {&f.actualExr, &f.actual, &f.expected, &f.diffImage, &f.heatMap}) page.files.push_back(*file);
  }
  page.data = {{"case", failed.name}, {"description", failed.description}, {"device", failed.device},
               {"failures", failed.messages}, {"images", images}};
  page.rowsKey = "images";
  page.rowName = "filter";
  ReportColumn psnr = column("PSNR", "psnr", 2);
  psnr.nullText = "∞";
  psnr.nullIsInfinity = true;
  page.columns = {column("filter", "filter", -1),
                  column("failing pixels", "fail_count", 0),
                  column("of", "pixels", 0),
                  column("fail %", "fail_percent", 4, "%"),
                  column("allowed %", "tolerance.failpercent", 4, "%"),
                  column("fail over", "tolerance.fail", 4),
                  column("max error", "max_error", 6),
                  column("hardfail", "tolerance.hardfail", 4),
                  column("RMSE", "rmse", 6),
                  psnr,
                  column("failed", "failed", -1)};
  return writeReportPage((std::filesystem::path(outDir) / "index.html").string(), page, error);
}

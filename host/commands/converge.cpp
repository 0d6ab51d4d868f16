// converge.cpp — `texfilter converge`. Renders the truth and the filter's twin once, then per noise
// kind accumulates frames 0..N-1 of the stochastic filter (the plain mean) and measures the mean
// against both at N = 1, 2, 4, ... and the last frame. Everything is staged and published all or nothing (core/files.h).
#include "commands/converge.h"

#include "commands/plots.h"
#include "core/files.h"
#include "core/accumulate.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "gpu/filters.h"
#include "shared.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

using json = nlohmann::json;

namespace {

/// 1, 2, 4, ... up to frames, and frames itself.
std::vector<int> checkpoints(int frames) {
  std::vector<int> at;
  for (int n = 1; n <= frames; n *= 2) at.push_back(n);
  if (at.back() != frames) at.push_back(frames);
  return at;
}

json metricsJson(const ImageMetrics& m) {
  return {{"rmse", m.rmse}, {"psnr", finiteOrNull(m.psnr)}, {"max", m.max}, {"non_finite", m.nonFinite}};
}

struct Targets {
  RenderOutput truth, twin;
};

/// One noise kind: the running mean, measured at every checkpoint; its first frame and final mean
/// are written as <noise>-frame0.png and <noise>-mean.png.
bool convergeNoise(Renderer& r, const ConvergeCommand& c, const FilterInfo& filter, int noise, const Targets& targets,
                   const std::string& folder, json& entry, std::string& error) {
  RenderSettings s = c.common.settings;
  s.noise = noise;
  s.frames = 1;
  std::vector<int> at = checkpoints(c.frames);
  Accumulator mean = makeAccumulator(r.width, r.height, 0.0);
  json points = json::array();
  std::string base = folder + "/" + noiseName(noise);
  for (int n = 1, next = 0; n <= c.frames; ++n) {
    s.frame = c.common.settings.frame + n - 1;
    RenderOutput out;
    if (!renderFilter(r, filter, s, out, error)) return false;
    addFrame(mean, out.color);
    if (n == 1 && !writeImage(out.color, base + "-frame0.png", error)) return false;
    if (n != at[size_t(next)]) continue;
    ++next;
    ImageF image = accumulatedImage(mean);
    points.push_back({{"frames", n},
                      {"vs_twin", metricsJson(compareImages(image, targets.twin.color))},
                      {"vs_truth", metricsJson(compareImages(image, targets.truth.color))}});
    if (n == c.frames && !writeImage(image, base + "-mean.png", error)) return false;
  }
  entry = {{"noise", noiseName(noise)}, {"checkpoints", points}};
  return true;
}

json reportJson(const RenderSession& session, const ConvergeCommand& c, const FilterInfo& filter, const Targets& t,
                json noise) {
  const Renderer& r = session.renderer;
  return {{"command", "converge"},
          {"scene", session.scene.name},
          {"scene_file", session.scene.path},
          {"width", r.width},
          {"height", r.height},
          {"device", deviceDescription(*r.device)},
          {"filter", filter.name},
          {"twin", filter.twin},
          {"frames", c.frames},
          {"first_frame", c.common.settings.frame},
          {"reference", "supersample"},
          {"spp", c.common.settings.spp},
          {"twin_vs_truth", metricsJson(compareImages(t.twin.color, t.truth.color))},
          {"noise", noise}};
}

/// report.json, then converge.png drawn from it, then report.json with what became of the plot.
bool writeReportAndPlot(const std::string& folder, json report, std::string& error) {
  return writeReportAndPlots(folder, "converge", folder + "/converge.png", {"converge.png"}, report, error);
}

/// The renders and the files; returns the exit code.
int renderAndWrite(RenderSession& session, const ConvergeCommand& c, const FilterInfo& filter, const StagedFolder& out,
                   std::chrono::steady_clock::time_point start, std::string& error) {
  Renderer& r = session.renderer;
  Targets t;
  RenderSettings once = c.common.settings;
  once.frames = 1;
  if (!renderFilter(r, *findFilter("supersample"), once, t.truth, error) ||
      !renderFilter(r, *findFilter(filter.twin), once, t.twin, error))
    return kExitBadInput;
  std::vector<int> kinds = c.allNoise ? std::vector<int>{tf::kNoiseWhite, tf::kNoiseR2, tf::kNoiseBlue}
                                      : std::vector<int>{c.common.settings.noise};
  json noise = json::array();
  for (int kind : kinds) {
    json entry;
    if (!convergeNoise(r, c, filter, kind, t, out.staging, entry, error)) return kExitFailure;
    const json& last = entry["checkpoints"].back();
    if (!c.quiet)
      std::fprintf(stderr, "converge: %s %s, %d frames: RMSE vs %s %.5f (PSNR %.2f dB), vs truth %.5f  (%.1f s)\n",
                   filter.name, noiseName(kind), c.frames, filter.twin, last["vs_twin"]["rmse"].get<double>(),
                   last["vs_twin"]["psnr"].is_null() ? INFINITY : last["vs_twin"]["psnr"].get<double>(),
                   last["vs_truth"]["rmse"].get<double>(), secondsSince(start));
    noise.push_back(entry);
  }
  if (!writeImage(t.twin.color, out.staging + "/twin.png", error) ||
      !writeImage(t.truth.color, out.staging + "/supersample.png", error) ||
      !writeReportAndPlot(out.staging, reportJson(session, c, filter, t, noise), error))
    return kExitFailure;
  return kExitOk;
}

} // namespace

int runConverge(ConvergeCommand& c, const std::string& deviceName) {
  auto start = std::chrono::steady_clock::now();
  std::string error;
  const FilterInfo* filter = findFilter(c.filter, error);
  if (!filter) {
    printError("--filter: " + error);
    return kExitBadInput;
  }
  if (filter->family != FilterFamily::Stochastic || !filter->twin[0]) {
    printError("--filter " + c.filter + ": converge needs a stochastic filter with a deterministic twin (stf-*)");
    return kExitBadInput;
  }
  StagedFolder out; // nothing appears in DIR until everything is written
  RendererRequest request;
  request.withRipmap = readsRipmap(*findFilter(filter->twin)); // ewa's twin reads it
  request.withSat = false;                                     // no stochastic filter nor twin reads it
  RenderSession session;
  int code = openRendererWithOutput(session, out, c.outDir, c.common, deviceName, request, error);
  if (code != kExitOk) return code;
  code = finishOutput(out, renderAndWrite(session, c, *filter, out, start, error), error);
  if (code == kExitOk && !c.quiet) {
    std::fprintf(stderr, "converge: wrote %s (%.1f s)\n", c.outDir.c_str(), secondsSince(start));
  }
  return closeRenderer(session, code);
}

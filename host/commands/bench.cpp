// bench.cpp — `texfilter bench`. Machines here are shared and noisy, so a filter and its twin are
// measured in interleaved rounds in one run and only their ratio is meant to be read.
#include "commands/bench.h"

#include "gpu/filters.h"
#include "core/metrics.h"

#include <algorithm>
#include <cstdio>
#include <map>

/// Median over rounds of the median draw time over frames.
struct Timer {
  Renderer* renderer;
  RenderSettings settings;
  std::map<std::string, std::vector<double>> samples;

  bool measure(const FilterInfo& filter, const std::string& key, float maxAniso, std::string& error) {
    RenderSettings s = settings;
    s.maxAniso = maxAniso;
    RenderOutput output;
    if (!renderFilter(*renderer, filter, s, output, error)) return false;
    samples[key].push_back(output.gpuMs);
    return true;
  }
  double result(const std::string& key) const { return median(samples.at(key)); }
};

static bool benchPairs(Timer& timer, const std::vector<const FilterInfo*>& filters, int rounds, std::string& error) {
  // Each filter, then each distinct twin, once per round (twins are shared: hw-trilinear by five).
  std::vector<const FilterInfo*> order = filters;
  for (const FilterInfo* f : filters)
    if (f->twin[0] && std::find(order.begin(), order.end(), findFilter(f->twin)) == order.end())
      order.push_back(findFilter(f->twin));
  for (int round = 0; round < rounds; ++round)
    for (const FilterInfo* f : order)
      if (!timer.measure(*f, f->name, timer.settings.maxAniso, error)) return false;
  std::printf("| filter | ms | twin | twin ms | ratio |\n|---|---:|---|---:|---:|\n");
  for (const FilterInfo* f : filters) {
    double ms = timer.result(f->name);
    if (f->twin[0]) {
      double twin = timer.result(f->twin);
      std::printf("| %s | %.2f | %s | %.2f | %.2fx |\n", f->name, ms, f->twin, twin, ms / twin);
    } else {
      std::printf("| %s | %.2f | – | – | – |\n", f->name, ms);
    }
  }
  return true;
}

// Cost against max_aniso: ewa and ewa-approx with the clamp at 1..16, and the hardware sampler at
// the same maxAnisotropy (1 = plain hw-trilinear); ewa-approx relative to that max_aniso 1 row.
static bool benchAnisoSweep(Timer& timer, int rounds, std::string& error) {
  const int ratios[] = {1, 2, 4, 8, 16};
  for (int round = 0; round < rounds; ++round) {
    for (int a : ratios) {
      std::string hw = a == 1 ? "hw-trilinear" : "hw-aniso" + std::to_string(a);
      std::string suffix = "@" + std::to_string(a);
      if (!timer.measure(*findFilter(hw), hw + suffix, float(a), error) ||
          !timer.measure(*findFilter("ewa"), "ewa" + suffix, float(a), error) ||
          !timer.measure(*findFilter("ewa-approx"), "ewa-approx" + suffix, float(a), error))
        return false;
    }
  }
  double base = timer.result("hw-trilinear@1"); // max_aniso 1 is plain hw-trilinear
  std::printf("\n| max_aniso | hw-aniso ms | ewa ms | ewa-approx ms | ewa / hw-aniso | ewa-approx / hw-trilinear |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (int a : ratios) {
    std::string suffix = "@" + std::to_string(a);
    std::string hw = (a == 1 ? "hw-trilinear" : "hw-aniso" + std::to_string(a)) + suffix;
    double h = timer.result(hw), e = timer.result("ewa" + suffix), q = timer.result("ewa-approx" + suffix);
    std::printf("| %d | %.2f | %.2f | %.2f | %.2fx | %.2fx |\n", a, h, e, q, e / h, q / base);
  }
  return true;
}

int runBench(BenchCommand& c, const std::string& deviceName) {
  std::vector<const FilterInfo*> filters;
  std::string error;
  if (!parseFilterList(filters, c.filters, error)) {
    printError("--filters: " + error);
    return kExitBadInput;
  }
  RenderSession session;
  RendererRequest request;
  request.timestampsNeededBy = "bench";
  int code = openRenderer(session, c.common, deviceName, request);
  if (code != kExitOk) return code;
  const Scene& scene = session.scene;
  Timer timer{&session.renderer, c.common.settings, {}};
  timer.settings.time = true;
  timer.settings.frames = c.frames;
  std::printf("bench: %s %dx%d on %s, derivs %s, median of %d frames, median of %d interleaved rounds\n\n",
              scene.name.c_str(), scene.width, scene.height, deviceDescription(session.device).c_str(),
              c.common.derivs.c_str(), c.frames, c.rounds);
  if (!benchPairs(timer, filters, c.rounds, error) || (c.anisoSweep && !benchAnisoSweep(timer, c.rounds, error))) {
    printError(error);
    code = kExitBadInput;
  }
  return closeRenderer(session, code);
}

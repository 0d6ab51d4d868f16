// main.cpp — the command line (docs/cli.md): filters, info, render, compare, sequence, bench, view.
// Exit codes: 0 ok, 1 failure during work, 2 bad input, 77 no usable Vulkan device.
#include "commands/bench.h"
#include "commands/cli.h"
#include "commands/compare.h"
#include "commands/converge.h"
#include "commands/sequence.h"
#include "gpu/filters.h"
#include "core/image_io.h"
#include "shared.h"
#include "commands/viewer.h"

#include "core/files.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>

// CLI::Range lets NaN through (no comparison with NaN is true): every float option uses this.
static CLI::Validator finiteRange(float lo, float hi) {
  std::string range = "[" + CLI::detail::to_string(lo) + ", " + CLI::detail::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        char* end = nullptr;
        float value = std::strtof(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value) || value < lo || value > hi)
          return text + ": expected a finite number in " + range;
        return std::string();
      },
      "FLOAT in " + range);
}

static void addCommonOptions(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("--scene", o.scenePath, "scene file (TOML)")->required();
  cmd->add_option("--width", o.width, "image width (default: the scene's)")->check(CLI::Range(1, 16384));
  cmd->add_option("--height", o.height, "image height (default: the scene's)")->check(CLI::Range(1, 16384));
  cmd->add_option("--spp", o.settings.spp, "supersample: N x N samples per pixel (default 16)")->check(CLI::Range(1, 64));
  cmd->add_option("--pixel-filter", o.pixelFilter, "supersample's pixel filter: box (default) or gaussian (radius 1.5, sigma 0.5)")
      ->check(CLI::IsMember({"box", "gaussian"}));
  cmd->add_option("--max-aniso", o.settings.maxAniso, "ewa / ewa-approx eccentricity clamp (default 16)")
      ->check(finiteRange(1.0f, 64.0f));
  cmd->add_option("--ewa-radius", o.ewaRadius,
                  "ewa / ewa-approx / stf-ewa footprint radius in px (default: matched to --pixel-filter, box 0.70, gaussian 1.13)")
      ->check(finiteRange(0.05f, 8.0f));
  cmd->add_option("--lod-bias", o.settings.lodBias, "LOD bias added to D (sampler mipLodBias for hw-*)")
      ->check(finiteRange(-16.0f, 16.0f));
  cmd->add_option("--derivs", o.derivs, "manual filters' derivatives: fine (dFdxFine) or coarse (2x2 quad, as lavapipe)")
      ->check(CLI::IsMember({"fine", "coarse"}));
  cmd->add_flag("--affine", o.affine, "interpolate uv affinely in screen space (shows the perspective error)");
  cmd->add_flag("--emulate-lavapipe", o.emulateLavapipe,
                "emulate lavapipe's sampler: its piecewise-linear log2 for D; ewa: its EWA (one level, nearest texels, no clamp)");
  cmd->add_option("--mip-fraction-bits", o.mipFractionBits, "trilinear: truncate the blend fraction to N bits (0 = exact)")
      ->check(CLI::Range(0, 15));
  cmd->add_option("--frame", o.settings.frame, "stochastic filters: the frame index of their noise (default 0)")
      ->check(CLI::Range(0, 1 << 30));
  cmd->add_option("--noise", o.noise, "stochastic filters' noise: white (hash), r2 (R_d sequence over frames) or blue (default)")
      ->check(CLI::IsMember({"white", "r2", "blue"}));
}

static int runFilters() {
  for (const FilterInfo& f : allFilters())
    std::printf("%-15s %s%s%s\n", f.name, f.description, f.twin[0] ? "  [twin: " : "", f.twin[0] ? (std::string(f.twin) + "]").c_str() : "");
  return kExitOk;
}

static int runInfo(const std::string& deviceName) {
  Device device;
  DeviceOptions options;
  options.deviceName = deviceName;
  if (!openDevice(device, options)) return kExitNoDevice;
  printDeviceInfo(device);
  return closeDevice(device, kExitOk);
}

struct RenderCommand {
  CommonOptions common;
  std::string filter;
  std::string out;
  std::string costOf;
  int accumulate = 0;     // --accumulate N: the mean of N frames (0: one frame)
  double ema = 0.0;       // --ema A: their exponential moving average instead (0: off)
};

/// The options of render that need no scene: the filter, the output name, --cost-of.
static bool checkRenderOptions(RenderCommand& cmd, const FilterInfo*& filter) {
  std::string error;
  filter = findFilter(cmd.filter, error);
  if (!filter) {
    printError("--filter: " + error);
    return false;
  }
  if (!hasImageExtension(cmd.out)) {
    printError("--out " + cmd.out + ": the name must end in .png (sRGB 8-bit) or .exr (linear half)");
    return false;
  }
  if (!checkOutputFile(cmd.out, error)) { // before any work: a missing or read-only folder is bad input
    printError("--out " + error);
    return false;
  }
  if (!cmd.costOf.empty()) {
    const FilterInfo* of = findFilter(cmd.costOf);
    bool known = of && (of->shaderId == tf::kFilterTrilinear || of->family == FilterFamily::Aniso ||
                        of->family == FilterFamily::Stochastic);
    if (!known || of->debug) {
      printError("--cost-of " + cmd.costOf + ": expected trilinear, ripmap, ewa, ewa-approx or a stochastic filter (stf-*)");
      return false;
    }
    cmd.common.settings.costOf = of->shaderId;
  }
  if (cmd.ema > 0.0 && cmd.accumulate == 0) {
    printError("--ema " + std::to_string(cmd.ema) + ": needs --accumulate N (the frames fed to the average)");
    return false;
  }
  if (cmd.accumulate > 0 && cmd.common.settings.time) {
    printError("--accumulate and --time: time single frames (--frames), not an accumulation");
    return false;
  }
  return true;
}

static int runRender(RenderCommand& cmd, const std::string& deviceName) {
  const FilterInfo* filter = nullptr;
  if (!checkRenderOptions(cmd, filter)) return kExitBadInput;
  RenderSession session;
  RendererRequest request;
  request.withRipmap = readsRipmap(*filter); // the atlas and the table are each 4x the texture: only when used
  request.withSat = readsSat(*filter);
  int code = openRenderer(session, cmd.common, deviceName, request);
  if (code != kExitOk) return code;
  RenderOutput output;
  std::string error;
  const Scene& scene = session.scene;
  bool rendered = cmd.accumulate > 0
                      ? renderAccumulated(session.renderer, *filter, cmd.common.settings, cmd.accumulate, cmd.ema, output, error)
                      : renderFilter(session.renderer, *filter, cmd.common.settings, output, error);
  if (!rendered) {
    printError(error);
    code = kExitBadInput;
  } else if ((code = checkRenderOutput(output, scene, error)) != kExitOk) {
    printError(error);
  } else if (!writeImage(output.color, cmd.out, error)) { // a full disk: a failure during work
    printError(error);
    code = kExitFailure;
  } else if (cmd.common.settings.time) {
    std::printf("%s %s %dx%d: %.3f ms (median of %d frames)\n", scene.name.c_str(), filter->name, scene.width,
                scene.height, output.gpuMs, cmd.common.settings.frames);
  }
  return closeRenderer(session, code);
}

/// On a parse error: when the command line names no command, or one that does not exist, says so
/// with the list of commands and returns true (CLI11 only says "A subcommand is required"); for a
/// known command returns false, and CLI11's own message is the right one.
static bool reportUnknownCommand(const CLI::App& app, int argc, char** argv) {
  std::string names;
  bool known = false;
  std::string first; // the first argument that is not an option (or --device's value)
  for (int i = 1; i < argc && first.empty(); ++i) {
    std::string arg = argv[i];
    if (arg == "--device") ++i;
    else if (!arg.empty() && arg[0] != '-') first = arg;
  }
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || sub->get_name() == first;
  }
  if (known) return false;
  if (first.empty())
    printError("a command is required (commands: " + names + "; texfilter --help)");
  else
    printError("unknown command '" + first + "' (commands: " + names + "; texfilter --help)");
  return true;
}

static int runCommands(int argc, char** argv) {
  CLI::App app{"texfilter: texture filtering by hand, compared with the hardware sampler and the truth"};
  app.require_subcommand(1);
  app.fallthrough(); // --device may also follow the subcommand
  std::string deviceName;
  app.add_option("--device", deviceName, "pick the Vulkan device whose name contains this (default: lavapipe/CPU)");

  app.add_subcommand("filters", "list filter names with one-line descriptions");
  app.add_subcommand("info", "the Vulkan device used and its sampler limits");

  RenderCommand render;
  CLI::App* renderCmd = app.add_subcommand("render", "render a scene with one filter");
  addCommonOptions(renderCmd, render.common);
  renderCmd->add_option("--filter", render.filter, "filter name (see `texfilter filters`)")->required();
  renderCmd->add_option("--out", render.out, "output image: .png (sRGB 8-bit) or .exr (linear half)")->required();
  renderCmd->add_option("--cost-of", render.costOf, "debug-cost: whose cost (trilinear, ripmap, ewa, ewa-approx, stf-*)");
  renderCmd->add_option("--accumulate", render.accumulate, "average N frames (frame indices --frame .. --frame + N - 1; plain mean)")
      ->check(CLI::Range(1, 65536));
  renderCmd->add_option("--ema", render.ema, "with --accumulate: exponential moving average, newest frame's weight A")
      ->check(finiteRange(1e-6f, 1.0f));
  renderCmd->add_flag("--time", render.common.settings.time, "measure the draw with timestamp queries and print it");
  renderCmd->add_option("--frames", render.common.settings.frames, "frames drawn (median time; default 1, 7 with --time)")
      ->check(CLI::Range(1, 32));

  CompareCommand compare;
  CLI::App* compareCmd = app.add_subcommand("compare", "render filters and the reference; metrics, heat maps, sheet, report");
  addCommonOptions(compareCmd, compare.common);
  compareCmd->add_option("--out", compare.outDir, "output folder")->required();
  compareCmd->add_option("--filters", compare.filters, "comma-separated filter names, or all (default)");
  compareCmd->add_option("--frames", compare.frames, "timed frames per filter (median; default 5)")->check(CLI::Range(1, 32));
  compareCmd->add_option("--accumulate", compare.accumulate,
                         "stochastic filters: also the mean of N frames as <filter>@N (default 64, 0: none)")
      ->check(CLI::Range(0, 65536));
  compareCmd->add_flag("--quiet", compare.quiet, "no progress lines");

  SequenceCommand sequence;
  CLI::App* sequenceCmd = app.add_subcommand("sequence", "render every frame of the scene's camera path with filters and the truth: "
                                                         "per-frame error, flicker, GIFs, strip, plots, report");
  addCommonOptions(sequenceCmd, sequence.common);
  sequenceCmd->add_option("--out", sequence.outDir, "output folder")->required();
  sequenceCmd->add_option("--filters", sequence.filters,
                          "comma-separated filter names, or all (default hw-nearest,hw-trilinear,hw-aniso16,trilinear,ewa)");
  sequenceCmd->add_option("--frames", sequence.frames, "frames along the path (default: the scene's [path] frames)")
      ->check(CLI::Range(2, 100000));
  sequenceCmd->add_flag("--keep-frames", sequence.keepFrames, "also write DIR/<filter>/NNNN.exr (linear) for every frame");
  sequenceCmd->add_flag("--quiet", sequence.quiet, "no progress lines");

  ConvergeCommand converge;
  CLI::App* convergeCmd = app.add_subcommand("converge", "a stochastic filter's mean over frames against its twin and the truth, "
                                                         "per noise kind: report.json, converge.png");
  addCommonOptions(convergeCmd, converge.common);
  convergeCmd->add_option("--filter", converge.filter, "a stochastic filter (stf-*)")->required();
  convergeCmd->add_option("--out", converge.outDir, "output folder")->required();
  convergeCmd->add_option("--frames", converge.frames, "frames accumulated (default 256; checkpoints 1, 2, 4, ...)")
      ->check(CLI::Range(1, 65536));
  convergeCmd->add_flag("--quiet", converge.quiet, "no progress lines");

  BenchCommand bench;
  CLI::App* benchCmd = app.add_subcommand("bench", "draw times of filters against their hardware twins, same run");
  addCommonOptions(benchCmd, bench.common);
  benchCmd->add_option("--filters", bench.filters, "comma-separated filter names (default: the manual filters)");
  benchCmd->add_option("--frames", bench.frames, "timed frames per filter (median; default 9)")->check(CLI::Range(5, 32));
  benchCmd->add_option("--rounds", bench.rounds, "interleaved rounds (median; default 3)")->check(CLI::Range(1, 15));
  benchCmd->add_flag("--aniso-sweep", bench.anisoSweep, "also print cost against max_aniso 1, 2, 4, 8, 16");

  ViewCommand view;
  CLI::App* viewCmd = app.add_subcommand("view", "interactive viewer (GLFW window)");
  addCommonOptions(viewCmd, view.common);
  viewCmd->add_option("--filter", view.filter, "first filter (default trilinear)");
  viewCmd->add_option("--split", view.split, "second filter shown right of the divider");
  viewCmd->add_option("--frames", view.frames, "run this many frames, then exit");
  viewCmd->add_option("--screenshot", view.screenshot, "save the last frame (.png)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (!reportUnknownCommand(app, argc, argv)) printError(std::string(e.what()) + " (run with --help for more information)");
    return kExitBadInput;
  }

  if (app.got_subcommand("filters")) return runFilters();
  if (app.got_subcommand("info")) return runInfo(deviceName);
  if (*renderCmd) {
    if (render.common.settings.time && renderCmd->count("--frames") == 0) render.common.settings.frames = 7;
    return runRender(render, deviceName);
  }
  if (*compareCmd) return runCompare(compare, deviceName);
  if (*sequenceCmd) return runSequence(sequence, deviceName);
  if (*convergeCmd) {
    converge.allNoise = convergeCmd->count("--noise") == 0; // no --noise: every kind
    return runConverge(converge, deviceName);
  }
  if (*benchCmd) return runBench(bench, deviceName);
  if (*viewCmd) return runView(view, deviceName);
  return kExitBadInput;
}

int runCommandLine(int argc, char** argv) {
  return runGuarded([&] { return runCommands(argc, argv); });
}

// The fuzz test (tests/fuzz) runs the command line in forked children of one process, without
// paying the ~0.3 s of loading texfilter's libraries per run: it builds this file without main().
#ifndef TEXFILTER_NO_MAIN
int main(int argc, char** argv) { return runCommandLine(argc, argv); }
#endif

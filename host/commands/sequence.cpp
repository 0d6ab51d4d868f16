// sequence.cpp — `texfilter sequence`. Renders frame by frame: at each frame of the path the
// camera moves (renderer.viewProj), the truth is rendered, then every filter; each filter's RMSE
// against that truth and its flicker term are taken at once and the frame goes into its GIF, so
// memory holds one frame per filter (plus the few the strip shows), whatever the frame count.
// Everything is written into a staging folder and published at the end, all or nothing (core/files.h).
#include "commands/sequence.h"
#include "core/files.h"

#include "commands/plots.h"
#include "commands/report_pages.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "core/sheet.h"
#include "gpu/filters.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

using json = nlohmann::json;

namespace {

constexpr int kGifFramesPerSecond = 10; // GIF delays are in 1/100 s: 10 fps is exact
constexpr int kStripFrames = 4;         // columns of strip.png: frames evenly spread over the path
constexpr int kStripTileWidth = 240;
constexpr int kProgressLines = 8;       // frame progress lines per run
constexpr const char* kFlickerDefinition =
    "mean over frames t >= 1 and pixels of |(I_t - I_t-1) - (R_t - R_t-1)| on linear Rec. 709 luminance "
    "(0.2126 R + 0.7152 G + 0.0722 B), I the filter's frames, R the truth's";

/// One rendered series, the truth's or a filter's, and what it has measured so far.
struct Track {
  const FilterInfo* filter = nullptr;
  bool isTruth = false;
  FlickerMeter meter; // for the truth, fed (truth, truth): its `change` is the truth's own motion
  GifWriter gif;
  json frames = json::array();
  std::vector<double> rmse, gpuMs;
  std::vector<ImageF> strip; // the frames strip.png shows
  size_t nonFinite = 0;      // pixels with NaN or inf, over all frames
};

/// Everything one run needs.
struct Sequence {
  const SequenceCommand* command = nullptr;
  RenderSession session; // scene, device, renderer (openRenderer)
  StagedFolder out; // the output folder, published at the end (core/files.h)
  int frames = 0;
  std::vector<int> stripFrames;
  Track truth;
  std::vector<Track> filters;
};

const char* pathKindName(PathKind kind) {
  switch (kind) {
  case PathKind::Dolly: return "dolly";
  case PathKind::Orbit: return "orbit";
  case PathKind::Keyframes: return "keyframes";
  case PathKind::None: break;
  }
  return "still";
}

// The frame count (--frames, else the path's) and its check; false with an error (bad input).
bool resolveFrames(Sequence& s, std::string& error) {
  const CameraPath& path = s.session.scene.cameraPath;
  s.frames = s.command->frames > 0 ? s.command->frames : path.frames;
  if (s.frames < 2) {
    error = s.session.scene.path + ": the scene has no [path]: pass --frames N (N >= 2) to render N frames of its still camera";
    return false;
  }
  std::string problem = pathProblem(s.session.scene, s.frames);
  if (!problem.empty()) {
    error = s.session.scene.path + ": [path] with --frames " + std::to_string(s.frames) + ": " + problem;
    return false;
  }
  int columns = std::min(kStripFrames, s.frames);
  for (int i = 0; i < columns; ++i)
    s.stripFrames.push_back(int(std::lround(double(i) * (s.frames - 1) / std::max(columns - 1, 1))));
  return true;
}

bool parseFilters(std::vector<const FilterInfo*>& filters, const std::string& list, std::string& error) {
  if (!parseFilterList(filters, list, error)) return false;
  std::erase_if(filters, [](const FilterInfo* f) { return f->family == FilterFamily::Supersample; });
  for (const FilterInfo* f : filters) {
    if (f->debug) {
      error = std::string(f->name) + " is a debug view, not an image of the scene: it has no error against the truth";
      return false;
    }
  }
  if (filters.empty()) error = "no filters left besides the truth (supersample is always rendered)";
  return !filters.empty();
}

std::string frameFolder(const Sequence& s, const Track& t) { return s.out.staging + "/" + t.filter->name; }

bool beginTrack(Sequence& s, Track& t, const FilterInfo* filter, std::string& error) {
  t.filter = filter;
  t.isTruth = filter->family == FilterFamily::Supersample;
  std::string gifPath = s.out.staging + "/" + filter->name + ".gif";
  if (!beginGif(t.gif, gifPath, s.session.renderer.width, s.session.renderer.height, kGifFramesPerSecond, error)) return false;
  std::error_code ec;
  if (s.command->keepFrames && !std::filesystem::create_directory(frameFolder(s, t), ec)) {
    error = frameFolder(s, t) + ": cannot create (" + ec.message() + ")";
    return false;
  }
  return true;
}

// Records frame t of a track: metrics against the truth, flicker, GIF, strip, --keep-frames.
bool addFrame(Sequence& s, Track& t, int frame, const RenderOutput& out, const ImageF& truth, std::string& error) {
  json entry = {{"frame", frame}, {"gpu_ms", finiteOrNull(out.gpuMs)}};
  if (!t.isTruth) {
    ImageMetrics m = compareImages(out.color, truth);
    t.rmse.push_back(m.rmse);
    t.nonFinite += m.nonFinite;
    entry.update({{"rmse", finiteOrNull(m.rmse)}, {"psnr", finiteOrNull(m.psnr)}, {"max", finiteOrNull(m.max)},
                  {"non_finite", m.nonFinite}});
  }
  std::optional<FlickerFrame> f = addFlickerFrame(t.meter, out.color, truth);
  if (!t.isTruth) entry["flicker"] = f ? finiteOrNull(f->flicker) : json(nullptr);
  entry["change"] = f ? finiteOrNull(f->change) : json(nullptr);
  t.frames.push_back(entry);
  if (out.gpuMs >= 0.0) t.gpuMs.push_back(out.gpuMs);
  if (std::find(s.stripFrames.begin(), s.stripFrames.end(), frame) != s.stripFrames.end()) t.strip.push_back(out.color);
  if (!addGifFrame(t.gif, out.color, error)) return false;
  if (!s.command->keepFrames) return true;
  char name[32];
  std::snprintf(name, sizeof name, "/%04d.exr", frame);
  return writeImage(out.color, frameFolder(s, t) + name, error);
}

// The settings of frame t of a track: the command's, one draw, timed when the device can. The
// stochastic filters draw their noise for frame index --frame + t, so the noise changes from frame
// to frame as it would in a renderer (deterministic filters ignore it).
RenderSettings frameSettings(const Sequence& s, int frame) {
  RenderSettings settings = s.command->common.settings;
  settings.time = s.session.renderer.device->timestamps;
  settings.frames = 1;
  settings.frame += frame;
  return settings;
}

// Frame t: move the camera, render the truth, then each filter against it. Render errors are
// bad input (what the device cannot do with these settings), write errors failures.
bool renderFrame(Sequence& s, int frame, int& code, std::string& error) {
  Renderer& r = s.session.renderer;
  r.viewProj = cameraViewProj(cameraAtFrame(s.session.scene, frame, s.frames), float(r.width) / float(r.height));
  RenderOutput truth, out;
  code = kExitBadInput;
  if (!renderFilter(r, *s.truth.filter, frameSettings(s, frame), truth, error)) return false;
  code = kExitFailure;
  if (!addFrame(s, s.truth, frame, truth, truth.color, error)) return false;
  for (Track& t : s.filters) {
    code = kExitBadInput;
    if (!renderFilter(r, *t.filter, frameSettings(s, frame), out, error)) return false;
    code = kExitFailure;
    if (!addFrame(s, t, frame, out, truth.color, error)) return false;
  }
  return true;
}

/// A track's totals over the frames.
struct TrackSummary {
  double rmseMean = NAN, rmseWorst = NAN;
  int rmseWorstFrame = -1;
  double flicker = NAN, change = NAN; // means over frames t >= 1 (FlickerMeter)
  double gpuMsMedian = NAN;
};

TrackSummary summarize(const Track& t) {
  TrackSummary m;
  if (!t.rmse.empty()) {
    auto worst = std::max_element(t.rmse.begin(), t.rmse.end());
    m.rmseWorst = *worst;
    m.rmseWorstFrame = int(worst - t.rmse.begin());
    m.rmseMean = 0.0;
    for (double e : t.rmse) m.rmseMean += e / double(t.rmse.size());
  }
  if (std::optional<FlickerFrame> totals = flickerTotals(t.meter)) {
    m.flicker = totals->flicker;
    m.change = totals->change;
  }
  if (!t.gpuMs.empty()) m.gpuMsMedian = median(t.gpuMs);
  return m;
}

json summaryJson(const Track& t) {
  TrackSummary m = summarize(t);
  json summary = {{"change", finiteOrNull(m.change)}, {"gpu_ms_median", finiteOrNull(m.gpuMsMedian)}};
  if (t.isTruth) return summary;
  summary.update({{"rmse_mean", finiteOrNull(m.rmseMean)},
                  {"rmse_worst", finiteOrNull(m.rmseWorst)},
                  {"rmse_worst_frame", m.rmseWorstFrame},
                  {"flicker", finiteOrNull(m.flicker)},
                  {"non_finite", t.nonFinite}});
  return summary;
}

json reportJson(const Sequence& s, double wallSeconds) {
  const SequenceCommand& c = *s.command;
  const RenderSettings& rs = c.common.settings;
  json filters = json::array();
  for (const Track& t : s.filters)
    filters.push_back({{"name", t.filter->name}, {"frames", t.frames}, {"summary", summaryJson(t)}});
  const CameraPath& path = s.session.scene.cameraPath;
  return {{"command", "sequence"},
          {"scene", s.session.scene.name},
          {"scene_file", s.session.scene.path},
          {"width", s.session.renderer.width},
          {"height", s.session.renderer.height},
          {"device", deviceDescription(*s.session.renderer.device)},
          {"frames", s.frames},
          {"path", {{"kind", pathKindName(path.kind)}, {"frames_in_scene", path.frames > 0 ? json(path.frames) : json(nullptr)}}},
          {"reference", "supersample"},
          {"spp", rs.spp},
          {"pixel_filter", c.common.pixelFilter},
          {"derivs", c.common.derivs},
          {"max_aniso", rs.maxAniso},
          {"ewa_radius", rs.ewaRadius},
          {"lod_bias", rs.lodBias},
          {"affine_uv", rs.affineUv},
          {"flicker_definition", kFlickerDefinition},
          {"gif_frames_per_second", kGifFramesPerSecond},
          {"strip_frames", s.stripFrames},
          {"keep_frames", c.keepFrames},
          {"render_wall_s", wallSeconds},
          {"truth", {{"name", s.truth.filter->name}, {"frames", s.truth.frames}, {"summary", summaryJson(s.truth)}}},
          {"filters", filters}};
}

// strip.png: a row per track (the truth first), a column per strip frame, labelled.
bool writeStrip(const Sequence& s, std::string& error) {
  std::vector<SheetTile> tiles;
  std::vector<const Track*> rows = {&s.truth};
  for (const Track& t : s.filters) rows.push_back(&t);
  for (const Track* t : rows) {
    for (size_t i = 0; i < t->strip.size(); ++i) {
      int frame = s.stripFrames[i];
      char subtitle[64];
      if (t->isTruth)
        std::snprintf(subtitle, sizeof subtitle, "frame %d", frame);
      else
        std::snprintf(subtitle, sizeof subtitle, "frame %d  RMSE %.4f", frame, t->rmse[size_t(frame)]);
      tiles.push_back({&t->strip[i], t->isTruth ? "supersample (truth)" : t->filter->name, subtitle});
    }
  }
  ImageF strip = contactSheet(tiles, int(s.stripFrames.size()), kStripTileWidth);
  return writeImage(strip, s.out.staging + "/strip.png", error);
}

bool finishTracks(Sequence& s, std::string& error) {
  if (!finishGif(s.truth.gif, error)) return false;
  for (Track& t : s.filters)
    if (!finishGif(t.gif, error)) return false;
  return true;
}

void abandonTracks(Sequence& s) {
  abandonGif(s.truth.gif);
  for (Track& t : s.filters) abandonGif(t.gif);
}

// report.json, then the plots drawn from it, then report.json again with what became of them, and
// index.html (commands/report_pages.h).
bool writeReportPlotsAndPage(Sequence& s, json report, std::string& error) {
  return writeReportAndPlots(s.out.staging, "sequence", s.out.staging, {"error.png", "flicker.png"}, report, error) &&
         writeSequencePage(s.out.staging, report, error);
}

void printSummary(const Sequence& s) {
  for (const Track& t : s.filters) {
    TrackSummary m = summarize(t);
    std::fprintf(stderr, "sequence: %-15s RMSE mean %.4f worst %.4f (frame %d)  flicker %.5f  %.2f ms/frame gpu\n",
                 t.filter->name, m.rmseMean, m.rmseWorst, m.rmseWorstFrame, m.flicker, m.gpuMsMedian);
  }
}

// Renders every frame, then writes the strip, the report and the plots into the staging folder.
int renderAndWrite(Sequence& s, std::chrono::steady_clock::time_point start, std::string& error) {
  const SequenceCommand& c = *s.command;
  int code = kExitFailure;
  if (!beginTrack(s, s.truth, findFilter("supersample"), error)) return kExitFailure;
  for (Track& t : s.filters)
    if (!beginTrack(s, t, t.filter, error)) return kExitFailure;
  int every = std::max(1, s.frames / kProgressLines);
  for (int frame = 0; frame < s.frames; ++frame) {
    if (!renderFrame(s, frame, code, error)) return code;
    if (!c.quiet && ((frame + 1) % every == 0 || frame + 1 == s.frames))
      std::fprintf(stderr, "sequence: frame %d/%d, %zu filters and the truth (%.1f s)\n", frame + 1, s.frames,
                   s.filters.size(), secondsSince(start));
  }
  double wall = secondsSince(start);
  if (!finishTracks(s, error) || !writeStrip(s, error) || !writeReportPlotsAndPage(s, reportJson(s, wall), error))
    return kExitFailure;
  if (!c.quiet) printSummary(s);
  return kExitOk;
}

} // namespace

int runSequence(SequenceCommand& c, const std::string& deviceName) {
  auto start = std::chrono::steady_clock::now();
  Sequence s;
  s.command = &c;
  std::vector<const FilterInfo*> filters;
  std::string error;
  if (!parseFilters(filters, c.filters, error)) {
    printError("--filters: " + error);
    return kExitBadInput;
  }
  RendererRequest request;
  // Only the aniso family reads the ripmap atlas (4x the base level's memory): build it for them.
  request.withRipmap = std::any_of(filters.begin(), filters.end(), [](const FilterInfo* f) { return readsRipmap(*f); });
  request.withSat = std::any_of(filters.begin(), filters.end(), [](const FilterInfo* f) { return readsSat(*f); });
  request.beforeDevice = [&](DeviceOptions&) { // the frame count, once the scene is known good
    if (resolveFrames(s, error)) return int(kExitOk);
    printError(error);
    return int(kExitBadInput);
  };
  int code = openRendererWithOutput(s.session, s.out, c.outDir, c.common, deviceName, request, error);
  if (code != kExitOk) return code;
  for (const FilterInfo* f : filters) s.filters.push_back(Track{f});
  code = renderAndWrite(s, start, error);
  if (code != kExitOk) abandonTracks(s); // the GIF writers let go of their files before the folder goes
  code = finishOutput(s.out, code, error);
  if (code == kExitOk && !c.quiet)
    std::fprintf(stderr, "sequence: wrote %s (%d frames, %zu filters, %.1f s)\n", c.outDir.c_str(), s.frames,
                 s.filters.size(), secondsSince(start));
  return closeRenderer(s.session, code);
}

// sequence.h — `texfilter sequence`: every frame of the scene's camera path rendered with each
// filter and with the truth; per-frame RMSE, flicker, GIFs, a strip of frames, plots, report.json.
#pragma once

#include "commands/cli.h"

struct SequenceCommand {
  CommonOptions common;
  std::string outDir;
  std::string filters = "hw-nearest,hw-trilinear,hw-aniso16,trilinear,ewa"; // or "all"
  int frames = 0;          // --frames: 0 = the path's own count ([path] frames)
  bool keepFrames = false; // --keep-frames: DIR/<filter>/NNNN.exr for every filter and the truth
  bool quiet = false;
};

/// Runs the sequence; returns the exit code.
int runSequence(SequenceCommand& command, const std::string& deviceName);

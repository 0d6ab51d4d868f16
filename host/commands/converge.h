// converge.h — `texfilter converge`: how a stochastic filter's accumulated image approaches its
// deterministic twin and the truth over frames, per noise kind: report.json and converge.png.
#pragma once

#include "commands/cli.h"

struct ConvergeCommand {
  CommonOptions common;
  std::string filter;         // a stochastic filter (stf-*)
  std::string outDir;
  int frames = 256;           // frames accumulated; checkpoints at 1, 2, 4, ... and at frames
  bool allNoise = true;       // no --noise given: white, r2 and blue; else common.settings.noise only
  bool quiet = false;
};

/// Runs it; returns the exit code (docs/cli.md).
int runConverge(ConvergeCommand& command, const std::string& deviceName);

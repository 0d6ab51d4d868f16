// compare.h — `texfilter compare`: every selected filter and the supersampled reference, metrics
// on linear float values, heat maps, a contact sheet and report.json.
#pragma once

#include "commands/cli.h"

struct CompareCommand {
  CommonOptions common;
  std::string outDir;
  std::string filters = "all";
  int frames = 5;       // timed frames per filter (median)
  int accumulate = 64;  // stochastic filters: also a row of the mean of this many frames (0: none)
  bool quiet = false;
};

/// Runs the comparison; returns the exit code.
int runCompare(CompareCommand& command, const std::string& deviceName);

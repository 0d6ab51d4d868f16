// bench.h — `texfilter bench`: each filter's draw time against its hardware twin, measured side by
// side in the same run (interleaved rounds), printed as a Markdown table.
#pragma once

#include "commands/cli.h"

struct BenchCommand {
  CommonOptions common;
  std::string filters = "nearest,bilinear,mip-nearest,trilinear,trilinear-lod,hw-trilinear-lod,ripmap,ewa,ewa-approx";
  int frames = 9;          // timed frames per measurement (median)
  int rounds = 3;          // interleaved rounds; the median of the rounds is reported
  bool anisoSweep = false; // also: cost against max_aniso = 1, 2, 4, 8, 16
};

/// Runs the benchmark; returns the exit code.
int runBench(BenchCommand& command, const std::string& deviceName);

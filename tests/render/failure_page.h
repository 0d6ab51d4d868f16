// failure_page.h — the HTML page of a failing image-diff case (index.html in the case's output
// folder): per failing image the expected, the actual, the diff and the heat map, flipped and
// split in the report viewer (host/core/report_page.h), with the thresholds that failed.
#pragma once

#include "core/metrics.h"

#include <string>
#include <vector>

/// One image comparison that failed, and the files the runner wrote for it (relative names).
struct ImageFailure {
  std::string filter;
  DiffStats diff;
  DiffTolerance tolerance;
  ImageMetrics metrics;
  std::string actualExr;                            // the render as float EXR
  std::string expected, actual, diffImage, heatMap; // PNG files in the output folder
};

struct FailedCase {
  std::string name, description, device, referenceDriver;
  std::vector<std::string> messages; // every FAIL line of the run
  std::vector<ImageFailure> images;
};

/// Writes outDir/index.html; returns false with a message on error.
bool writeFailurePage(const std::string& outDir, const FailedCase& failed, std::string& error);

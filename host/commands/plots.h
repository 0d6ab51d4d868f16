// plots.h — the project's plots: one matplotlib script, tools/plot.py (installed as
// share/texfilter/plot.py), with a subcommand per kind of report, run by the commands that draw
// plots. Plots only redraw numbers that report.json already holds.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

enum class PlotStatus {
  Ok,          // the script drew its files
  Unavailable, // no python3, or no matplotlib: the message names the Debian package to install
  Failed,      // the script is missing or failed: the message has its output
};

struct PlotResult {
  PlotStatus status = PlotStatus::Failed;
  std::string message;
};

/// Runs `<python> <script> <kind> <args...>` (no shell) and waits for it. What a caller does with
/// Unavailable is its choice: `sequence` warns and finishes without the plots (every number is in
/// report.json, so a machine without matplotlib still gets the results), and says so in the report;
/// Failed is a failure (exit 1): the plotting itself is broken.
PlotResult runPlotScript(const std::string& kind, const std::vector<std::string>& args);

/// What compare, sequence and converge do with their plots: writes report to folder/report.json,
/// runs `plot.py <kind> folder/report.json <target>` (target: the folder, or the one picture's
/// path), which draws `files` (names in folder), then sets report["plots"] = {"status": "drawn" or
/// "skipped", "files", "message"} and writes report.json again. Unavailable is a warning on stderr
/// naming the files (every number is in report.json); Failed is an error (false).
bool writeReportAndPlots(const std::string& folder, const std::string& kind, const std::string& target,
                         const std::vector<std::string>& files, nlohmann::json& report, std::string& error);

/// The interpreter: $TEXFILTER_PYTHON, else /usr/bin/python3 when it exists (the Debian interpreter,
/// for which tools/setup.sh installs python3-matplotlib; a python3 earlier on PATH, such as
/// pyenv's, may not have it), else python3 from PATH.
std::string plotPython();

/// The script: $TEXFILTER_PLOT_SCRIPT, else <exe>/../share/texfilter/plot.py (an install), else
/// the source tree's tools/plot.py.
std::string plotScript();

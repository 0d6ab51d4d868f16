// report_pages.h — the HTML reports of `texfilter compare` and `texfilter sequence`
// (DIR/index.html): their tables, viewers and figures laid out from report.json and the files the
// command wrote, written by host/core/report_page.h (docs/report.md).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

/// Writes dir/index.html for the compare outputs in dir (report.json's object is `report`). Per
/// filter the viewer shows <filter>.png with the truth (supersample.png), its hardware twin's
/// image where compare rendered it into dir, and its heat map (<filter>.err.png); every other
/// picture in dir (the contact sheet, plots) is a figure; every file is linked.
bool writeComparePage(const std::string& dir, const nlohmann::json& report, std::string& error);

/// Writes dir/index.html for the sequence outputs in dir: a row per filter with its summary, the
/// viewer flipping between <filter>.gif and the truth's supersample.gif; every other picture in
/// dir (strip.png, error.png, flicker.png) is a figure; every file is linked.
bool writeSequencePage(const std::string& dir, const nlohmann::json& report, std::string& error);

// compare_page.h — the HTML report of `texfilter compare` (DIR/index.html): its table, viewer and
// figures laid out from report.json and the files compare wrote (host/core/report_page.h).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

/// Writes dir/index.html for the compare outputs in dir (report.json's object is `report`). Per
/// filter the viewer shows <filter>.png with the truth (supersample.png), its hardware twin's
/// image where compare rendered it into dir, and its heat map (<filter>.err.png); every other
/// picture in dir (the contact sheet, later plots) is a figure; every file is linked.
bool writeComparePage(const std::string& dir, const nlohmann::json& report, std::string& error);

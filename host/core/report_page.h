// report_page.h — a self-contained HTML report (index.html) for a folder of results: a sortable
// table of one JSON array, a viewer that flips between pictures at full resolution (zoom with
// pixels as blocks, pan, split slider), figures (plots, GIFs, contact sheets) and links to files.
// The page works from file:// with no network: the data is embedded in the page as JSON and the
// page's own CSS and JavaScript (host/core/report/) are copied in at build time. docs/report.md
// describes the page and how a command makes one.
#pragma once

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

/// One picture. Pictures with the same `subject` are the layers of one viewer entry (a table row
/// whose name is that subject selects it); a picture with an empty subject is a figure of its own
/// (a plot, a GIF, a contact sheet), shown scaled to the page's width under the viewer.
struct ReportImage {
  std::string file;    // relative to the page's folder: .png, .gif, .jpg or .svg
  std::string subject; // the viewer entry, e.g. a filter name; "" for a figure
  std::string layer;   // its name in the entry: "truth", "filter", "twin", "heat map"; the same
                       // name in every entry, so that changing entries keeps the layer shown
  std::string key;     // one letter that shows this layer ("t"); keys 1..9 show layers by order
  std::string caption; // a line under the viewer or the figure (what the colours mean)
};

/// One table column: a value looked up in each row object by a dotted path.
struct ReportColumn {
  std::string label;          // header text
  std::string path;           // "name", "vs_reference.psnr"; a missing or null step shows "–"
  int decimals = -1;          // numbers: digits after the point; -1: the value as it is
  double scale = 1.0;         // numbers are multiplied by this first (bytes -> MiB: 1.0 / 1048576)
  std::string suffix;         // appended to numbers ("×", " MiB")
  std::string relativeTo;     // the row whose value at the same path divides this one (a ratio)
  std::string nullText = "–"; // shown for a null at the end of the path (PSNR of identical images: "∞")
  bool nullIsInfinity = false; // sort such nulls as +infinity rather than last
};

struct ReportPage {
  std::string title;                                       // <title> and the heading
  std::vector<std::pair<std::string, std::string>> header; // label, value (scene, device, options)
  std::vector<std::string> notes;                          // lines in a box under the header
  nlohmann::json data = nlohmann::json::object();          // embedded as is (report.json's object)
  std::string rowsKey;             // data[rowsKey] is the table's array of row objects; "": no table
  std::string rowName = "name";    // each row's key that names its viewer subject
  std::vector<ReportColumn> columns;
  std::vector<ReportImage> images;
  std::vector<std::string> files; // every file to link, relative to the page's folder
};

/// Links every file in `dir` (the page's folder) but hidden ones and index.html, in name order,
/// and makes every picture among them (.png, .gif, .jpg, .svg) that no viewer entry of `page`
/// shows a figure, captioned by captions[name] or else its name. A command lays out its viewer
/// entries first, then calls this for the rest of its folder (the contact sheet, plots, GIFs).
void addFolderFiles(ReportPage& page, const std::string& dir, const std::map<std::string, std::string>& captions = {});

/// Writes `page` as one HTML file at `path` (a temporary name in the same folder, then renamed).
/// Every image and file must exist relative to path's folder: a page that would show a broken
/// image or link is not written. Returns false with a message naming the path on error.
bool writeReportPage(const std::string& path, const ReportPage& page, std::string& error);

/// The page's data block as it is embedded: {"page": the layout, "report": page.data}. Exposed for
/// the unit tests.
nlohmann::json reportPageJson(const ReportPage& page);

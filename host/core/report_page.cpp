// report_page.cpp — writes the HTML report: a fixed skeleton, the page's CSS and JavaScript
// (host/core/report/page.css, page.js, embedded into the binary by cmake/embed_text.cmake) and the
// data as a JSON block that page.js reads and lays out.
#include "core/report_page.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

namespace fs = std::filesystem;
using json = nlohmann::json;

extern const char kReportPageCss[]; // host/core/report/page.css
extern const char kReportPageJs[];  // host/core/report/page.js

namespace {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

/// JSON that is safe inside <script>: '<' only occurs inside JSON strings, where \u003c means the
/// same, so no "</script>" or "<!--" can end the block early (HTML spec, "Restrictions for
/// contents of script elements").
std::string scriptSafeJson(const json& value) {
  std::string text = value.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

json columnJson(const ReportColumn& c) {
  return {{"label", c.label},       {"path", c.path},         {"decimals", c.decimals},
          {"scale", c.scale},       {"suffix", c.suffix},     {"relative_to", c.relativeTo},
          {"null_text", c.nullText}, {"null_is_infinity", c.nullIsInfinity}};
}

json imageJson(const ReportImage& i) {
  return {{"file", i.file}, {"subject", i.subject}, {"layer", i.layer}, {"key", i.key}, {"caption", i.caption}};
}

/// Every image and file named must be a regular file inside dir (a relative path without ".."):
/// the folder is the page's whole world. Returns the first that is not.
bool checkFiles(const fs::path& dir, const ReportPage& page, std::string& missing) {
  std::vector<std::string> names = page.files;
  for (const ReportImage& image : page.images) names.push_back(image.file);
  for (const std::string& name : names) {
    fs::path path(name);
    bool inside = !name.empty() && path.is_relative() && std::find(path.begin(), path.end(), "..") == path.end();
    std::error_code ec;
    if (!inside || !fs::is_regular_file(dir / path, ec)) {
      missing = name;
      return false;
    }
  }
  return true;
}

std::string pageHtml(const ReportPage& page) {
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n"; // no favicon request
  html += "<title>" + escapeHtml(page.title) + "</title>\n";
  html += "<style>\n" + std::string(kReportPageCss) + "</style>\n</head>\n<body>\n";
  html += "<noscript>This report is laid out by its JavaScript; the files it shows are in this folder.</noscript>\n";
  html += "<script type=\"application/json\" id=\"report-data\">" + scriptSafeJson(reportPageJson(page)) + "</script>\n";
  html += "<script>\n" + std::string(kReportPageJs) + "</script>\n</body>\n</html>\n";
  return html;
}

} // namespace

json reportPageJson(const ReportPage& page) {
  json header = json::array();
  for (const auto& [label, value] : page.header) header.push_back({label, value});
  json columns = json::array();
  for (const ReportColumn& c : page.columns) columns.push_back(columnJson(c));
  json images = json::array();
  for (const ReportImage& i : page.images) images.push_back(imageJson(i));
  json layout = {{"title", page.title}, {"header", header},  {"notes", page.notes},   {"rows_key", page.rowsKey},
                 {"row_name", page.rowName}, {"columns", columns}, {"images", images}, {"files", page.files}};
  return {{"page", layout}, {"report", page.data}};
}

void addFolderFiles(ReportPage& page, const std::string& dir, const std::map<std::string, std::string>& captions) {
  std::set<std::string> shown;
  for (const ReportImage& image : page.images) shown.insert(image.file);
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name[0] != '.' && name != "index.html") names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    page.files.push_back(name);
    std::string ext = fs::path(name).extension().string();
    bool picture = ext == ".png" || ext == ".gif" || ext == ".jpg" || ext == ".svg";
    if (!picture || shown.count(name)) continue;
    auto caption = captions.find(name);
    page.images.push_back({name, "", "", "", caption != captions.end() ? caption->second : name});
  }
}

bool writeReportPage(const std::string& path, const ReportPage& page, std::string& error) {
  const fs::path target(path);
  std::string missing;
  if (!checkFiles(target.parent_path(), page, missing)) {
    error = path + ": the page names '" + missing + "', which is not a file inside " + target.parent_path().string();
    return false;
  }
  if (!page.rowsKey.empty() && !(page.data.contains(page.rowsKey) && page.data[page.rowsKey].is_array())) {
    error = path + ": the report has no array '" + page.rowsKey + "' for the table";
    return false;
  }
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  std::ofstream file(tmp, std::ios::binary);
  file << pageHtml(page);
  file.close();
  std::error_code ec;
  if (!file) {
    fs::remove(tmp, ec);
    error = path + ": cannot write";
    return false;
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    error = path + ": cannot rename the temporary file into place: " + ec.message();
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

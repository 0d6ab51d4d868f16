// test_report_page.cpp — writeReportPage: what the page embeds, and the pages it refuses to write.
// (The page in a browser: tests/report/test_report_page.py.)
#include "core/image_io.h"
#include "core/report_page.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The text between <script type="application/json" id="report-data"> and the next </script>.
std::string dataBlock(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"report-data\">";
  size_t begin = html.find(open);
  if (begin == std::string::npos) return "";
  begin += open.size();
  return html.substr(begin, html.find("</script>", begin) - begin);
}

ReportPage onePicturePage() {
  ReportPage page;
  page.title = "a <b>title</b>";
  page.data = {{"rows", {{{"name", "a"}, {"x", 1.5}}, {{"name", "b"}, {"x", nullptr}}}}};
  page.rowsKey = "rows";
  ReportColumn x;
  x.label = "x";
  x.path = "x";
  page.columns = {x};
  page.images = {{"a.png", "a", "filter", "f", "caption"}};
  page.files = {"a.png"};
  return page;
}

} // namespace

TEST(ReportPage, EmbedsTheDataAndTheScriptsAndEscapes) {
  fs::path dir = testTempDir("report-page");
  std::string error;
  ASSERT_TRUE(writeImage(makeImage(4, 2, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), (dir / "a.png").string(), error)) << error;
  ReportPage page = onePicturePage();
  page.notes = {"a note with </script><!-- in it"};
  ASSERT_TRUE(writeReportPage((dir / "index.html").string(), page, error)) << error;
  std::string html = readText(dir / "index.html");
  EXPECT_NE(html.find("<title>a &lt;b&gt;title&lt;/b&gt;</title>"), std::string::npos);
  // The note's </script> cannot end the data block early: the block parses back whole.
  std::string block = dataBlock(html);
  EXPECT_EQ(block.find('<'), std::string::npos);
  json parsed = json::parse(block);
  EXPECT_EQ(parsed, reportPageJson(page));
  EXPECT_EQ(parsed["page"]["notes"][0], "a note with </script><!-- in it");
  EXPECT_EQ(parsed["report"]["rows"][1]["x"], nullptr);
  EXPECT_EQ(parsed["page"]["images"][0]["layer"], "filter");
  // The page's own script and style are in the file (no external URL is needed).
  EXPECT_NE(html.find("report-data"), html.rfind("report-data")); // the block, and page.js reading it
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
}

TEST(ReportPage, RefusesMissingFilesAndTables) {
  fs::path dir = testTempDir("report-page-missing");
  std::string error;
  ReportPage page = onePicturePage(); // a.png is not there
  EXPECT_FALSE(writeReportPage((dir / "index.html").string(), page, error));
  EXPECT_NE(error.find("'a.png'"), std::string::npos) << error;
  ASSERT_TRUE(writeImage(makeImage(4, 2, glm::vec4(1.0f)), (dir / "a.png").string(), error)) << error;
  // Files outside the page's folder would not travel with it: refused even where they exist.
  std::ofstream(dir.parent_path() / ("outside-" + dir.filename().string())) << "x";
  page.files = {"a.png", "../outside-" + dir.filename().string()};
  EXPECT_FALSE(writeReportPage((dir / "index.html").string(), page, error));
  page.files = {"a.png", (dir / "a.png").string()}; // absolute
  EXPECT_FALSE(writeReportPage((dir / "index.html").string(), page, error));
  fs::remove(dir.parent_path() / ("outside-" + dir.filename().string()));
  page.files = {"a.png"};
  page.rowsKey = "no-such-rows";
  EXPECT_FALSE(writeReportPage((dir / "index.html").string(), page, error));
  EXPECT_NE(error.find("no-such-rows"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(dir / "index.html"));
  std::vector<std::string> left;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"a.png"}); // no temporary left behind
}

TEST(ReportPage, AddFolderFilesLinksEverythingAndFiguresTheUnshownPictures) {
  fs::path dir = testTempDir("report-page-folder");
  for (const char* name : {"a.png", "plot.png", "b.gif", "report.json", ".hidden.png", "index.html"})
    std::ofstream(dir / name) << "x";
  fs::create_directories(dir / "frames.png"); // a folder, even with a picture's name, is not linked
  ReportPage page;
  page.images = {{"a.png", "a", "filter", "f", "shown in the viewer"}};
  addFolderFiles(page, dir.string(), {{"plot.png", "the plot"}});
  EXPECT_EQ(page.files, (std::vector<std::string>{"a.png", "b.gif", "plot.png", "report.json"}));
  ASSERT_EQ(page.images.size(), 3u); // a.png stays a layer only; b.gif and plot.png become figures
  EXPECT_EQ(page.images[1].file, "b.gif");
  EXPECT_EQ(page.images[1].subject, "");
  EXPECT_EQ(page.images[1].caption, "b.gif");
  EXPECT_EQ(page.images[2].file, "plot.png");
  EXPECT_EQ(page.images[2].caption, "the plot");
}

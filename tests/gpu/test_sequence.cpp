// test_sequence.cpp — `texfilter sequence` end to end on tiny paths (64x36, 3-4 frames, 2x2 spp:
// about a second a run): report.json's structure and the values that must hold whatever the
// driver, the GIFs, strip and plots, --keep-frames, the plots' missing-matplotlib path and bad input.
#include "cli_run.h"
#include "core/image_io.h"
#include "core/metrics.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

const char* kFilters = "hw-nearest,hw-trilinear,ewa";
const char* kSize = "--width 64 --height 36 --spp 2";

std::string source(const std::string& relative) { return std::string(TEXFILTER_SOURCE_DIR) + "/" + relative; }

// A fresh folder under the tests' output folder.
fs::path freshDir(const std::string& name) {
  fs::path dir = fs::path(TEXFILTER_TEST_OUT_DIR) / "sequence" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

Command run(const std::string& args, const std::string& env = "") {
  fs::create_directories(fs::path(TEXFILTER_TEST_OUT_DIR) / "sequence");
  return runTexfilter(args, (fs::path(TEXFILTER_TEST_OUT_DIR) / "sequence" / "cli-output.txt").string(), env);
}

// plane with a dolly of 4 frames, half a world unit forward (written next to the outputs).
std::string movingScene() {
  std::ifstream in(source("scenes/plane.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "\n[path]\nkind = \"dolly\"\nframes = 4\nmove = [0.0, 0.0, -0.5]\n";
  fs::path path = fs::path(TEXFILTER_TEST_OUT_DIR) / "sequence" / "plane-moving.toml";
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path.string();
}

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in, nullptr, false);
}

double num(const json& value) { return value.is_number() ? value.get<double>() : NAN; }

// Subimages of an image file, each read as linear float RGBA (8-bit data decoded from sRGB).
std::vector<ImageF> readSubimages(const fs::path& path) {
  std::vector<ImageF> frames;
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path.string());
  if (!in) return frames;
  for (int i = 0; in->seek_subimage(i, 0); ++i) {
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> data(size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(i, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data())) break;
    ImageF img = makeImage(spec.width, spec.height, glm::vec4(0, 0, 0, 1));
    for (size_t p = 0; p < img.pixels.size(); ++p)
      for (int c = 0; c < 3; ++c) img.pixels[p][c] = srgbToLinear(data[p * spec.nchannels + std::min(c, spec.nchannels - 1)]);
    frames.push_back(img);
  }
  return frames;
}

// Range of luminance over the image: a blank (one-colour) picture has 0.
float luminanceRange(const ImageF& img) {
  float lo = INFINITY, hi = -INFINITY;
  for (const glm::vec4& p : img.pixels) {
    lo = std::min(lo, luminance709(p));
    hi = std::max(hi, luminance709(p));
  }
  return img.pixels.empty() ? 0.0f : hi - lo;
}

void expectPicture(const fs::path& path, float minRange) {
  ImageF img;
  std::string error;
  ASSERT_TRUE(readImage(img, path.string(), error)) << error;
  EXPECT_GT(luminanceRange(img), minRange) << path << " looks blank";
}

} // namespace

TEST(Sequence, MovingPathReportFilesAndFrames) {
  fs::path dir = freshDir("moving");
  Command c = run("sequence --scene '" + movingScene() + "' --out '" + dir.string() + "' --filters " + kFilters + " " +
                  kSize + " --keep-frames --quiet");
  ASSERT_EQ(c.code, 0) << c.output;
  json report = readJson(dir / "report.json");
  ASSERT_FALSE(report.is_discarded()) << "report.json does not parse";
  EXPECT_EQ(report["command"], "sequence");
  EXPECT_EQ(report["frames"], 4);
  EXPECT_EQ(report["path"]["kind"], "dolly");
  EXPECT_EQ(report["plots"]["status"], "drawn") << report["plots"].dump();
  ASSERT_EQ(report["filters"].size(), 3u);
  const json& truth = report["truth"];
  EXPECT_GT(num(truth["summary"]["change"]), 0.0) << "the camera moves: so does the truth";

  for (const json& f : report["filters"]) {
    std::string name = f["name"];
    SCOPED_TRACE(name);
    ASSERT_EQ(f["frames"].size(), 4u);
    double rmseSum = 0.0, rmseWorst = 0.0, flickerSum = 0.0;
    for (int t = 0; t < 4; ++t) {
      const json& frame = f["frames"][t];
      EXPECT_EQ(frame["frame"], t);
      EXPECT_EQ(frame["non_finite"], 0);
      double rmse = num(frame["rmse"]);
      EXPECT_GE(rmse, 0.0);
      rmseSum += rmse;
      rmseWorst = std::max(rmseWorst, rmse);
      if (t == 0) {
        EXPECT_TRUE(frame["flicker"].is_null()) << "frame 0 has no previous frame";
        continue;
      }
      double flicker = num(frame["flicker"]), change = num(frame["change"]), truthChange = num(truth["frames"][t]["change"]);
      EXPECT_GE(flicker, 0.0);
      // Per pixel ||dI| - |dR|| <= |dI - dR| <= |dI| + |dR|; the means keep both (float rounding: 1e-6).
      EXPECT_LE(flicker, change + truthChange + 1e-6);
      EXPECT_GE(flicker, std::fabs(change - truthChange) - 1e-6);
      flickerSum += flicker;
    }
    const json& s = f["summary"];
    EXPECT_NEAR(num(s["rmse_mean"]), rmseSum / 4.0, 1e-12);
    EXPECT_DOUBLE_EQ(num(s["rmse_worst"]), rmseWorst);
    EXPECT_NEAR(num(s["flicker"]), flickerSum / 3.0, 1e-12) << "flicker is the mean over frames 1..3";
    EXPECT_TRUE(fs::is_regular_file(dir / (name + ".gif")));
  }

  // One GIF per filter and one of the truth, a frame per path frame, none of them blank. Pixel
  // values of frames after the first are not compared: OpenImageIO 2.4's GIF reader composes the
  // transparent (unchanged) pixels of those frames wrongly (docs/sequence.md, Outputs).
  for (std::string name : {"supersample", "hw-nearest", "hw-trilinear", "ewa"}) {
    std::vector<ImageF> frames = readSubimages(dir / (name + ".gif"));
    ASSERT_EQ(frames.size(), 4u) << name;
    EXPECT_EQ(frames[0].width, 64);
    EXPECT_GT(luminanceRange(frames[3]), 0.2f) << name;
  }
  expectPicture(dir / "strip.png", 0.2f);
  expectPicture(dir / "error.png", 0.2f);
  expectPicture(dir / "flicker.png", 0.2f);

  // --keep-frames: the frames measured. Recomputing hw-nearest's flicker from the half-float EXRs
  // agrees within 4 x 2^-12 (each of the four luminances in a term is off by at most half a half
  // ulp of values <= 1, 2^-12).
  std::vector<ImageF> images, truthFrames;
  for (int t = 0; t < 4; ++t) {
    char name[16];
    std::snprintf(name, sizeof name, "%04d.exr", t);
    ImageF a, b;
    std::string error;
    ASSERT_TRUE(readImage(a, (dir / "hw-nearest" / name).string(), error)) << error;
    ASSERT_TRUE(readImage(b, (dir / "supersample" / name).string(), error)) << error;
    images.push_back(a);
    truthFrames.push_back(b);
  }
  EXPECT_TRUE(fs::is_regular_file(dir / "ewa" / "0003.exr"));
  EXPECT_NEAR(sequenceFlicker(images, truthFrames)->flicker, num(report["filters"][0]["summary"]["flicker"]), 4.0 / 4096.0);
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left behind: " << e.path();

  // Frame 0 of a path is [camera]: its error is exactly what compare measures for the scene
  // (deterministic renders, the same renderer and settings).
  fs::path cmp = freshDir("moving-compare");
  c = run("compare --scene '" + movingScene() + "' --out '" + cmp.string() + "' --filters " + kFilters + " " + kSize + " --quiet");
  ASSERT_EQ(c.code, 0) << c.output;
  json still = readJson(cmp / "report.json");
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(report["filters"][i]["name"], still["filters"][i]["name"]);
    EXPECT_DOUBLE_EQ(num(report["filters"][i]["frames"][0]["rmse"]), num(still["filters"][i]["vs_reference"]["rmse"]))
        << still["filters"][i]["name"];
  }
}

TEST(Sequence, StillCameraHasNoFlicker) {
  // No [path]: --frames 3 of the still camera. Renders are deterministic, so nothing changes.
  fs::path dir = freshDir("still");
  Command c = run("sequence --scene '" + source("scenes/plane.toml") + "' --out '" + dir.string() + "' --filters " + kFilters +
                  " " + kSize + " --frames 3 --quiet");
  ASSERT_EQ(c.code, 0) << c.output;
  json report = readJson(dir / "report.json");
  EXPECT_EQ(report["path"]["kind"], "still");
  EXPECT_EQ(num(report["truth"]["summary"]["change"]), 0.0);
  for (const json& f : report["filters"]) {
    EXPECT_EQ(num(f["summary"]["flicker"]), 0.0) << f["name"];
    EXPECT_EQ(num(f["summary"]["change"]), 0.0) << f["name"];
    EXPECT_EQ(num(f["frames"][2]["rmse"]), num(f["frames"][0]["rmse"])) << f["name"];
    EXPECT_GT(num(f["frames"][0]["rmse"]), 0.0) << f["name"];
  }
}

TEST(Sequence, WithoutMatplotlibWarnsAndKeepsTheNumbers) {
  // A matplotlib that fails to import, first on the script's path: the plots are skipped, said so
  // on stderr (naming the Debian package) and in report.json, and the run still succeeds.
  fs::path fake = freshDir("no-matplotlib") / "matplotlib";
  fs::create_directories(fake);
  std::ofstream(fake / "__init__.py") << "raise ImportError('matplotlib made unimportable by the test')\n";
  fs::path dir = freshDir("no-plots");
  Command c = run("sequence --scene '" + source("scenes/plane.toml") + "' --out '" + dir.string() +
                      "' --filters hw-nearest --frames 2 " + kSize,
                  "PYTHONPATH='" + fake.parent_path().string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("python3-matplotlib"), std::string::npos) << c.output;
  json report = readJson(dir / "report.json");
  EXPECT_EQ(report["plots"]["status"], "skipped");
  EXPECT_FALSE(fs::exists(dir / "error.png"));
  EXPECT_TRUE(fs::is_regular_file(dir / "hw-nearest.gif"));

  // A missing plotting script is a broken install: exit 1, nothing published.
  fs::path broken = freshDir("no-script");
  c = run("sequence --scene '" + source("scenes/plane.toml") + "' --out '" + broken.string() + "' --filters hw-nearest --frames 2 " +
              kSize,
          "TEXFILTER_PLOT_SCRIPT=/nonexistent/plot.py");
  EXPECT_EQ(c.code, 1) << c.output;
  EXPECT_NE(c.output.find("/nonexistent/plot.py"), std::string::npos) << c.output;
  EXPECT_FALSE(folderHasFiles(broken)) << "files left in " << broken;
}

TEST(Sequence, BadInputGivesExit2AndWritesNothing) {
  fs::path dir = freshDir("bad");
  std::string out = " --out '" + dir.string() + "' " + kSize;
  Command c = run("sequence --scene '" + source("scenes/plane.toml") + "'" + out);
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("--frames"), std::string::npos) << c.output;
  c = run("sequence --scene '" + source("scenes/plane-dolly.toml") + "' --filters debug-lod" + out);
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("debug-lod"), std::string::npos) << c.output;
  c = run("sequence --scene '" + source("scenes/plane-dolly.toml") + "' --frames 1" + out);
  EXPECT_EQ(c.code, 2) << c.output;
  fs::path scene = fs::path(TEXFILTER_TEST_OUT_DIR) / "sequence" / "bad-path.toml";
  std::ofstream(scene) << "name = \"b\"\n[camera]\neye = [0, 1, 4]\ntarget = [0, 0, 0]\n[texture]\nkind = \"checker\"\n"
                          "[[mesh]]\nkind = \"plane\"\n[path]\nkind = \"orbit\"\nframes = 4\n";
  c = run("sequence --scene '" + scene.string() + "'" + out);
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find(scene.string() + ":9: [path] (\"orbit\"): missing required key degrees"), std::string::npos) << c.output;
  EXPECT_FALSE(folderHasFiles(dir)) << "files left in " << dir;
}

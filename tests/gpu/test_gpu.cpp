// test_gpu.cpp — GPU tests (lavapipe, validation honoured): every filter on every scene without a
// validation message or a NaN/Inf pixel, known answers (texel centres, probe-d2), degenerate
// derivatives, bit-identical reruns, the spec's LOD/colour bounds for trilinear, and the CLI's
// exit codes. One Vulkan device per process (GpuEnvironment); any validation message during a
// test fails that test.
#include "gpu/device.h"
#include "gpu/filters.h"
#include "core/image_io.h"
#include "core/metrics.h"
#include "gpu/render.h"
#include "core/scene.h"
#include "shared.h"
#include "testkit.h"
#include "gpu_fixture.h"
#include "cli_run.h"
#include "gpu_device.h"
#include "core/textures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

Device* gDevice = nullptr;
std::string gDeviceError;

namespace {

class GpuEnvironment : public ::testing::Environment {
public:
  void SetUp() override {
    static Device device;
    DeviceOptions options;
    if (const char* name = std::getenv("TEXFILTER_DEVICE")) options.deviceName = name;
    if (createDevice(device, options, gDeviceError)) gDevice = &device;
    else destroyDevice(device);
  }
  void TearDown() override {
    if (gDevice) destroyDevice(*gDevice);
    gDevice = nullptr;
  }
};

size_t nonFiniteStats(const ImageF& stats) {
  size_t n = 0;
  for (const glm::vec4& s : stats.pixels) n += !(std::isfinite(s.x) && std::isfinite(s.y));
  return n;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Every hw-* filter renders every shipped scene: no validation message, no NaN/Inf.
TEST_F(Gpu, HardwareFiltersRenderEveryScene) {
  for (const std::string& path : shippedScenes()) {
    Scene scene = loadOrDie(path);
    Render r(scene, 128, 72);
    for (const FilterInfo& f : allFilters()) {
      if (f.family != FilterFamily::Hardware) continue;
      RenderOutput out = r.run(f.name);
      EXPECT_EQ(out.color.width * out.color.height, 128 * 72) << path << " " << f.name;
      EXPECT_EQ(countNonFinite(out.color), 0u) << path << " " << f.name;
    }
  }
}

// Every other filter too (manual, supersample, debug views), as they land.
TEST_F(Gpu, AllFiltersRenderEveryScene) {
  for (const std::string& path : shippedScenes()) {
    Scene scene = loadOrDie(path);
    Render r(scene, 96, 54);
    for (const FilterInfo& f : allFilters()) {
      if (f.family == FilterFamily::Hardware) continue;
      RenderSettings s;
      s.spp = 2;
      RenderOutput out = r.run(f.name, s);
      EXPECT_EQ(countNonFinite(out.color), 0u) << path << " " << f.name;
      EXPECT_EQ(nonFiniteStats(out.stats), 0u) << path << " " << f.name;
    }
  }
}

// hw-nearest on magnify reproduces the texel colours exactly: at the pixels whose centres are
// texel centres (144 x 81: 9 x 9 pixels per texel, texel (i, j)'s centre is pixel (9i+4, 9j+4)),
// and at every pixel at least 0.01 texel away from a texel edge. The ripmap (level (0, 0) when
// magnified) decodes its sRGB bytes itself (texfilter/srgb.glsl): it must be within 1e-5 of the
// sRGB curve at the texel centres, where lavapipe's own decode is up to 2.3e-4 off.
TEST_F(Gpu, HwNearestMagnifyTexelCentres) {
  const int w = 144, h = 81;
  SceneSetup setup;
  ASSERT_NO_FATAL_FAILURE(setUpScene(setup, sourcePath("scenes/magnify.toml"), w, h));
  const std::vector<ImageF>& levels = setup.levels;
  const std::vector<PixelGeometry>& geometry = setup.geometry;
  Render r(setup.scene, w, h);
  for (const char* filter : {"hw-nearest", "hw-bilinear", "nearest", "bilinear", "ripmap"}) {
    RenderOutput out = r.run(filter);
    ASSERT_EQ(out.color.width, w);
    // "Exactly": the 8-bit code of the texel comes back (lavapipe decodes sRGB through its own
    // approximation, e.g. code 64 -> 0.051514 against the curve's 0.051269).
    auto code = [](float linear) { return int(std::lround(linearToSrgb(linear) * 255.0f)); };
    auto sameCode = [&](glm::vec3 a, glm::vec4 b) {
      return code(a.r) == code(b.r) && code(a.g) == code(b.g) && code(a.b) == code(b.b);
    };
    int centres = 0, inside = 0, badCentres = 0, badInside = 0;
    float decodeError = 0.0f;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const PixelGeometry& g = geometry[size_t(y) * w + x];
        ASSERT_TRUE(g.hit) << x << "," << y;
        glm::dvec2 st = g.uv * glm::dvec2(levels[0].width, levels[0].height);
        glm::dvec2 f = st - glm::floor(st);
        glm::vec4 texel = levels[0].at(int(st.x), int(st.y));
        glm::vec3 got = glm::vec3(out.color.at(x, y));
        bool centre = std::abs(f.x - 0.5) < 1e-6 && std::abs(f.y - 0.5) < 1e-6;
        if (centre) {
          ++centres;
          badCentres += !sameCode(got, texel);
          glm::vec3 d = glm::abs(got - glm::vec3(texel));
          decodeError = std::max({decodeError, d.r, d.g, d.b});
        }
        bool nearest = std::string(filter).find("nearest") != std::string::npos;
        if (nearest && std::min({f.x, 1 - f.x, f.y, 1 - f.y}) >= 0.01) {
          ++inside;
          badInside += !sameCode(got, texel);
        }
      }
    std::printf("[magnify] %-12s %d texel-centre pixels, %d wrong; %d inner pixels, %d wrong; max |linear - CPU decode| %.6f\n",
                filter, centres, badCentres, inside, badInside, decodeError);
    bool shaderDecode = std::string(filter) == "ripmap";
    EXPECT_LE(decodeError, shaderDecode ? 1e-5f : 1e-3f) << filter;
    EXPECT_EQ(centres, 16 * 9) << filter;
    EXPECT_EQ(badCentres, 0) << filter << ": texel-centre pixels not exactly the texel colour";
    EXPECT_EQ(badInside, 0) << filter << ": of " << inside << " pixels inside texels";
  }
}

// probe-d2 (4 texels per pixel in x and y, miplevels texture): hw-mip-nearest shows level 2's
// colour on every pixel; the manual filters report D = 2 (stats.y) and show level 2 too.
TEST_F(Gpu, ProbeD2ShowsLevel2) {
  Scene scene = loadOrDie(sourcePath("scenes/probe-d2.toml"));
  TextureData texture;
  std::string error;
  ASSERT_TRUE(buildSceneTexture(texture, scene.texture, error)) << error;
  glm::vec3 level2 = glm::vec3(quantizeTexel(miplevelColor(2), texture.format));
  Render r(scene, scene.width, scene.height);
  struct Expect { const char* filter; bool lod; };
  for (Expect e : {Expect{"hw-mip-nearest", false}, Expect{"hw-trilinear", false}, Expect{"mip-nearest", true},
                   Expect{"trilinear", true}, Expect{"trilinear-lod", true}, Expect{"stf-trilinear", true}}) {
    ASSERT_NE(findFilter(e.filter), nullptr) << e.filter;
    RenderOutput out = r.run(e.filter);
    int wrongColor = 0, wrongLod = 0;
    float worst = 0.0f, worstLod = 0.0f;
    for (size_t i = 0; i < out.color.pixels.size(); ++i) {
      glm::vec3 d = glm::abs(glm::vec3(out.color.pixels[i]) - level2);
      float err = std::max({d.r, d.g, d.b});
      worst = std::max(worst, err);
      wrongColor += err > 1e-5f;
      if (e.lod) {
        float dl = std::abs(out.stats.pixels[i].y - 2.0f);
        worstLod = std::max(worstLod, dl);
        wrongLod += dl > 1e-4f;
      }
    }
    EXPECT_EQ(wrongColor, 0) << e.filter << ": pixels not level 2's colour (max error " << worst << ")";
    EXPECT_EQ(wrongLod, 0) << e.filter << ": pixels with D != 2 (max |D - 2| " << worstLod << ")";
  }
}

// Zero, huge and NaN-prone derivatives (zero uv change, zero-area slivers, huge repeats, the plane
// exactly edge-on, the horizon) give no NaN/Inf pixel for any filter.
TEST_F(Gpu, DegenerateDerivativesStayFinite) {
  std::vector<std::string> scenes;
  for (const auto& entry : fs::directory_iterator(sourcePath("tests/gpu/scenes"))) scenes.push_back(entry.path().string());
  scenes.push_back(sourcePath("scenes/plane.toml")); // the horizon of the shipped plane
  std::sort(scenes.begin(), scenes.end());
  for (const std::string& path : scenes) {
    Scene scene = loadOrDie(path);
    Render r(scene, 96, 96);
    for (const FilterInfo& f : allFilters()) {
      RenderSettings s;
      s.spp = 2;
      for (int derivs : {0, 1}) {
        if (derivs && !f.manual) continue;
        s.derivMode = derivs;
        RenderOutput out = r.run(f.name, s);
        size_t bad = countNonFinite(out.color), badStats = nonFiniteStats(out.stats);
        EXPECT_EQ(bad, 0u) << fs::path(path).filename() << " " << f.name << (derivs ? " coarse" : "") << ": NaN/Inf pixels";
        EXPECT_EQ(badStats, 0u) << fs::path(path).filename() << " " << f.name << ": NaN/Inf stats";
      }
    }
  }
}

// The EWA cost caps are hard: however large the footprint, tf_ewa reads at most TF_EWA_MAX_TEXELS
// (512) texels and tf_ewa_lavapipe visits, hence reads, at most TF_EWA_LAVAPIPE_MAX_TEXELS (16384
// by default; 8 in shaders compiled with -DTF_EWA_LAVAPIPE_MAX_TEXELS=8). The scene's quad repeats
// its uv 1e20 times across 32 pixels: derivatives of ~2e20 texels per pixel (tf_ewa_sanitize
// scales them to 1e8). The stats' x is the texels the shader counted per pixel; the colour is a
// normalised weighted average of the checker's texels (in [0, 1]), so it must lie in [0, 1]: float
// rounding is monotonic, so sum(w c) <= sum(w) for c <= 1; 1e-6 leaves room for the ulps of the
// two-level mix(c0, c1, f).
TEST_F(Gpu, EwaCapsBoundTexelsRead) {
  Scene scene = loadOrDie(sourcePath("tests/gpu/cases/huge-footprint.toml"));
  struct Case { const char* what; int emulation; int cap; const char* shaderDir; };
  for (Case c : {Case{"ewa", 0, 512, nullptr}, Case{"ewa --emulate-lavapipe", tf::kEmulateLavapipe, 16384, nullptr},
                 Case{"ewa --emulate-lavapipe, cap 8", tf::kEmulateLavapipe, 8, TEXFILTER_CAP8_SHADER_DIR}}) {
    // The renderer loads its shaders from TEXFILTER_SHADER_DIR when set (render.cpp).
    if (c.shaderDir) setenv("TEXFILTER_SHADER_DIR", c.shaderDir, 1);
    RenderOutput out;
    {
      Render r(scene, 32, 32);
      RenderSettings s;
      s.emulation = c.emulation;
      out = r.run("ewa", s);
    }
    if (c.shaderDir) unsetenv("TEXFILTER_SHADER_DIR");
    ASSERT_EQ(out.stats.pixels.size(), 32u * 32u) << c.what;
    float most = 0.0f, fewest = 1e30f, outside = 0.0f;
    for (size_t i = 0; i < out.stats.pixels.size(); ++i) {
      float texels = out.stats.pixels[i].x;
      most = std::max(most, texels);
      fewest = std::min(fewest, texels);
      const glm::vec4 p = out.color.pixels[i];
      outside = std::max({outside, -p.r, p.r - 1.0f, -p.g, p.g - 1.0f, -p.b, p.b - 1.0f});
    }
    std::printf("[caps] %-30s texels per pixel %.0f..%.0f (cap %d)\n", c.what, fewest, most, c.cap);
    EXPECT_LE(most, float(c.cap)) << c.what << ": more texels than the cap";
    EXPECT_GE(fewest, 1.0f) << c.what << ": a pixel read nothing (the quad fills the screen)";
    EXPECT_LE(outside, 1e-6f) << c.what << ": a colour outside the texels' range [0, 1]";
    EXPECT_EQ(countNonFinite(out.color), 0u) << c.what;
  }
}

// Two renders of the same case give bit-identical images (colour and stats), from two renderers.
TEST_F(Gpu, RendersAreBitIdentical) {
  struct Case { const char* scene; const char* filter; int spp; };
  for (Case c : {Case{"scenes/plane.toml", "hw-trilinear", 0}, Case{"scenes/tunnel.toml", "hw-aniso16", 0},
                 Case{"scenes/plane.toml", "trilinear", 0}, Case{"scenes/rotated-plane.toml", "ewa", 0},
                 Case{"scenes/plane.toml", "supersample", 4}}) {
    Scene scene = loadOrDie(sourcePath(c.scene));
    RenderSettings s;
    if (c.spp) s.spp = c.spp;
    RenderOutput a, b;
    {
      Render r(scene, 128, 72);
      a = r.run(c.filter, s);
    }
    {
      Render r(scene, 128, 72);
      b = r.run(c.filter, s);
    }
    ASSERT_EQ(a.color.pixels.size(), b.color.pixels.size());
    ASSERT_FALSE(a.color.pixels.empty());
    size_t differ = 0;
    for (size_t i = 0; i < a.color.pixels.size(); ++i)
      differ += std::memcmp(&a.color.pixels[i], &b.color.pixels[i], sizeof(glm::vec4)) != 0 ||
                std::memcmp(&a.stats.pixels[i], &b.stats.pixels[i], sizeof(glm::vec4)) != 0;
    EXPECT_EQ(differ, 0u) << c.scene << " " << c.filter << ": pixels differ between two identical renders";
  }
}

// ---------------------------------------------------------------------------------------------
// Spec bounds (after VK-GL-CTS tcuTexLookupVerifier): per pixel, from the exact uv Jacobian of the
// scene, the LOD range the spec allows (specLodBounds, lodBits 6, also at the 4 neighbours since
// derivatives come from 2x2 quads), then the colour range of trilinear over that LOD range
// (uvwBits 7) from the uploaded texels; hw-trilinear and the manual trilinear must lie within it
// up to kColorEps. Failing pixels are written as a mask (white) over the image (dimmed).
namespace {

constexpr int kLodBits = 6;
constexpr int kUvwBits = 7;
constexpr float kColorEps = 1.0f / 255.0f; // 8-bit texels and fixed-point filtering

struct BoundsResult {
  size_t covered = 0, failing = 0;
  double worst = 0.0;
};

BoundsResult checkBounds(const TextureData& texture, const std::vector<ImageF>& levels,
                         const std::vector<PixelGeometry>& geometry, const ImageF& color, const ImageF& stats, int mipmapPrecisionBits,
                         const std::string& maskPath) {
  BoundsResult result;
  const int w = color.width, h = color.height;
  glm::dvec2 size(levels[0].width, levels[0].height);
  ImageF mask = color;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelGeometry& g = geometry[size_t(y) * w + x];
      glm::vec4& m = mask.at(x, y);
      m = glm::vec4(glm::vec3(m) * 0.3f, 1.0f);
      if (!g.hit) continue;
      glm::dvec2 lod = specLodBounds(g.duvDx, g.duvDy, size, kLodBits);
      bool allNeighbours = true;
      for (glm::ivec2 o : {glm::ivec2(-1, 0), glm::ivec2(1, 0), glm::ivec2(0, -1), glm::ivec2(0, 1)}) {
        int nx = x + o.x, ny = y + o.y;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const PixelGeometry& n = geometry[size_t(ny) * w + nx];
        if (!n.hit) { allNeighbours = false; continue; }
        glm::dvec2 l = specLodBounds(n.duvDx, n.duvDy, size, kLodBits);
        lod = glm::dvec2(std::min(lod.x, l.x), std::max(lod.y, l.y));
      }
      if (!allNeighbours) continue; // at a silhouette the quad's derivatives cross the edge
      // mipmapPrecisionBits: the blend fraction may be snapped to 2^-bits (0: not allowed).
      double snap = mipmapPrecisionBits > 0 ? std::ldexp(1.0, -mipmapPrecisionBits) : 0.0;
      glm::vec4 lo, hi;
      trilinearColorRange(levels, g.uv, lod.x - snap, lod.y + snap, texture.wrap, kUvwBits, lo, hi);
      glm::vec4 c = color.at(x, y);
      double err = 0.0;
      for (int k = 0; k < 3; ++k) err = std::max({err, double(lo[k] - kColorEps - c[k]), double(c[k] - hi[k] - kColorEps)});
      ++result.covered;
      if (err > 0.0 || !std::isfinite(c.r + c.g + c.b)) {
        if (++result.failing <= 3)
          std::printf("[bounds]   pixel (%d, %d): uv (%.6f, %.6f), allowed LOD [%.4f, %.4f], its D %.4f, "
                      "rgb (%.4f %.4f %.4f) outside [%.4f %.4f %.4f] .. [%.4f %.4f %.4f]\n",
                      x, y, g.uv.x, g.uv.y, lod.x, lod.y, stats.at(x, y).y, c.r, c.g, c.b, lo.r, lo.g, lo.b, hi.r, hi.g, hi.b);
        result.worst = std::max(result.worst, err);
        m = glm::vec4(1.0f);
      }
    }
  std::string error;
  EXPECT_TRUE(writeImage(mask, maskPath, error)) << error;
  return result;
}

} // namespace

TEST_F(Gpu, TrilinearWithinSpecBounds) {
  struct Run { const char* filter; int derivs; int precisionBits; };
  const int w = 160, h = 90;
  for (const char* sceneName : {"plane", "rotated-plane"}) {
    SceneSetup setup;
    ASSERT_NO_FATAL_FAILURE(setUpScene(setup, sourcePath(std::string("scenes/") + sceneName + ".toml"), w, h));
    Render r(setup.scene, w, h);
    int deviceBits = int(gDevice->properties.limits.mipmapPrecisionBits);
    for (Run run : {Run{"hw-trilinear", 0, 0}, Run{"hw-trilinear", 0, deviceBits}, Run{"trilinear", 0, 0},
                    Run{"trilinear", 1, 0}}) {
      ASSERT_NE(findFilter(run.filter), nullptr) << run.filter;
      RenderSettings s;
      s.derivMode = run.derivs;
      RenderOutput out = r.run(run.filter, s);
      std::string tag = std::string(sceneName) + "-" + run.filter + (run.derivs ? "-coarse" : "") +
                        (run.precisionBits ? "-mipbits" + std::to_string(run.precisionBits) : "");
      std::string mask = outPath("bounds-" + tag + ".png");
      BoundsResult b = checkBounds(setup.texture, setup.levels, setup.geometry, out.color, out.stats, run.precisionBits, mask);
      std::printf("[bounds] %-40s %zu of %zu pixels outside the spec's colour range (worst by %.5f); mask %s\n",
                  tag.c_str(), b.failing, b.covered, b.worst, mask.c_str());
      EXPECT_GT(b.covered, size_t(w * h / 3)) << tag;
      EXPECT_EQ(b.failing, 0u) << tag << ": pixels outside the spec bounds (mask " << mask << ")";
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The command line's exit codes and error messages (runs the texfilter executable).
namespace {

Command runCli(const std::string& args) { return runTexfilter(args, outPath("cli-output.txt")); }

} // namespace

TEST(Cli, BrokenSceneGivesExit2WithFileLine) {
  std::string path = outPath("broken.toml");
  std::ofstream(path) << "name = \"broken\"\n\n[camera]\nfov_y_deg = 60.0\nzoom = 2.0\n";
  Command c = runCli("render --scene '" + path + "' --filter hw-trilinear --out '" + outPath("broken.png") + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find(path + ":5:"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(outPath("broken.png")));
}

TEST(Cli, UnknownFilterGivesExit2) {
  Command c = runCli("render --scene '" + sourcePath("scenes/plane.toml") + "' --filter no-such-filter --out '" +
                     outPath("unknown.png") + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_NE(c.output.find("no-such-filter"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(outPath("unknown.png")));
}

TEST(Cli, BadOutExtensionGivesExit2AndNoFile) {
  fs::path dir = outPath("badext");
  fs::remove_all(dir);
  fs::create_directories(dir);
  Command c = runCli("render --scene '" + sourcePath("scenes/magnify.toml") + "' --filter hw-nearest --width 32 --height 18 --out '" +
                     (dir / "image.jpg").string() + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_FALSE(folderHasFiles(dir)) << "files left in " << dir;
}

TEST(Cli, RenderIntoMissingFolderGivesExit2AndNoFile) {
  fs::path dir = outPath("nodir");
  fs::remove_all(dir);
  Command c = runCli("render --scene '" + sourcePath("scenes/magnify.toml") + "' --filter hw-nearest --width 32 --height 18 --out '" +
                     (dir / "sub" / "image.png").string() + "'");
  EXPECT_NE(c.code, 0) << c.output;
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_FALSE(folderHasFiles(dir));
}

TEST(Cli, CompareIntoInvalidOutGivesExit2AndNothingHalfWritten) {
  // --out names a regular file: the folder cannot be created.
  std::string file = outPath("not-a-folder");
  std::ofstream(file) << "x";
  Command c = runCli("compare --scene '" + sourcePath("scenes/magnify.toml") + "' --width 32 --height 18 --spp 2 --filters hw-nearest --out '" + file + "'");
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_TRUE(fs::is_regular_file(file));
  // --out inside a read-only folder (skipped as root, who may write anywhere).
  fs::path ro = outPath("readonly");
  fs::remove_all(ro);
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  std::ofstream probe(ro / "probe");
  bool writable = bool(probe);
  probe.close();
  if (!writable) {
    Command d = runCli("compare --scene '" + sourcePath("scenes/magnify.toml") + "' --width 32 --height 18 --spp 2 --filters hw-nearest --out '" + (ro / "out").string() + "'");
    EXPECT_EQ(d.code, 2) << d.output;
    EXPECT_FALSE(folderHasFiles(ro));
  }
  fs::permissions(ro, fs::perms::owner_all);
  fs::remove_all(ro);
}

nlohmann::json readReport(const fs::path& dir) {
  std::ifstream in(dir / "report.json");
  return nlohmann::json::parse(in, nullptr, false);
}

// compare draws pareto.png from its report.json (tools/plot.py compare) and lists it in the report
// and on index.html; report.json marks which filters are manual. Without matplotlib: a warning,
// no picture, exit 0, the numbers still there.
TEST(Cli, ComparePlotsTheParetoFront) {
  fs::path dir = outPath("pareto");
  fs::remove_all(dir);
  std::string args = "compare --scene '" + sourcePath("scenes/plane.toml") +
                     "' --width 64 --height 36 --spp 2 --filters hw-nearest,hw-trilinear,trilinear,ewa --quiet --out '";
  Command c = runCli(args + dir.string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  ImageF pareto;
  std::string error;
  ASSERT_TRUE(readImage(pareto, (dir / "pareto.png").string(), error)) << error;
  float lo = 1.0f, hi = 0.0f;
  for (const glm::vec4& p : pareto.pixels) lo = std::min(lo, p.r), hi = std::max(hi, p.r);
  EXPECT_EQ(pareto.width, 1000); // plot.py: 10 x 6 inches at 100 dpi
  EXPECT_GT(hi - lo, 0.5f) << "pareto.png is blank";
  nlohmann::json report = readReport(dir);
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report["plots"]["status"], "drawn");
  EXPECT_EQ(report["plots"]["files"], nlohmann::json({"pareto.png"}));
  for (const nlohmann::json& f : report["filters"])
    EXPECT_EQ(f["manual"].get<bool>(), f["name"].get<std::string>().rfind("hw-", 0) != 0) << f["name"];
  std::ifstream pageFile(dir / "index.html");
  std::string page((std::istreambuf_iterator<char>(pageFile)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("pareto.png"), std::string::npos) << "index.html does not show pareto.png";

  fs::path fake = fs::path(outPath("no-matplotlib-compare")) / "matplotlib";
  fs::create_directories(fake);
  std::ofstream(fake / "__init__.py") << "raise ImportError('matplotlib made unimportable by the test')\n";
  fs::path bare = outPath("pareto-no-matplotlib");
  fs::remove_all(bare);
  c = runTexfilter(args + bare.string() + "'", outPath("cli-output.txt"), "PYTHONPATH='" + fake.parent_path().string() + "'");
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_NE(c.output.find("python3-matplotlib"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(bare / "pareto.png"));
  EXPECT_EQ(readReport(bare)["plots"]["status"], "skipped");
  EXPECT_TRUE(fs::is_regular_file(bare / "sheet.png"));
}

// EWA's radius follows --pixel-filter (core/pixel_filter.h) unless --ewa-radius overrides it, and
// report.json says which one ran.
TEST(Cli, EwaRadiusFollowsThePixelFilter) {
  auto radius = [](const std::string& options) {
    fs::path dir = outPath("ewa-radius");
    fs::remove_all(dir);
    Command c = runCli("compare --scene '" + sourcePath("scenes/plane.toml") + "' --width 32 --height 18 --spp 1 --filters ewa --quiet " +
                       options + " --out '" + dir.string() + "'");
    EXPECT_EQ(c.code, 0) << c.output;
    nlohmann::json report = readReport(dir);
    return report.is_discarded() ? -1.0 : report["ewa_radius"].get<double>();
  };
  EXPECT_FLOAT_EQ(float(radius("")), 0.70f);
  EXPECT_FLOAT_EQ(float(radius("--pixel-filter gaussian")), 1.13f);
  EXPECT_FLOAT_EQ(float(radius("--pixel-filter gaussian --ewa-radius 0.9")), 0.9f);
}

Device* gpuTestDevice() { return gDevice; }
const std::string& gpuTestDeviceError() { return gDeviceError; }

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new GpuEnvironment);
  return RUN_ALL_TESTS();
}

// ---------------------------------------------------------------------------------------------
// Quality against the ground truth (docs/filters.md, "Twins"), at a reduced size so the suite stays fast;
// the full-size figures are in the README (tools/make-docs.sh).

// The supersampled reference converges: doubling N per axis changes it less each time.
TEST_F(Gpu, SupersampleConverges) {
  Scene scene = loadOrDie(sourcePath("scenes/plane.toml"));
  Render r(scene, 160, 90);
  auto reference = [&](int spp) {
    RenderSettings settings;
    settings.spp = spp;
    return r.run("supersample", settings).color;
  };
  ImageF s8 = reference(8), s16 = reference(16), s32 = reference(32);
  double d8to16 = compareImages(s16, s8).rmse;
  double d16to32 = compareImages(s32, s16).rmse;
  std::printf("[converge] rmse(16x16, 8x8) = %.5f, rmse(32x32, 16x16) = %.5f\n", d8to16, d16to32);
  EXPECT_LT(d16to32, d8to16);
  EXPECT_GT(d8to16, 0.0); // the strata really differ
}

// Away from edges the accumulation truth (supersample) is the one-pass truth (supersample-single):
// both take shared.h's samples at the same uv. Compared where the pixel and its 8 neighbours saw
// geometry in every sample (the truth's stats: 4 spp^2 texels), for both pixel filters. They may
// differ only by rounding: each uv is a float interpolation (the rasterizer's, or the one-pass
// truth's barycentrics) of magnitude up to 80 x 512 texels on plane, whose float ulp there is
// 2^-8 texel (allow 4), and the sampler snaps coordinates to 2^-subTexelPrecisionBits texel;
// times the largest step between neighbouring texels (checker: light 1 to dark, < 1). Compared from
// row 50 down (the horizon is at row 42.8: 7 px below it the plane is nearer than about 10 units):
// toward the horizon the one-pass truth's barycentrics are a quotient by a sum that goes to 0, so
// their rounding grows past a few ulps (its worst pixels, 2 to 3 rows below the horizon).
TEST_F(Gpu, SupersampleIsTheOnePassTruthAwayFromEdges) {
  Scene scene = loadOrDie(sourcePath("scenes/plane.toml"));
  const int w = 160, h = 90;
  Render r(scene, w, h);
  const double bound = 4.0 * std::ldexp(1.0, -8) + std::ldexp(1.0, -int(gDevice->properties.limits.subTexelPrecisionBits));
  for (int filter : {tf::kPixelFilterBox, tf::kPixelFilterGaussian}) {
    RenderSettings s;
    s.spp = 4;
    s.pixelFilter = filter;
    RenderOutput accumulated = r.run("supersample", s), single = r.run("supersample-single", s);
    ASSERT_EQ(accumulated.color.pixels.size(), size_t(w * h));
    const float full = 4.0f * float(s.spp * s.spp);
    size_t compared = 0;
    double worst = 0.0;
    int worstX = -1, worstY = -1;
    for (int y = 50; y + 1 < h; ++y)
      for (int x = 1; x + 1 < w; ++x) {
        bool inside = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) inside = inside && std::fabs(accumulated.stats.at(x + dx, y + dy).x - full) < 1e-3f;
        if (!inside) continue;
        glm::vec4 d = glm::abs(accumulated.color.at(x, y) - single.color.at(x, y));
        double e = std::max({d.r, d.g, d.b});
        if (e > worst) { worst = e; worstX = x; worstY = y; }
        ++compared;
      }
    std::printf("[one-pass] pixel filter %d: %zu pixels away from edges, max |supersample - supersample-single| %.6f "
                "at %d,%d (bound %.4f)\n", filter, compared, worst, worstX, worstY, bound);
    EXPECT_GT(compared, size_t(w * (h - 51) * 9 / 10));
    EXPECT_LE(worst, bound);
  }
}

// --pixel-filter gaussian (radius 1.5 px, sigma 0.5 px) is a wider, smoother pixel filter than the
// box: its reference has less total variation (sum of |differences| between neighbours).
TEST_F(Gpu, GaussianReferenceIsSmootherThanBox) {
  Scene scene = loadOrDie(sourcePath("scenes/plane.toml"));
  Render r(scene, 160, 90);
  auto variation = [](const ImageF& image) {
    double sum = 0.0;
    for (int y = 0; y + 1 < image.height; ++y)
      for (int x = 0; x + 1 < image.width; ++x)
        for (int c = 0; c < 3; ++c)
          sum += std::fabs(image.at(x + 1, y)[c] - image.at(x, y)[c]) + std::fabs(image.at(x, y + 1)[c] - image.at(x, y)[c]);
    return sum;
  };
  RenderSettings settings;
  settings.spp = 16;
  double box = variation(r.run("supersample", settings).color);
  settings.pixelFilter = tf::kPixelFilterGaussian;
  ImageF gaussian = r.run("supersample", settings).color;
  EXPECT_EQ(countNonFinite(gaussian), 0u);
  std::printf("[pixel filter] total variation: box %.1f, gaussian %.1f\n", box, variation(gaussian));
  EXPECT_LT(variation(gaussian), 0.9 * box);
}

// ewa beats hw-trilinear and is at least as close to the truth as lavapipe's own anisotropic
// filter on plane and tunnel; the ripmap beats hw-trilinear on the axis-aligned plane.
TEST_F(Gpu, AnisotropicFiltersBeatTrilinear) {
  for (const char* sceneName : {"plane", "tunnel"}) {
    Scene scene = loadOrDie(sourcePath(std::string("scenes/") + sceneName + ".toml"));
    Render r(scene, 320, 180);
    ImageF truth = r.run("supersample").color;
    auto rmse = [&](const char* filter) { return compareImages(r.run(filter).color, truth).rmse; };
    double trilinear = rmse("hw-trilinear"), aniso = rmse("hw-aniso16"), ewa = rmse("ewa"), ripmap = rmse("ripmap");
    std::printf("[quality] %-7s rmse: hw-trilinear %.4f  hw-aniso16 %.4f  ewa %.4f  ripmap %.4f\n", sceneName,
                trilinear, aniso, ewa, ripmap);
    EXPECT_LT(ewa, trilinear) << sceneName;
    EXPECT_LE(ewa, aniso) << sceneName;
    if (std::string(sceneName) == "plane") {
      EXPECT_LT(ripmap, trilinear);
    }
  }
}

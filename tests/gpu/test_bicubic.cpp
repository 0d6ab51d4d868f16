// test_bicubic.cpp — the bicubic filters (texfilter/bicubic.glsl) on the GPU against answers that
// hold on any driver: the 16-texelFetch forms against the CPU reference (host/core/
// reference_bicubic.h) at each pixel's exact uv; the bilinear-tap forms against the 16-tap ones
// within the sampler's rounding; bicubic-bspline against OpenImageIO's TextureSystem
// (InterpBicubic, a B-spline too) as a CPU peer; a linear ramp and a constant reproduced.
#include "core/reference_bicubic.h"
#include "gpu_fixture.h"
#include "shared.h"

#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <cmath>
#include <cstdio>

namespace {

// Largest per-channel (RGB) |a - b| over the pixels where `use` holds.
template <class Use> float maxDifference(const ImageF& a, const ImageF& b, Use use) {
  float worst = 0.0f;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!use(x, y)) continue;
      glm::vec3 d = glm::abs(glm::vec3(a.at(x, y)) - glm::vec3(b.at(x, y)));
      worst = std::max({worst, d.r, d.g, d.b});
    }
  return worst;
}

// A w x h image holding, at each pixel with a hit, f(uv) of the exact uv (black elsewhere).
template <class F> ImageF atExactUv(const std::vector<PixelGeometry>& geometry, int w, int h, F f) {
  ImageF image = makeImage(w, h, glm::vec4(0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelGeometry& g = geometry[size_t(y) * w + x];
      if (g.hit) image.at(x, y) = f(glm::vec2(g.uv));
    }
  return image;
}

// OpenImageIO's TextureSystem, bicubic (B-spline) on level 0 of `image` written as a float EXR.
ImageF oiioBicubic(const ImageF& image, const std::vector<PixelGeometry>& geometry, int w, int h) {
  std::string path = outPath("bicubic-level0.exr");
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) && out->close());
  OIIO::TextureSystem* ts = OIIO::TextureSystem::create(false);
  OIIO::TextureOpt opt;
  opt.interpmode = OIIO::TextureOpt::InterpBicubic;
  opt.mipmode = OIIO::TextureOpt::MipModeNoMIP;
  opt.swrap = opt.twrap = OIIO::TextureOpt::WrapClamp; // magnify's wrap
  OIIO::ustring name(path);
  ImageF result = atExactUv(geometry, w, h, [&](glm::vec2 uv) {
    float rgba[4] = {0, 0, 0, 0};
    EXPECT_TRUE(ts->texture(name, opt, uv.x, uv.y, 0, 0, 0, 0, 4, rgba)) << ts->geterror();
    return glm::vec4(rgba[0], rgba[1], rgba[2], rgba[3]);
  });
  OIIO::TextureSystem::destroy(ts);
  return result;
}

} // namespace

// magnify (16 x 9 texels of the 255/64 checker, 20 x 20 pixels each at 320 x 180).
TEST_F(Gpu, BicubicMagnify) {
  const int w = 320, h = 180;
  SceneSetup setup;
  ASSERT_NO_FATAL_FAILURE(setUpScene(setup, sourcePath("scenes/magnify.toml"), w, h));
  const ImageF& level0 = setup.levels[0];
  const WrapMode wrap = setup.scene.texture.wrap;
  Render r(setup.scene, w, h);
  ImageF exact = r.run("bicubic-exact").color, bspline = r.run("bicubic-bspline").color;
  ImageF crExact = r.run("bicubic-catmull-rom-exact").color, cr = r.run("bicubic-catmull-rom").color;
  ImageF smart = r.run("smart-bicubic").color;
  for (const ImageF* image : {&exact, &bspline, &crExact, &cr, &smart}) ASSERT_EQ(countNonFinite(*image), 0u);
  auto all = [](int, int) { return true; };

  // The 16-texelFetch forms are the formula: against the CPU reference at the exact uv, within the
  // driver's sRGB decode (up to 2.3e-4 off the curve on lavapipe) times the weights' absolute sum
  // (1 for the B-spline, at most 1.5625 for Catmull-Rom), rounded up to 1e-3.
  ImageF refB = atExactUv(setup.geometry, w, h, [&](glm::vec2 uv) { return referenceBicubic(level0, uv, wrap, kCubicBspline); });
  ImageF refC = atExactUv(setup.geometry, w, h, [&](glm::vec2 uv) { return referenceBicubic(level0, uv, wrap, kCubicCatmullRom); });
  float exactVsRef = maxDifference(exact, refB, all), crExactVsRef = maxDifference(crExact, refC, all);
  // smart-bicubic magnifies everywhere on magnify (D < 0): the B-spline, from the same 4 taps.
  float smartVsBspline = maxDifference(smart, bspline, all);

  // The tap forms differ from the exact ones only by the sampler's rounding of the tap coordinates
  // (lavapipe: 8 sub-texel bits): at most 1/255 for the B-spline (the target), and for
  // Catmull-Rom, whose weights' absolute sum is up to 1.5625, 2/255.
  float bsplineVsExact = maxDifference(bspline, exact, all), crVsExact = maxDifference(cr, crExact, all);

  // OpenImageIO's bicubic (B-spline weights) on the same texels, as a CPU peer.
  ImageF oiio = oiioBicubic(level0, setup.geometry, w, h);
  float bsplineVsOiio = maxDifference(bspline, oiio, all);

  std::printf("[bicubic magnify %dx%d] max |GPU - CPU reference|: bicubic-exact %.6f, bicubic-catmull-rom-exact %.6f\n", w, h,
              exactVsRef, crExactVsRef);
  std::printf("[bicubic magnify] max |taps - exact|: bicubic-bspline %.6f (%.3f/255), bicubic-catmull-rom %.6f (%.3f/255)\n",
              bsplineVsExact, bsplineVsExact * 255.0f, crVsExact, crVsExact * 255.0f);
  std::printf("[bicubic magnify] max |bicubic-bspline - OIIO InterpBicubic| %.6f (%.3f/255); max |smart - bspline| %.6f\n",
              bsplineVsOiio, bsplineVsOiio * 255.0f, smartVsBspline);
  EXPECT_LE(exactVsRef, 1e-3f);
  EXPECT_LE(crExactVsRef, 1e-3f);
  EXPECT_LE(bsplineVsExact, 1.0f / 255.0f);
  EXPECT_LE(crVsExact, 2.0f / 255.0f);
  EXPECT_LE(bsplineVsOiio, 2.0f / 255.0f);
  EXPECT_EQ(smartVsBspline, 0.0f);
  // Not vacuous: Catmull-Rom overshoots the checker's edges (negative lobes), the B-spline not.
  float lo = 1.0f, hi = 0.0f;
  for (const glm::vec4& p : crExact.pixels) lo = std::min(lo, p.r), hi = std::max(hi, p.r);
  EXPECT_LT(lo, srgbToLinear(64.0f / 255.0f) - 0.01f);
  EXPECT_GT(hi, 1.01f);
}

// Known answers on a 16 x 16 UNORM ramp (codes linear in x and y, a constant third channel):
// every bicubic form reproduces the ramp wherever its 4 x 4 footprint is inside the texture, and
// every filter (hw-bilinear too) the constant.
TEST_F(Gpu, BicubicRampAndConstant) {
  const int w = 320, h = 180;
  SceneSetup setup;
  ASSERT_NO_FATAL_FAILURE(setUpScene(setup, sourcePath("scenes/magnify.toml"), w, h));
  // R = (60 + 8 x) / 255, G = (40 + 8 y) / 255, B = 128 / 255, A = 1.
  std::string path = outPath("bicubic-ramp.png");
  std::vector<unsigned char> codes(16 * 16 * 4);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = &codes[size_t(y * 16 + x) * 4];
      p[0] = (unsigned char)(60 + 8 * x), p[1] = (unsigned char)(40 + 8 * y), p[2] = 128, p[3] = 255;
    }
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, OIIO::ImageSpec(16, 16, 4, OIIO::TypeDesc::UINT8)) &&
              out->write_image(OIIO::TypeDesc::UINT8, codes.data()) && out->close());
  Scene scene = setup.scene;
  scene.texture.kind = TextureKind::File;
  scene.texture.path = path;
  scene.texture.srgb = false;
  scene.textures = {scene.texture}; // a loaded scene draws from its texture list (core/scene.h)
  Render r(scene, w, h);
  for (const char* filter : {"bicubic-exact", "bicubic-bspline", "bicubic-catmull-rom", "bicubic-catmull-rom-exact", "smart-bicubic",
                             "hw-bilinear"}) {
    ImageF image = r.run(filter).color;
    ASSERT_EQ(image.width, w);
    bool cubic = std::string(filter) != "hw-bilinear";
    float rampError = 0.0f, constantError = 0.0f;
    int inside = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const PixelGeometry& g = setup.geometry[size_t(y) * w + x];
        glm::dvec2 st = g.uv * 16.0 - 0.5; // texel space, centres at integers
        constantError = std::max(constantError, std::abs(image.at(x, y).b - 128.0f / 255.0f));
        if (!(st.x >= 1.0 && st.x < 14.0 && st.y >= 1.0 && st.y < 14.0)) continue;
        ++inside;
        glm::vec2 want(float((60.0 + 8.0 * st.x) / 255.0), float((40.0 + 8.0 * st.y) / 255.0));
        glm::vec2 d = glm::abs(glm::vec2(image.at(x, y)) - want);
        rampError = std::max({rampError, d.x, d.y});
      }
    std::printf("[bicubic ramp] %-26s ramp max error %.7f over %d pixels, constant max error %.7f\n", filter, rampError, inside,
                constantError);
    // The texelFetch forms are exact up to float rounding. Each bilinear tap of the tap forms is
    // off by the sampler's rounding: its coordinate within 2^-9 texel (8 sub-texel bits), i.e.
    // 8/255 x 2^-9 = 6.1e-5 on this slope, and its result, which lavapipe computes in 8-bit fixed
    // point for UNORM8 formats, within half an 8-bit step (1/510); times the weights' absolute
    // sum: 1 for the B-spline, up to 1.5625 for Catmull-Rom.
    bool taps = std::string(filter) == "bicubic-bspline" || std::string(filter) == "bicubic-catmull-rom" ||
                std::string(filter) == "smart-bicubic";
    float weightSum = std::string(filter) == "bicubic-catmull-rom" ? 1.5625f : 1.0f;
    float tapBound = weightSum * (0.5f / 255.0f + 8.0f / 255.0f / 512.0f);
    EXPECT_GT(inside, 0);
    if (cubic) {
      EXPECT_LE(rampError, taps ? tapBound : 1e-5f) << filter;
    }
    EXPECT_LE(constantError, 1e-5f) << filter;
  }
}

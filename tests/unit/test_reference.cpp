// test_reference.cpp — the CPU reference of the classic filters against values computed by hand.
#include "core/reference.h"
#include "core/textures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

constexpr float kSize = 256.0f;
const glm::vec2 kTex(kSize, kSize);

// A w x h image whose texel (x, y) holds (x, y, x + 10 y, 1).
ImageF makeRamp(int w, int h) {
  ImageF image = makeImage(w, h, glm::vec4(0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = glm::vec4(float(x), float(y), float(x + 10 * y), 1.0f);
  return image;
}

// A mip chain of solid levels: level k has the value k in every channel.
std::vector<ImageF> makeSolidChain(int size) {
  std::vector<ImageF> levels;
  for (int k = 0; size >> k >= 1; ++k) levels.push_back(makeImage(size >> k, size >> k, glm::vec4(float(k))));
  return levels;
}

void expectVecNear(glm::vec4 a, glm::vec4 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
  EXPECT_NEAR(a.w, b.w, tol);
}

} // namespace

TEST(ReferenceLod, FourTexelsPerPixelGivesTwoExactly) {
  EXPECT_EQ(referenceLod({4.0f / kSize, 0.0f}, {0.0f, 4.0f / kSize}, kTex), 2.0f);
  EXPECT_EQ(referenceLod({0.0f, 4.0f / kSize}, {4.0f / kSize, 0.0f}, kTex), 2.0f);
  EXPECT_EQ(referenceLodLavapipe({4.0f / kSize, 0.0f}, {0.0f, 4.0f / kSize}, kTex), 2.0f);
  EXPECT_EQ(referenceLodMaxComponent({4.0f / kSize, 0.0f}, {0.0f, 4.0f / kSize}, kTex), 2.0f);
}

TEST(ReferenceLod, ThreeTexelsGivesLog2Of3) {
  float d = referenceLod({3.0f / kSize, 0.0f}, {0.0f, 1.0f / kSize}, kTex);
  EXPECT_NEAR(d, 1.585f, 1e-3f);
  EXPECT_NEAR(d, std::log2(3.0f), 1e-6f);
}

TEST(ReferenceLod, UsesTheLongerEuclideanAxis) {
  // dx = (3, 4) texels: |dx| = 5; dy = (1, 0): L = 5.
  EXPECT_NEAR(referenceLod({3.0f / kSize, 4.0f / kSize}, {1.0f / kSize, 0.0f}, kTex), std::log2(5.0f), 1e-6f);
  // Non-square texture: du in texels of width, dv in texels of height.
  EXPECT_NEAR(referenceLod({2.0f / 512.0f, 0.0f}, {0.0f, 8.0f / 128.0f}, {512.0f, 128.0f}), 3.0f, 1e-6f);
  // Max component is the spec's lower bound: on a diagonal it is log2(sqrt 2) below.
  EXPECT_NEAR(referenceLodMaxComponent({4.0f / kSize, 4.0f / kSize}, {0.0f, 0.0f}, kTex), 2.0f, 1e-6f);
  EXPECT_NEAR(referenceLod({4.0f / kSize, 4.0f / kSize}, {0.0f, 0.0f}, kTex), 2.5f, 1e-6f);
}

TEST(ReferenceLod, DegenerateDerivativesAreFinite) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const glm::vec2 cases[][2] = {
      {{0.0f, 0.0f}, {0.0f, 0.0f}},     {{nan, nan}, {nan, nan}},   {{inf, 0.0f}, {0.0f, -inf}},
      {{1e30f, 1e30f}, {1e30f, 1e30f}}, {{nan, 1.0f}, {inf, nan}},  {{1e-30f, 0.0f}, {0.0f, 1e-30f}},
  };
  for (const auto& c : cases) {
    for (float d : {referenceLod(c[0], c[1], kTex), referenceLodLavapipe(c[0], c[1], kTex),
                    referenceLodMaxComponent(c[0], c[1], kTex), referenceLodAniso(c[0], c[1], kTex, 16.0f),
                    referenceAnisotropy(c[0], c[1], kTex)}) {
      EXPECT_TRUE(std::isfinite(d)) << d;
    }
  }
  EXPECT_EQ(referenceLod({0.0f, 0.0f}, {0.0f, 0.0f}, kTex), kReferenceLodMin);
  EXPECT_EQ(referenceLod({nan, nan}, {nan, nan}, kTex), kReferenceLodMin); // NaN = no footprint
  EXPECT_EQ(referenceLod({inf, 0.0f}, {0.0f, 0.0f}, kTex), kReferenceLodMax);
  EXPECT_EQ(referenceAnisotropy({0.0f, 0.0f}, {0.0f, 0.0f}, kTex), 1.0f);
}

TEST(ReferenceLod, AnisoClampsTheEccentricity) {
  // Footprint 16 x 2 texels: ratio 8.
  glm::vec2 dx(16.0f / kSize, 0.0f), dy(0.0f, 2.0f / kSize);
  float eta = 0.0f;
  EXPECT_NEAR(referenceAnisotropy(dx, dy, kTex), 8.0f, 1e-5f);
  EXPECT_NEAR(referenceLodAniso(dx, dy, kTex, 16.0f, &eta), 1.0f, 1e-6f); // log2(16 / 8) = log2 rho_min
  EXPECT_NEAR(eta, 8.0f, 1e-5f);
  EXPECT_NEAR(referenceLodAniso(dx, dy, kTex, 4.0f, &eta), 2.0f, 1e-6f); // eta = 4: log2(16 / 4)
  EXPECT_NEAR(eta, 4.0f, 1e-5f);
  EXPECT_NEAR(referenceLodAniso(dx, dy, kTex, 1.0f, &eta), 4.0f, 1e-6f); // isotropic: log2 rho_max
  EXPECT_NEAR(eta, 1.0f, 1e-6f);
  // A line footprint (rho_min = 0): eta = max_aniso.
  EXPECT_NEAR(referenceLodAniso(dx, {0.0f, 0.0f}, kTex, 16.0f, &eta), 0.0f, 1e-6f);
  EXPECT_NEAR(eta, 16.0f, 1e-5f);
}

TEST(ReferenceLod, LavapipeLog2IsPiecewiseLinear) {
  EXPECT_EQ(referenceFastLog2(1.0f), 0.0f);
  EXPECT_EQ(referenceFastLog2(8.0f), 3.0f);
  EXPECT_EQ(referenceFastLog2(0.25f), -2.0f);
  EXPECT_EQ(referenceFastLog2(1.5f), 0.5f);
  EXPECT_EQ(referenceFastLog2(12.0f), 3.5f);
  // At most 0.086 below log2 (0.043 LOD after halving), never above.
  for (float x = 1.0f; x < 64.0f; x *= 1.01f) {
    float err = std::log2(x) - referenceFastLog2(x);
    EXPECT_GE(err, -1e-6f);
    EXPECT_LE(err, 0.0861f);
  }
  // L = 3: 0.5 * fastLog2(9) = 0.5 * (3 + 0.125).
  EXPECT_NEAR(referenceLodLavapipe({3.0f / kSize, 0.0f}, {0.0f, 0.0f}, kTex), 1.5625f, 1e-6f);
}

TEST(ReferenceLod, BiasClampAndQuantize) {
  EXPECT_EQ(referenceLodBiasClamp(1.25f, 0.5f, 0.0f, 8.0f), 1.75f);
  EXPECT_EQ(referenceLodBiasClamp(1.25f, -3.0f, 0.0f, 8.0f), 0.0f);
  EXPECT_EQ(referenceLodBiasClamp(7.5f, 1.0f, 0.0f, 8.0f), 8.0f);
  EXPECT_EQ(referenceLodQuantize(2.3f, 0), 2.3f);
  EXPECT_EQ(referenceLodQuantize(2.3f, 4), 2.25f); // floor(0.3 * 16) / 16 = 4 / 16
  EXPECT_EQ(referenceLodQuantize(2.99f, 4), 2.9375f);
  EXPECT_EQ(referenceLodQuantize(-0.3f, 4), -0.3125f); // -1 + floor(0.7 * 16) / 16
}

TEST(ReferenceWrap, Repeat) {
  EXPECT_EQ(referenceWrap(0, 4, WrapMode::Repeat), 0);
  EXPECT_EQ(referenceWrap(5, 4, WrapMode::Repeat), 1);
  EXPECT_EQ(referenceWrap(-1, 4, WrapMode::Repeat), 3);
  EXPECT_EQ(referenceWrap(-4, 4, WrapMode::Repeat), 0);
  EXPECT_EQ(referenceWrap(-5, 4, WrapMode::Repeat), 3);
}

TEST(ReferenceWrap, Clamp) {
  EXPECT_EQ(referenceWrap(-7, 4, WrapMode::Clamp), 0);
  EXPECT_EQ(referenceWrap(2, 4, WrapMode::Clamp), 2);
  EXPECT_EQ(referenceWrap(9, 4, WrapMode::Clamp), 3);
}

TEST(ReferenceWrap, MirroredRepeat) {
  // n = 4: ... 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
  const int expected[] = {1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
  for (int k = 0; k < 12; ++k) EXPECT_EQ(referenceWrap(k - 2, 4, WrapMode::Mirror), expected[k]) << "i = " << k - 2;
  EXPECT_EQ(referenceWrap(0, 1, WrapMode::Mirror), 0);
  EXPECT_EQ(referenceWrap(-3, 1, WrapMode::Mirror), 0);
}

TEST(ReferenceBilinear, TexelCentreReturnsThatTexel) {
  ImageF image = makeRamp(8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      glm::vec2 uv((x + 0.5f) / 8.0f, (y + 0.5f) / 4.0f);
      EXPECT_EQ(referenceBilinear(image, uv, WrapMode::Repeat), image.at(x, y));
      EXPECT_EQ(referenceNearest(image, uv, WrapMode::Repeat), image.at(x, y));
    }
}

TEST(ReferenceBilinear, MidpointIsTheMean) {
  ImageF image = makeRamp(8, 4);
  // Between texels (2, 1) and (3, 1), and between (2, 1) and (2, 2), and the four.
  expectVecNear(referenceBilinear(image, {3.0f / 8.0f, 1.5f / 4.0f}, WrapMode::Clamp),
                0.5f * (image.at(2, 1) + image.at(3, 1)), 1e-6f);
  expectVecNear(referenceBilinear(image, {2.5f / 8.0f, 2.0f / 4.0f}, WrapMode::Clamp),
                0.5f * (image.at(2, 1) + image.at(2, 2)), 1e-6f);
  expectVecNear(referenceBilinear(image, {3.0f / 8.0f, 2.0f / 4.0f}, WrapMode::Clamp),
                0.25f * (image.at(2, 1) + image.at(3, 1) + image.at(2, 2) + image.at(3, 2)), 1e-6f);
}

TEST(ReferenceBilinear, WrapsAtTheEdges) {
  ImageF image = makeRamp(4, 4);
  // uv.x = 0 lies between texel -1 and texel 0: repeat mixes 3 and 0, clamp/mirror give 0.
  glm::vec2 uv(0.0f, 0.5f / 4.0f);
  EXPECT_NEAR(referenceBilinear(image, uv, WrapMode::Repeat).x, 1.5f, 1e-6f);
  EXPECT_NEAR(referenceBilinear(image, uv, WrapMode::Clamp).x, 0.0f, 1e-6f);
  EXPECT_NEAR(referenceBilinear(image, uv, WrapMode::Mirror).x, 0.0f, 1e-6f);
  // Nearest at uv.x = -0.1 (texel -1 when n = 4 -> -0.4 -> floor -1).
  EXPECT_EQ(referenceNearest(image, {-0.1f, 0.1f}, WrapMode::Repeat).x, 3.0f);
  EXPECT_EQ(referenceNearest(image, {-0.1f, 0.1f}, WrapMode::Mirror).x, 0.0f);
  EXPECT_EQ(referenceNearest(image, {1.3f, 0.1f}, WrapMode::Clamp).x, 3.0f);
}

TEST(ReferenceBilinear, NonFiniteUvIsSafe) {
  ImageF image = makeRamp(4, 4);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (WrapMode w : {WrapMode::Repeat, WrapMode::Clamp, WrapMode::Mirror}) {
    glm::vec4 a = referenceBilinear(image, {nan, inf}, w);
    glm::vec4 b = referenceNearest(image, {-inf, nan}, w);
    EXPECT_TRUE(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y));
  }
}

TEST(ReferenceMip, NearestLevelRounding) {
  EXPECT_EQ(referenceMipLevelNearest(-3.0f, 9), 0);
  EXPECT_EQ(referenceMipLevelNearest(0.0f, 9), 0);
  EXPECT_EQ(referenceMipLevelNearest(0.5f, 9), 0); // ceil(1.0) - 1: half rounds down
  EXPECT_EQ(referenceMipLevelNearest(0.51f, 9), 1);
  EXPECT_EQ(referenceMipLevelNearest(1.49f, 9), 1);
  EXPECT_EQ(referenceMipLevelNearest(1.5f, 9), 1);
  EXPECT_EQ(referenceMipLevelNearest(1.51f, 9), 2);
  EXPECT_EQ(referenceMipLevelNearest(7.9f, 9), 8);
  EXPECT_EQ(referenceMipLevelNearest(30.0f, 9), 8); // clamped to the last level
  EXPECT_EQ(referenceMipLevelNearest(std::numeric_limits<float>::quiet_NaN(), 9), 0);
  std::vector<ImageF> chain = makeSolidChain(16);
  EXPECT_EQ(referenceMipNearest(chain, {0.3f, 0.7f}, 2.6f, WrapMode::Repeat).x, 3.0f);
}

TEST(ReferenceTrilinear, BlendAtOneAndAHalfIsTheMeanOfTwoLevels) {
  std::vector<ImageF> chain;
  for (int n = 16; n >= 1; n /= 2) chain.push_back(makeRamp(n, n)); // distinct content per level
  glm::vec2 uv(0.37f, 0.61f);
  glm::vec4 l1 = referenceBilinear(chain[1], uv, WrapMode::Repeat);
  glm::vec4 l2 = referenceBilinear(chain[2], uv, WrapMode::Repeat);
  expectVecNear(referenceTrilinear(chain, uv, 1.5f, WrapMode::Repeat), 0.5f * (l1 + l2), 1e-5f);
  // Via derivatives: L = 2^1.5 texels.
  float l = std::exp2(1.5f) / 16.0f;
  expectVecNear(referenceTrilinear(chain, uv, glm::vec2(l, 0.0f), glm::vec2(0.0f, l), WrapMode::Repeat),
                0.5f * (l1 + l2), 1e-4f);
}

TEST(ReferenceTrilinear, MagnificationAndLastLevel) {
  std::vector<ImageF> chain = makeSolidChain(16); // levels 0..4 hold 0..4
  glm::vec2 uv(0.4f, 0.2f);
  EXPECT_EQ(referenceTrilinear(chain, uv, -1.0f, WrapMode::Repeat).x, 0.0f);
  EXPECT_EQ(referenceTrilinear(chain, uv, 0.0f, WrapMode::Repeat).x, 0.0f);
  EXPECT_NEAR(referenceTrilinear(chain, uv, 0.25f, WrapMode::Repeat).x, 0.25f, 1e-6f);
  EXPECT_NEAR(referenceTrilinear(chain, uv, 3.75f, WrapMode::Repeat).x, 3.75f, 1e-6f);
  EXPECT_EQ(referenceTrilinear(chain, uv, 4.0f, WrapMode::Repeat).x, 4.0f);
  EXPECT_EQ(referenceTrilinear(chain, uv, 12.0f, WrapMode::Repeat).x, 4.0f);
  EXPECT_EQ(referenceTrilinear(chain, uv, std::numeric_limits<float>::quiet_NaN(), WrapMode::Repeat).x, 0.0f);
  // 4-bit fraction: 2.3 -> 2.25.
  EXPECT_NEAR(referenceTrilinear(chain, uv, 2.3f, WrapMode::Repeat, 4).x, 2.25f, 1e-6f);
}

TEST(ReferenceBarycentric, ClosedForm) {
  glm::vec2 a(0.0f, 0.0f), b(4.0f, 0.0f), c(0.0f, 2.0f);
  glm::vec3 w = referenceBarycentric(a, a, b, c);
  EXPECT_NEAR(w.x, 1.0f, 1e-6f);
  EXPECT_NEAR(w.y, 0.0f, 1e-6f);
  w = referenceBarycentric({1.0f, 0.5f}, a, b, c);
  EXPECT_NEAR(w.x, 0.5f, 1e-6f);
  EXPECT_NEAR(w.y, 0.25f, 1e-6f);
  EXPECT_NEAR(w.z, 0.25f, 1e-6f);
  // Clockwise winding gives the same weights.
  glm::vec3 v = referenceBarycentric({1.0f, 0.5f}, a, c, b);
  EXPECT_NEAR(v.y, 0.25f, 1e-6f);
  EXPECT_NEAR(v.z, 0.25f, 1e-6f);
  // Degenerate: centroid weights.
  glm::vec3 d = referenceBarycentric({1.0f, 1.0f}, a, b, {8.0f, 0.0f});
  EXPECT_NEAR(d.x, 1.0f / 3.0f, 1e-6f);
  glm::vec3 n = referenceBarycentric({1.0f, 1.0f}, a, a, a);
  EXPECT_TRUE(std::isfinite(n.x + n.y + n.z));
}

TEST(ReferenceBarycentric, PerspectiveWeights) {
  // Equal w: unchanged. Vertex a twice as far (w = 2): its weight halves before normalizing.
  glm::vec3 s(0.5f, 0.25f, 0.25f);
  glm::vec3 same = referencePerspectiveWeights(s, glm::vec3(0.5f));
  EXPECT_NEAR(same.x, 0.5f, 1e-6f);
  glm::vec3 p = referencePerspectiveWeights(s, glm::vec3(0.5f, 1.0f, 1.0f));
  EXPECT_NEAR(p.x, 0.25f / 0.75f, 1e-6f);
  EXPECT_NEAR(p.x + p.y + p.z, 1.0f, 1e-6f);
  glm::vec3 z = referencePerspectiveWeights(s, glm::vec3(0.0f));
  EXPECT_EQ(z, s);
}

// A w x h image whose texel (x, y) holds (x^2, y, 0, 1): not linear along x, so ripmap levels differ.
ImageF makeSquares(int w, int h) {
  ImageF image = makeImage(w, h, glm::vec4(0.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = glm::vec4(float(x * x), float(y), 0.0f, 1.0f);
  return image;
}

TEST(ReferenceRipmap, LevelFromTheExtentAlongEachAxis) {
  // 16 x 8 texels: 2 texels along u (x level 1), 1 along v (y level 0); 8 along v: y level 3
  EXPECT_EQ(referenceRipmapLevel({2.0f / 16.0f, 0.0f}, {0.0f, 1.0f / 8.0f}, {16, 8}), glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(referenceRipmapLevel({0.0f, -8.0f / 8.0f}, {0.5f / 16.0f, 0.0f}, {16, 8}), glm::vec2(0.0f, 3.0f));
  // beyond the last level of each axis: clamped to floor(log2 size)
  EXPECT_EQ(referenceRipmapLevel({100.0f, 0.0f}, {0.0f, 100.0f}, {16, 8}), glm::vec2(4.0f, 3.0f));
  // NaN: level 0
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(referenceRipmapLevel({nan, nan}, {nan, nan}, {16, 8}), glm::vec2(0.0f, 0.0f));
}

TEST(ReferenceRipmap, ExactLevelIsBilinearOnThatLevel) {
  const Ripmap rip = buildRipmap(makeSquares(16, 8));
  // x level 1: texel 3 of the 8-wide level holds the mean of x = 6 and 7: (36 + 49) / 2
  glm::vec2 level;
  int texels = 0;
  const glm::vec4 c = referenceRipmap(rip, {3.5f / 8.0f, 2.5f / 8.0f}, {2.0f / 16.0f, 0.0f}, {0.0f, 1.0f / 8.0f},
                                      WrapMode::Clamp, &level, &texels);
  EXPECT_EQ(level, glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(texels, 4);
  expectVecNear(c, glm::vec4(42.5f, 2.0f, 0.0f, 1.0f), 1e-5f);
}

TEST(ReferenceRipmap, HalfLevelBlendsTheTwoLevels) {
  const Ripmap rip = buildRipmap(makeSquares(16, 8));
  // sqrt(2) texels along u: x level 0.5. At level-0 texel 6's centre: level 0 gives 36; level 1
  // (texels 2 and 3 hold 20.5 and 42.5) is read at s = 2.75: 20.5 + 0.75 x 22 = 37. Mean 36.5.
  glm::vec2 level;
  int texels = 0;
  const glm::vec4 c = referenceRipmap(rip, {6.5f / 16.0f, 2.5f / 8.0f}, {std::sqrt(2.0f) / 16.0f, 0.0f},
                                      {0.0f, 1.0f / 8.0f}, WrapMode::Clamp, &level, &texels);
  EXPECT_NEAR(level.x, 0.5f, 1e-6f);
  EXPECT_EQ(level.y, 0.0f);
  EXPECT_EQ(texels, 8);
  expectVecNear(c, glm::vec4(36.5f, 2.0f, 0.0f, 1.0f), 1e-4f);
}

// test_sat.cpp — the summed-area table the device builds (gpu/summed_area.cpp, shaders/
// sat_build.comp), read back: equal entry for entry to the CPU's (core/reference_sat.h
// buildSummedArea over the texels as uploaded), and the average of any integer rectangle from it
// equal to the CPU box average of the quantised texels exactly (integer sums, no tolerance). The
// sat filter's shader is checked against the CPU reference in tests/render/reference-sat.
#include "core/metrics.h"
#include "core/reference_sat.h"
#include "gpu/resources.h"
#include "gpu_fixture.h"

#include <cstring>
#include <random>

namespace {

// The device's table of texture 0, copied back.
SummedArea readBackTable(const Renderer& r, int w, int h) {
  const Device& device = *r.device;
  const Image& table = r.textures[0].sat;
  SummedArea sat;
  sat.width = w;
  sat.height = h;
  sat.scale = satScale(w, h);
  sat.table.resize(size_t(w + 1) * size_t(h + 1));
  Buffer buffer;
  createBuffer(buffer, device, sat.table.size() * sizeof(glm::uvec4), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
  VkCommandBuffer cmd = beginOneTimeCommands(device);
  transitionImage(cmd, table.image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  copyImageToBuffer(cmd, table.image, buffer.buffer, 0, {0, 0}, {uint32_t(w + 1), uint32_t(h + 1)});
  transitionImage(cmd, table.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  hostReadBarrier(cmd);
  endOneTimeCommands(device, cmd);
  std::memcpy(sat.table.data(), buffer.mapped, sat.table.size() * sizeof(glm::uvec4));
  destroyBuffer(buffer, device);
  return sat;
}

// plane's scene, and the same with a 301 x 301 zone plate under mirror wrap (odd sizes, another
// texture kind): the tables to check.
std::vector<Scene> satScenes() {
  Scene plane = loadOrDie(sourcePath("scenes/plane.toml"));
  Scene odd = plane;
  odd.texture.kind = TextureKind::Zoneplate;
  odd.texture.size = 301;
  odd.texture.wrap = WrapMode::Mirror;
  odd.textures = {odd.texture}; // a loaded scene draws from its texture list (core/scene.h)
  return {plane, odd};
}

} // namespace

TEST_F(Gpu, SatTableIsExact) {
  for (const Scene& scene : satScenes()) {
    TextureData texture;
    std::string error;
    ASSERT_TRUE(buildSceneTexture(texture, scene.texture, error)) << error;
    const ImageF uploaded = quantizedLevels(texture)[0];
    const int w = uploaded.width, h = uploaded.height;
    Render r(scene, 64, 36);
    ASSERT_TRUE(r.ok);
    ASSERT_TRUE(r.renderer.textures[0].sat.image) << r.renderer.textures[0].satProblem;
    SummedArea gpu = readBackTable(r.renderer, w, h);
    SummedArea cpu = buildSummedArea(uploaded);
    size_t differing = 0;
    for (size_t i = 0; i < cpu.table.size(); ++i) differing += gpu.table[i] != cpu.table[i];
    EXPECT_EQ(differing, 0u) << w << "x" << h << ": entries of the device's table that differ from the CPU's";

    // Any integer rectangle: its average from the device's table (four reads) against the box
    // average of the quantised texels summed one by one, in 64-bit integers: equal exactly.
    std::vector<glm::uvec4> q = satQuantized(uploaded, cpu.scale);
    std::mt19937 rng(17);
    for (int k = 0; k < 300; ++k) {
      int x0 = int(rng() % (w + 1)), x1 = int(rng() % (w + 1)), y0 = int(rng() % (h + 1)), y1 = int(rng() % (h + 1));
      if (x0 > x1) std::swap(x0, x1);
      if (y0 > y1) std::swap(y0, y1);
      if (x0 == x1 || y0 == y1) continue;
      glm::u64vec4 brute = satBruteSum(q, w, x0, y0, x1, y1);
      const double area = double(x1 - x0) * double(y1 - y0) * double(cpu.scale);
      glm::dvec4 fromTable = glm::dvec4(satRectSum(gpu, x0, y0, x1, y1)) / area;
      glm::dvec4 boxAverage = glm::dvec4(brute) / area;
      ASSERT_EQ(fromTable, boxAverage) << "rectangle " << x0 << "," << y0 << " .. " << x1 << "," << y1;
    }
  }
}

TEST_F(Gpu, SatRefusesWithoutItsTable) {
  // A texture without a table (here: a renderer made without the tables; a texture of
  // more than 2^32 / 255 texels takes the same path, its reason from satSizeProblem, unit-tested)
  // leaves sat refusing with the reason, and every other filter rendering.
  Scene scene = loadOrDie(sourcePath("scenes/plane.toml"));
  Renderer renderer;
  std::string error;
  ASSERT_TRUE(createRenderer(renderer, *gpuTestDevice(), scene, 32, 18, error, true, false)) << error;
  EXPECT_FALSE(renderer.textures[0].sat.image);
  RenderOutput out;
  EXPECT_FALSE(renderFilter(renderer, *findFilter("sat"), RenderSettings{}, out, error));
  EXPECT_NE(error.find("plane.toml: [texture]: the renderer was created without"), std::string::npos) << error;
  EXPECT_TRUE(renderFilter(renderer, *findFilter("ripmap"), RenderSettings{}, out, error)) << error;
  destroyRenderer(renderer);
}

TEST_F(Gpu, SatBeatsTrilinearOnPlaneAndOverBlursRotated) {
  // plane's footprints are axis-aligned rectangles, which the box covers (closer to the truth than
  // hw-trilinear's square); rotated-plane's are diagonal, whose bounding box is up to twice the
  // footprint along each axis (farther from the truth than ewa, which follows the ellipse).
  double rmse[2][3];
  const char* names[2] = {"plane", "rotated-plane"};
  for (int s = 0; s < 2; ++s) {
    Scene scene = loadOrDie(sourcePath(std::string("scenes/") + names[s] + ".toml"));
    Render r(scene, 320, 180);
    ImageF truth = r.run("supersample").color;
    const char* filters[3] = {"sat", "hw-trilinear", "ewa"};
    for (int f = 0; f < 3; ++f) rmse[s][f] = compareImages(r.run(filters[f]).color, truth).rmse;
    std::printf("[quality] %-13s rmse: sat %.4f  hw-trilinear %.4f  ewa %.4f\n", names[s], rmse[s][0], rmse[s][1],
                rmse[s][2]);
  }
  EXPECT_LT(rmse[0][0], rmse[0][1]) << "sat vs hw-trilinear on plane";
  EXPECT_GT(rmse[1][0], rmse[1][2]) << "sat vs ewa on rotated-plane";
}

// test_util.h — helpers shared by the unit tests.
#pragma once

#include "core/textures.h"

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

// A w x h image of uniform random RGBA in [0, 1) (std::mt19937 from `seed`).
inline ImageF makeNoise(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  ImageF image = makeImage(w, h, glm::vec4(0.0f));
  for (glm::vec4& p : image.pixels) p = glm::vec4(u(rng), u(rng), u(rng), u(rng));
  return image;
}

// A fresh, empty folder <temp>/<name>-<pid> (temp: std::filesystem::temp_directory_path(), /tmp
// unless TMPDIR says otherwise). The pid keeps concurrent test processes (ctest -j, one process
// per discovered test) and other users' runs apart; whatever an earlier run of this pid left there
// is removed first. The test removes it when done (std::filesystem::remove_all).
/// The whole of a file as bytes ("" when it cannot be read).
inline std::string readText(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

inline std::filesystem::path testTempDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A PNG whose header (IHDR, with a valid CRC) claims width x height RGB pixels while its data holds
// four bytes: 69 bytes in all. A reader that trusts the header allocates width * height first.
inline std::string pngClaimingSize(uint32_t width, uint32_t height) {
  auto crc32 = [](const std::string& bytes) { // ISO 3309 / PNG CRC, reflected polynomial 0xEDB88320
    uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xFFFFFFFFu;
  };
  auto be32 = [](uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(uint32_t(data.size())) + type + data + be32(crc32(type + data));
  };
  const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5); // 8-bit RGB
  const std::string idat("\x78\x9c\x63\x60\x60\x60\x00\x00\x00\x04\x00\x01", 12);             // zlib of 4 zero bytes
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", idat) + chunk("IEND", "");
}
// Debian's assimp-testmodels (tools/setup.sh installs it): the model files the file-mesh tests and
// scenes read. Tests that need them skip, saying so, when the folder is missing.
inline const char* kAssimpModels = "/usr/share/assimp/models";
inline bool haveAssimpModels() { return std::filesystem::is_directory(kAssimpModels); }

// mutate.h — deterministic mutation of scene files, shared by the parser fuzz test
// (tests/unit/test_scene.cpp, in process) and the command-line fuzz test (tests/fuzz/fuzz_cli.cpp,
// each mutant run through `texfilter render|compare` in a child process).
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fuzz {

/// xorshift64*: the same sequence for the same seed on every machine.
struct Random {
  uint64_t state;
  explicit Random(uint64_t seed) : state(seed ? seed : 0x9E3779B97F4A7C15ull) {}
  uint64_t next(uint64_t n) { // in [0, n)
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return (state * 0x2545F4914F6CDD1Dull >> 33) % n;
  }
};

/// The paths of scenes/*.toml under `sourceDir`, sorted by name (a new scene is covered at once).
inline std::vector<std::filesystem::path> shippedScenePaths(const std::string& sourceDir) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(sourceDir + "/scenes"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  return paths;
}

/// The texts of the shipped scenes, in shippedScenePaths' order.
inline std::vector<std::string> shippedSceneTexts(const std::string& sourceDir) {
  std::vector<std::string> texts;
  for (const auto& path : shippedScenePaths(sourceDir)) {
    std::ifstream file(path, std::ios::binary);
    std::stringstream text;
    text << file.rdbuf();
    texts.push_back(text.str());
  }
  return texts;
}

/// Applies 1..4 random edits: delete or duplicate characters, replace one with a TOML-significant
/// byte, swap a number for a hostile one (huge, negative, nan, inf, a string, a table...), drop or
/// duplicate a line.
inline std::string mutate(std::string text, Random& random) {
  static const char* const replacements[] = {"1e400", "-1", "-0.0", "nan", "inf", "-inf", "\"x\"", "true", "[]",
                                             "99999999999999999999", "0", "{}", "[1, [2]]", "1979-05-27", "\"\"",
                                             "1e-30", "1e-45", "3e38", "1e7"};
  static const char bytes[] = "[]{}=\"'#.,\n\t 0123456789-+eE_abc\\\x01\xff";
  int mutations = 1 + int(random.next(4));
  for (int m = 0; m < mutations && !text.empty(); ++m) {
    size_t at = random.next(text.size());
    switch (random.next(6)) {
    case 0: text.erase(at, 1 + random.next(8)); break;                      // delete characters
    case 1: text.insert(at, text.substr(at, 1 + random.next(16))); break;   // duplicate
    case 2: text[at] = bytes[random.next(sizeof(bytes) - 1)]; break;        // replace a character
    case 3: {                                                               // swap a number
      size_t digit = text.find_first_of("0123456789", at);
      if (digit == std::string::npos) break;
      size_t end = text.find_first_not_of("0123456789.", digit);
      text.replace(digit, end - digit, replacements[random.next(std::size(replacements))]);
      break;
    }
    case 4: {                                                               // drop a line
      size_t begin = text.rfind('\n', at);
      begin = begin == std::string::npos ? 0 : begin;
      size_t end = text.find('\n', at);
      text.erase(begin, end == std::string::npos ? std::string::npos : end - begin);
      break;
    }
    default: {                                                              // duplicate a line
      size_t begin = text.rfind('\n', at);
      begin = begin == std::string::npos ? 0 : begin;
      size_t end = text.find('\n', at);
      text.insert(begin, text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
      break;
    }
    }
  }
  return text;
}

} // namespace fuzz

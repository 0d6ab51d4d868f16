// scene_test_util.h — what the scene tests share: a minimal valid scene and the file:line
// error check.
#pragma once

#include "core/scene.h"

#include <gtest/gtest.h>

#include <string>

// A minimal valid scene (8 lines); tests append or replace lines to break it.
inline const char* kMinimal = R"(name = "t"
[camera]
eye = [0, 1, 4]
target = [0, 0, 0]
[texture]
kind = "checker"
[[mesh]]
kind = "plane"
)";

// Parses text as "bad.toml" and returns the error ("" on success).
inline std::string parseError(const std::string& text) {
  Scene scene;
  std::string error;
  if (parseScene(scene, text, "bad.toml", error))
    return "";
  return error;
}

// The error must start with "bad.toml:<line>: " and contain `fragment`.
inline void expectError(const std::string& text, int line, const std::string& fragment) {
  std::string error = parseError(text);
  std::string prefix = "bad.toml:" + std::to_string(line) + ": ";
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << "error: " << error << "\nexpected prefix: " << prefix;
  EXPECT_NE(error.find(fragment), std::string::npos) << "error: " << error << "\nexpected: " << fragment;
}

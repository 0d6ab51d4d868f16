// test_util.h — helpers shared by the unit tests.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

// A fresh, empty folder <temp>/<name>-<pid> (temp: std::filesystem::temp_directory_path(), /tmp
// unless TMPDIR says otherwise). The pid keeps concurrent test processes (ctest -j, one process
// per discovered test) and other users' runs apart; whatever an earlier run of this pid left there
// is removed first. The test removes it when done (std::filesystem::remove_all).
inline std::filesystem::path testTempDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Debian's assimp-testmodels (tools/setup.sh installs it): the model files the file-mesh tests and
// scenes read. Tests that need them skip, saying so, when the folder is missing.
inline const char* kAssimpModels = "/usr/share/assimp/models";
inline bool haveAssimpModels() { return std::filesystem::is_directory(kAssimpModels); }

// cli_run.h — running the texfilter executable from a test: exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#ifndef TEXFILTER_EXE
#error TEXFILTER_EXE must name the texfilter executable
#endif

struct Command {
  int code = -1;
  std::string output; // stdout + stderr
};

/// Runs `<env> texfilter <args>` through the shell (args are quoted by the caller), its output
/// into `log` (one log per test group: CTest runs groups in parallel).
inline Command runTexfilter(const std::string& args, const std::string& log, const std::string& env = "") {
  std::string cmd = env + (env.empty() ? "" : " ") + "'" + TEXFILTER_EXE + "' " + args + " > '" + log + "' 2>&1";
  int status = std::system(cmd.c_str());
  Command c;
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  c.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return c;
}

/// Whether the folder holds any regular file, at any depth.
inline bool folderHasFiles(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return false;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); it != std::filesystem::recursive_directory_iterator(); ++it)
    if (it->is_regular_file()) return true;
  return false;
}

// staging.cpp — write into DIR/.staging-<pid>, then move everything into DIR.
#include "commands/staging.h"

#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

bool beginStaging(Staging& staging, const std::string& dir, std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = "--out " + dir + ": cannot create the folder (" + ec.message() + ")";
    return false;
  }
  staging.dir = dir;
  staging.folder = (fs::path(dir) / (".staging-" + std::to_string(getpid()))).string();
  fs::remove_all(staging.folder, ec); // left by an earlier process of the same pid
  fs::create_directories(staging.folder, ec);
  if (ec) {
    error = "--out " + dir + ": folder is not writable (" + ec.message() + ")";
    staging.folder.clear();
    return false;
  }
  return true;
}

bool publishStaging(Staging& staging, std::string& error) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(staging.folder, ec)) {
    fs::path target = fs::path(staging.dir) / entry.path().filename();
    // rename() replaces a file, but not a non-empty folder: an older DIR/<name>/ goes first.
    if (entry.is_directory() && fs::is_directory(target)) fs::remove_all(target, ec);
    fs::rename(entry.path(), target, ec);
    if (ec) {
      error = "cannot move " + entry.path().string() + " into " + staging.dir + ": " + ec.message();
      return false;
    }
  }
  if (ec) {
    error = "cannot list " + staging.folder + ": " + ec.message();
    return false;
  }
  discardStaging(staging);
  return true;
}

void discardStaging(Staging& staging) {
  if (staging.folder.empty()) return;
  std::error_code ec;
  fs::remove_all(staging.folder, ec);
  staging.folder.clear();
}

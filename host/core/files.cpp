// files.cpp — checked inputs, bounded reads, atomic file writes and staged output folders (POSIX).
#include "core/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace {

std::string errnoText() { return std::strerror(errno); }

const char* fileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

std::string notRegular(const std::string& path, mode_t mode, const char* what) {
  const bool vowel = std::strchr("aeiou", what[0]) != nullptr;
  return path + ": is " + fileKind(mode) + ", not " + (vowel ? "an " : "a ") + what;
}

std::string folderOf(const std::string& path) {
  fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// fsync of a folder makes a rename inside it durable. Some file systems cannot sync folders (EINVAL).
bool syncFolder(const std::string& dir) {
  int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return false;
  bool ok = ::fsync(fd) == 0 || errno == EINVAL;
  ::close(fd);
  return ok;
}

bool writeAll(int fd, const unsigned char* data, size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    size -= size_t(n);
  }
  return true;
}

std::string uniqueSuffix() {
  static int counter = 0;
  return std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

} // namespace

bool checkInputFile(const std::string& path, const char* what, std::string& error) {
  struct stat st;
  if (path.empty()) {
    error = std::string("an empty path is not a ") + what;
    return false;
  }
  if (::stat(path.c_str(), &st) != 0) {
    error = path + ": cannot read " + what + ": " + errnoText();
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    error = notRegular(path, st.st_mode, what);
    return false;
  }
  if (::access(path.c_str(), R_OK) != 0) {
    error = path + ": cannot read " + what + ": " + errnoText();
    return false;
  }
  return true;
}

bool readFileBounded(const std::string& path, const char* what, size_t maxBytes, std::string& bytes,
                     std::string& error) {
  if (!checkInputFile(path, what, error)) return false;
  // O_NONBLOCK: should a FIFO have replaced the file since the check, open returns at once.
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    error = path + ": cannot read " + what + ": " + errnoText();
    return false;
  }
  struct stat st;
  if (::fstat(fd, &st) != 0) {
    error = path + ": cannot read " + what + ": " + errnoText();
    ::close(fd);
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    error = notRegular(path, st.st_mode, what);
    ::close(fd);
    return false;
  }
  auto tooLarge = [&] {
    error = path + ": " + what + " larger than " + std::to_string(maxBytes) + " bytes (the most accepted)";
    ::close(fd);
    return false;
  };
  if (size_t(st.st_size) > maxBytes) return tooLarge();
  bytes.clear();
  char chunk[65536];
  for (;;) {
    ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = path + ": read failed: " + errnoText();
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    bytes.append(chunk, size_t(n));
    if (bytes.size() > maxBytes) return tooLarge(); // the file grew while being read
  }
  ::close(fd);
  return true;
}

bool checkOutputFile(const std::string& path, std::string& error) {
  const std::string dir = folderOf(path);
  struct stat st;
  if (::stat(dir.c_str(), &st) != 0) {
    error = path + ": cannot write into " + dir + ": " + errnoText();
    return false;
  }
  if (!S_ISDIR(st.st_mode)) {
    error = path + ": " + dir + " is not a folder";
    return false;
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    error = path + ": folder " + dir + " is not writable: " + errnoText();
    return false;
  }
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    error = path + ": is a folder, not a file that can be replaced";
    return false;
  }
  return true;
}

bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error) {
  const std::string dir = folderOf(path);
  const std::string tmp = (fs::path(dir) / ("." + fs::path(path).filename().string() + ".tmp-" + uniqueSuffix())).string();
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    error = path + ": cannot create a file in " + dir + ": " + errnoText();
    return false;
  }
  auto fail = [&](const char* step) {
    error = path + ": " + step + " failed: " + errnoText();
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return false;
  };
  if (!writeAll(fd, static_cast<const unsigned char*>(data), size)) return fail("write");
  if (::fsync(fd) != 0) return fail("fsync");
  int closed = ::close(fd);
  fd = -1;
  if (closed != 0) return fail("close");
  if (::rename(tmp.c_str(), path.c_str()) != 0) return fail("rename into place");
  if (!syncFolder(dir)) {
    error = path + ": fsync of folder " + dir + " failed: " + errnoText();
    return false;
  }
  return true;
}

bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error) {
  return writeFileAtomic(path, bytes.data(), bytes.size(), error);
}

// ---------------------------------------------------------------------------------------------
// Staged folders.

StagedFolder::~StagedFolder() { discardStagedFolder(*this); }

// Creates the missing ancestors of `dir`, outermost first, and remembers them.
static bool makeParents(StagedFolder& folder, const fs::path& dir, std::string& error) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) {
      error = "cannot create folder " + it->string() + ": " + errnoText();
      return false;
    }
    folder.madeParents.push_back(it->string());
  }
  if (!fs::is_directory(dir, ec)) {
    error = dir.string() + " is not a folder";
    return false;
  }
  return true;
}

bool beginStagedFolder(StagedFolder& folder, const std::string& dir, std::string& error) {
  discardStagedFolder(folder);
  folder.published = false;
  fs::path target(dir);
  if (!target.has_filename()) target = target.parent_path(); // "out/" -> "out"
  if (target.empty()) {
    error = "an empty path is not a folder";
    return false;
  }
  folder.target = target.string();
  const std::string pid = std::to_string(::getpid());
  std::error_code ec;
  fs::file_status status = fs::status(target, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) {
      error = dir + ": exists and is not a folder";
      return false;
    }
    folder.staging = (target / (".texfilter-staging-" + pid)).string();
    folder.stagedBeside = false;
  } else {
    fs::path parent = target.parent_path();
    if (parent.empty()) parent = ".";
    if (!makeParents(folder, parent, error)) {
      error = dir + ": " + error;
      discardStagedFolder(folder);
      return false;
    }
    folder.staging = (parent / ("." + target.filename().string() + ".texfilter-staging-" + pid)).string();
    folder.stagedBeside = true;
  }
  fs::remove_all(folder.staging, ec); // a leftover of a killed process with the same id
  if (::mkdir(folder.staging.c_str(), 0777) != 0) {
    error = dir + ": cannot write there: " + errnoText();
    folder.staging.clear();
    discardStagedFolder(folder);
    return false;
  }
  return true;
}

namespace {

struct Move {
  std::string name;
  bool replaced = false; // an old file was moved aside into the backup folder
};

// Puts back what publishing moved so far: new files back into staging, old files into place.
void undoMoves(const std::vector<Move>& moves, const fs::path& target, const fs::path& staging, const fs::path& backup) {
  for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
    ::rename((target / it->name).c_str(), (staging / it->name).c_str());
    if (it->replaced) ::rename((backup / it->name).c_str(), (target / it->name).c_str());
  }
}

// Moves every staged entry into an existing target folder, all or nothing.
bool mergeInto(StagedFolder& folder, std::string& error) {
  const fs::path target(folder.target), staging(folder.staging);
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(staging, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  if (ec) {
    error = folder.staging + ": cannot list: " + ec.message();
    return false;
  }
  // Every destination first: an entry of the other kind there (a folder where a file goes, or a
  // file where a folder goes) is not ours to replace. A folder replaces an older folder whole.
  for (const std::string& name : names) {
    struct stat old, staged;
    if (::lstat((target / name).c_str(), &old) != 0 || ::lstat((staging / name).c_str(), &staged) != 0) continue;
    if (S_ISDIR(old.st_mode) != S_ISDIR(staged.st_mode)) {
      error = (target / name).string() + (S_ISDIR(old.st_mode) ? ": is a folder where a file" : ": is a file where a folder") +
              " is to be written; nothing was published";
      folder.blocked = true;
      return false;
    }
  }
  const fs::path backup = staging / ".replaced";
  if (::mkdir(backup.c_str(), 0777) != 0) {
    error = folder.staging + ": cannot create " + backup.string() + ": " + errnoText();
    return false;
  }
  std::vector<Move> moves;
  for (const std::string& name : names) {
    Move move{name};
    struct stat st;
    if (::lstat((target / name).c_str(), &st) == 0) {
      if (::rename((target / name).c_str(), (backup / name).c_str()) != 0) {
        error = (target / name).string() + ": cannot move aside: " + errnoText() + "; nothing was published";
        undoMoves(moves, target, staging, backup);
        return false;
      }
      move.replaced = true;
    }
    if (::rename((staging / name).c_str(), (target / name).c_str()) != 0) {
      error = (target / name).string() + ": cannot move into place: " + errnoText() + "; nothing was published";
      if (move.replaced) ::rename((backup / name).c_str(), (target / name).c_str());
      undoMoves(moves, target, staging, backup);
      return false;
    }
    moves.push_back(move);
  }
  return true;
}

} // namespace

bool publishStagedFolder(StagedFolder& folder, std::string& error) {
  if (folder.staging.empty()) {
    error = folder.target + ": nothing staged";
    return false;
  }
  bool moved = false;
  if (folder.stagedBeside) {
    // rename(2) replaces an empty folder and fails on a full one: then someone made the target
    // meanwhile, and the files are merged into it like into any existing folder.
    moved = ::rename(folder.staging.c_str(), folder.target.c_str()) == 0;
    if (!moved && errno != EEXIST && errno != ENOTEMPTY) {
      error = folder.target + ": cannot move " + folder.staging + " into place: " + errnoText();
      return false;
    }
  }
  if (!moved && !mergeInto(folder, error)) return false;
  folder.published = true;
  std::error_code ec;
  if (!moved) fs::remove_all(folder.staging, ec); // what is left: the replaced old files
  folder.staging.clear();
  if (!syncFolder(folder.target) || !syncFolder(folderOf(folder.target))) {
    error = folder.target + ": fsync of the folder failed: " + errnoText();
    return false;
  }
  return true;
}

void nameTargetInError(const StagedFolder& folder, std::string& error) {
  if (folder.staging.empty()) return;
  for (size_t at = error.find(folder.staging); at != std::string::npos;
       at = error.find(folder.staging, at + folder.target.size()))
    error.replace(at, folder.staging.size(), folder.target);
}

void discardStagedFolder(StagedFolder& folder) {
  std::error_code ec;
  if (!folder.published) {
    if (!folder.staging.empty()) fs::remove_all(folder.staging, ec);
    // Only folders left empty go: fs::remove refuses a folder with anything in it.
    for (auto it = folder.madeParents.rbegin(); it != folder.madeParents.rend(); ++it) fs::remove(*it, ec);
  }
  folder.staging.clear();
  folder.madeParents.clear();
}

// files.h — files in and out, safely: input paths checked before they are opened (a FIFO would
// block, /dev/zero never ends), bounded reads, and outputs that appear whole or not at all.
// Every command that reads a scene, texture or mesh, or writes an image, report or folder, uses
// these (docs/testing.md, "Hostile input").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

/// Checks, without opening it, that `path` is a regular file this process may read. A folder,
/// FIFO, socket or device is refused with a message naming it ("<path>: is a folder, not a scene
/// file"); `what` names the role: "scene file", "texture file", "mesh file".
bool checkInputFile(const std::string& path, const char* what, std::string& error);

/// Reads a whole regular file of at most maxBytes into `bytes`. Opened non-blocking and checked
/// again with fstat, so a FIFO or device put in its place after a check is refused too; a larger
/// file is an error naming the limit, nothing beyond maxBytes + 1 is read.
bool readFileBounded(const std::string& path, const char* what, size_t maxBytes, std::string& bytes,
                     std::string& error);

/// Checks, before any work, that a file can be published at `path`: its folder exists, is a
/// folder and is writable, and `path` is not itself a folder.
bool checkOutputFile(const std::string& path, std::string& error);

/// Writes `size` bytes to `path` so that `path` ends up with either its old content or all of the
/// new: into a new temporary file in the same folder, every write checked, fsync, close (checked),
/// then renamed over `path` and the folder synced. On any failure the temporary is removed and
/// the error names `path` and the cause (e.g. "No space left on device").
bool writeFileAtomic(const std::string& path, const void* data, size_t size, std::string& error);
bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error);

/// An output folder whose files appear all at once: they are written into `staging`, then
/// published. Use: beginStagedFolder, write files (writeFileAtomic, writeImage) into
/// folder.staging, publishStagedFolder. An unpublished folder is discarded by its destructor,
/// also when an exception unwinds past it.
struct StagedFolder {
  std::string target;                  // the folder the files are for
  std::string staging;                 // where they are written meanwhile (hidden, same file system)
  bool stagedBeside = false;           // target did not exist: staging sits beside it, published by one rename
  std::vector<std::string> madeParents; // missing parents of target created here (removed on discard if empty)
  bool published = false;
  bool blocked = false;                // publishing found a folder where a file goes, or the reverse (bad input, not a disk failure)

  StagedFolder() = default;
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  ~StagedFolder();
};

/// Prepares the folder `dir`. `dir` must be a folder or not exist (its missing parents are
/// created). When it does not exist, nothing is made at `dir` until publishing, so a failure
/// leaves no empty folder behind. Errors (a file in the way, a read-only place) are bad input.
bool beginStagedFolder(StagedFolder& folder, const std::string& dir, std::string& error);

/// Publishes the staged files and folders, all or nothing. A new target appears by renaming the
/// staging folder into place (one step). Into an existing target, every destination is checked
/// first (a folder where a file must go, or a file where a folder must go, is an error, `blocked`,
/// and nothing moves); then each entry replaces its destination (a staged folder replaces an older
/// folder of its name whole), with the replaced ones kept aside until all have moved, so that a
/// failure midway puts every old one back. The staging folder is removed either way.
bool publishStagedFolder(StagedFolder& folder, std::string& error);

/// Rewrites `error` so that a path inside the staging folder names the file where the user will
/// look for it: "<target>/report.json" instead of "<.staging folder>/report.json".
void nameTargetInError(const StagedFolder& folder, std::string& error);

/// Removes the staging folder and the parents beginStagedFolder made (those left empty). Called
/// by the destructor; safe to call twice.
void discardStagedFolder(StagedFolder& folder);

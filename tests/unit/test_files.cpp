// test_files.cpp — core/files.h: input checks, bounded reads, atomic writes, staged folders.
#include "core/files.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

// Every entry of a folder, names sorted (hidden ones too: temporaries and staging folders).
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace

TEST(Files, InputChecksNameWhatThePathIs) {
  const fs::path dir = testTempDir("texfilter-files-input");
  std::string error;
  std::ofstream(dir / "scene.toml") << "x";
  EXPECT_TRUE(checkInputFile((dir / "scene.toml").string(), "scene file", error)) << error;
  EXPECT_FALSE(checkInputFile(dir.string(), "scene file", error));
  EXPECT_EQ(error, dir.string() + ": is a folder, not a scene file");
  EXPECT_FALSE(checkInputFile("/dev/null", "texture file", error));
  EXPECT_EQ(error, "/dev/null: is a device, not a texture file");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_FALSE(checkInputFile((dir / "fifo").string(), "mesh file", error));
  EXPECT_EQ(error, (dir / "fifo").string() + ": is a FIFO (named pipe), not a mesh file");
  EXPECT_FALSE(checkInputFile((dir / "missing").string(), "scene file", error));
  EXPECT_EQ(error, (dir / "missing").string() + ": cannot read scene file: No such file or directory");
  fs::remove_all(dir);
}

TEST(Files, ReadFileBoundedStopsAtTheLimit) {
  const fs::path dir = testTempDir("texfilter-files-read");
  std::string bytes, error;
  std::ofstream(dir / "ten") << "0123456789";
  ASSERT_TRUE(readFileBounded((dir / "ten").string(), "scene file", 10, bytes, error)) << error;
  EXPECT_EQ(bytes, "0123456789");
  EXPECT_FALSE(readFileBounded((dir / "ten").string(), "scene file", 9, bytes, error));
  EXPECT_EQ(error, (dir / "ten").string() + ": scene file larger than 9 bytes (the most accepted)");
  EXPECT_FALSE(readFileBounded("/dev/zero", "scene file", 1 << 20, bytes, error));
  EXPECT_EQ(error, "/dev/zero: is a device, not a scene file");
  fs::remove_all(dir);
}

TEST(Files, WriteFileAtomicReplacesWholeOrLeavesNothing) {
  const fs::path dir = testTempDir("texfilter-files-write");
  const fs::path path = dir / "report.json";
  std::string error;
  ASSERT_TRUE(writeFileAtomic(path.string(), std::string("old"), error)) << error;
  ASSERT_TRUE(writeFileAtomic(path.string(), std::string("new content"), error)) << error;
  EXPECT_EQ(readText(path), "new content");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"report.json"}); // no temporary left
  // Into a missing folder: an error naming the path, and nothing written anywhere.
  EXPECT_FALSE(writeFileAtomic((dir / "no" / "x.json").string(), std::string("x"), error));
  EXPECT_EQ(error.rfind((dir / "no" / "x.json").string() + ": cannot create a file in ", 0), 0u) << error;
  EXPECT_EQ(entries(dir), std::vector<std::string>{"report.json"});
  fs::remove_all(dir);
}

TEST(Files, CheckOutputFileBeforeWork) {
  const fs::path dir = testTempDir("texfilter-files-output");
  std::string error;
  EXPECT_TRUE(checkOutputFile((dir / "out.png").string(), error)) << error;
  EXPECT_FALSE(checkOutputFile((dir / "missing" / "out.png").string(), error));
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  fs::create_directory(dir / "taken.png");
  EXPECT_FALSE(checkOutputFile((dir / "taken.png").string(), error));
  EXPECT_EQ(error, (dir / "taken.png").string() + ": is a folder, not a file that can be replaced");
  fs::remove_all(dir);
}

TEST(StagedFolder, NewFolderAppearsInOneStep) {
  const fs::path dir = testTempDir("texfilter-files-stage-new");
  const fs::path target = dir / "parent" / "out";
  std::string error;
  {
    StagedFolder folder;
    ASSERT_TRUE(beginStagedFolder(folder, target.string() + "/", error)) << error;
    EXPECT_FALSE(fs::exists(target)); // nothing at DIR until published
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/a.txt", std::string("a"), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/b.txt", std::string("b"), error)) << error;
    ASSERT_TRUE(publishStagedFolder(folder, error)) << error;
  }
  EXPECT_EQ(entries(target), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(entries(dir / "parent"), std::vector<std::string>{"out"}); // no staging left beside it
  fs::remove_all(dir);
}

TEST(StagedFolder, FailureBeforePublishingLeavesNoFolder) {
  const fs::path dir = testTempDir("texfilter-files-stage-fail");
  std::string error;
  {
    StagedFolder folder; // the destructor discards, as when an exception unwinds past it
    ASSERT_TRUE(beginStagedFolder(folder, (dir / "made" / "parents" / "out").string(), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/a.txt", std::string("a"), error)) << error;
  }
  EXPECT_TRUE(entries(dir).empty()) << "the parents made for the folder are removed too";
  fs::remove_all(dir);
}

TEST(StagedFolder, ExistingFolderIsMergedAllOrNothing) {
  const fs::path dir = testTempDir("texfilter-files-stage-merge");
  std::string error;
  std::ofstream(dir / "report.json") << "old";
  std::ofstream(dir / "notes.txt") << "the user's";
  {
    StagedFolder folder;
    ASSERT_TRUE(beginStagedFolder(folder, dir.string(), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/report.json", std::string("new"), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/sheet.png", std::string("png"), error)) << error;
    ASSERT_TRUE(publishStagedFolder(folder, error)) << error;
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"notes.txt", "report.json", "sheet.png"}));
  EXPECT_EQ(readText(dir / "report.json"), "new");
  EXPECT_EQ(readText(dir / "notes.txt"), "the user's");

  // A folder where a file must go: an error naming it, and not one file moves.
  fs::remove(dir / "sheet.png");
  fs::create_directory(dir / "sheet.png");
  {
    StagedFolder folder;
    ASSERT_TRUE(beginStagedFolder(folder, dir.string(), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/report.json", std::string("newer"), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/sheet.png", std::string("png"), error)) << error;
    EXPECT_FALSE(publishStagedFolder(folder, error));
    EXPECT_EQ(error, (dir / "sheet.png").string() + ": is a folder where a file is to be written; nothing was published");
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"notes.txt", "report.json", "sheet.png"}));
  EXPECT_EQ(readText(dir / "report.json"), "new");
  EXPECT_TRUE(fs::is_directory(dir / "sheet.png"));
  fs::remove_all(dir);
}

// sequence --keep-frames stages folders (DIR/<filter>/): one replaces an older folder of its name
// whole; a file where a folder goes is in the way, and nothing moves.
TEST(StagedFolder, StagedFolderReplacesAnOlderFolder) {
  const fs::path dir = testTempDir("texfilter-files-stage-folders");
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "frames" / "0099.exr") << "older run";
  std::string error;
  {
    StagedFolder folder;
    ASSERT_TRUE(beginStagedFolder(folder, dir.string(), error)) << error;
    ASSERT_EQ(::mkdir((folder.staging + "/frames").c_str(), 0777), 0);
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/frames/0000.exr", std::string("new"), error)) << error;
    ASSERT_TRUE(publishStagedFolder(folder, error)) << error;
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"frames"});
  EXPECT_EQ(entries(dir / "frames"), std::vector<std::string>{"0000.exr"});
  fs::remove_all(dir / "frames");
  std::ofstream(dir / "frames") << "the user's";
  std::ofstream(dir / "report.json") << "old";
  {
    StagedFolder folder;
    ASSERT_TRUE(beginStagedFolder(folder, dir.string(), error)) << error;
    ASSERT_TRUE(writeFileAtomic(folder.staging + "/report.json", std::string("new"), error)) << error;
    ASSERT_EQ(::mkdir((folder.staging + "/frames").c_str(), 0777), 0);
    EXPECT_FALSE(publishStagedFolder(folder, error));
    EXPECT_TRUE(folder.blocked);
    EXPECT_EQ(error, (dir / "frames").string() + ": is a file where a folder is to be written; nothing was published");
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"frames", "report.json"}));
  EXPECT_EQ(readText(dir / "frames"), "the user's");
  EXPECT_EQ(readText(dir / "report.json"), "old");
  fs::remove_all(dir);
}

// A failed write into the staging folder is reported at the path the user asked for.
TEST(StagedFolder, ErrorsNameTheTargetNotTheStaging) {
  const fs::path dir = testTempDir("texfilter-files-stage-name");
  for (const fs::path& target : {dir / "new", dir}) { // staged beside a new folder, inside an existing one
    StagedFolder folder;
    std::string error;
    ASSERT_TRUE(beginStagedFolder(folder, target.string(), error)) << error;
    ASSERT_NE(folder.staging, folder.target);
    error = folder.staging + "/sheet.png: write failed: No space left on device";
    nameTargetInError(folder, error);
    EXPECT_EQ(error, (target / "sheet.png").string() + ": write failed: No space left on device");
  }
  fs::remove_all(dir);
}

TEST(StagedFolder, FileInTheWayIsBadInput) {
  const fs::path dir = testTempDir("texfilter-files-stage-file");
  std::ofstream(dir / "out") << "x";
  StagedFolder folder;
  std::string error;
  EXPECT_FALSE(beginStagedFolder(folder, (dir / "out").string(), error));
  EXPECT_EQ(error, (dir / "out").string() + ": exists and is not a folder");
  EXPECT_FALSE(beginStagedFolder(folder, (dir / "out" / "sub").string(), error));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out"});
  fs::remove_all(dir);
}

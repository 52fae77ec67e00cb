// The one atomic writer (core/atomic_file.h): exact contents, replacement, failures that leave
// the old file and no temporary behind, and AtomicFile without Commit leaving nothing.
#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/test_support.h"

namespace teletwin {
namespace {

namespace fs = std::filesystem;

// a fresh, empty folder per test
fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(TELETWIN_TEST_BINARY_DIR) / "atomic_file" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// every entry of a folder (names), to see that no temporary is left
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// the message of the runtime_error f throws ("" if it throws none)
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AtomicFile, WritesTheContentsExactly) {
  const fs::path dir = FreshDir("exact");
  // binary bytes, a NUL inside, and a size beyond one write() page
  std::string bytes;
  for (int i = 0; i < 300000; ++i) bytes.push_back(static_cast<char>(i * 7 % 256));
  const fs::path path = dir / "data.bin";
  WriteFileAtomically(path.string(), bytes);
  EXPECT_EQ(test::ReadFile(path), bytes);
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"data.bin"});
  // empty contents give an empty file
  WriteFileAtomically((dir / "empty").string(), "");
  EXPECT_TRUE(fs::exists(dir / "empty"));
  EXPECT_EQ(fs::file_size(dir / "empty"), 0u);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  const fs::path dir = FreshDir("replace");
  const fs::path path = dir / "result.json";
  WriteFileAtomically(path.string(), "a much longer first version\n");
  WriteFileAtomically(path.string(), "second\n");
  EXPECT_EQ(test::ReadFile(path), "second\n");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"result.json"});
}

TEST(AtomicFile, RelativePathInTheWorkingFolder) {
  const fs::path dir = FreshDir("relative");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  WriteFileAtomically("plain.txt", "x");
  fs::current_path(cwd);
  EXPECT_EQ(test::ReadFile(dir / "plain.txt"), "x");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"plain.txt"});
}

TEST(AtomicFile, FailingWriteThrowsNamingThePathAndLeavesNothing) {
  // (as root, permission bits do not stop a write; a missing folder and a regular file used as
  // a folder do)
  const fs::path dir = FreshDir("failing");
  const fs::path old_file = dir / "old.txt";
  WriteFileAtomically(old_file.string(), "old contents");
  // a folder that does not exist
  const std::string missing = (dir / "no_such_folder" / "out.csv").string();
  const std::string e1 = ErrorOf([&] { WriteFileAtomically(missing, "new"); });
  EXPECT_NE(e1.find(missing), std::string::npos) << e1;
  EXPECT_NE(e1.find("No such file or directory"), std::string::npos) << e1;
  // a regular file where the folder should be: the old file is untouched
  const std::string under_file = (old_file / "out.csv").string();
  const std::string e2 = ErrorOf([&] { WriteFileAtomically(under_file, "new"); });
  EXPECT_NE(e2.find(under_file), std::string::npos) << e2;
  EXPECT_NE(e2.find("Not a directory"), std::string::npos) << e2;
  // the target is a folder: rename fails after the temporary was written, which is removed
  fs::create_directories(dir / "a_folder");
  const std::string e3 = ErrorOf([&] { WriteFileAtomically((dir / "a_folder").string(), "new"); });
  EXPECT_NE(e3.find((dir / "a_folder").string()), std::string::npos) << e3;
  EXPECT_NE(e3.find("Is a directory"), std::string::npos) << e3;
  EXPECT_EQ(test::ReadFile(old_file), "old contents");
  std::vector<std::string> names = Entries(dir);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a_folder", "old.txt"}));
  EXPECT_TRUE(fs::is_empty(dir / "a_folder"));
  // the AtomicFile constructor reports the same
  EXPECT_THROW(AtomicFile{missing}, std::runtime_error);
}

TEST(AtomicFile, WithoutCommitLeavesNothing) {
  const fs::path dir = FreshDir("no_commit");
  const fs::path path = dir / "video.mp4";
  WriteFileAtomically(path.string(), "previous video");
  {
    AtomicFile file(path.string());
    // the temporary is in the same folder, a hidden .tmp, distinct per AtomicFile
    EXPECT_EQ(fs::path(file.TemporaryPath()).parent_path(), dir);
    EXPECT_EQ(fs::path(file.TemporaryPath()).extension(), ".tmp");
    AtomicFile other(path.string());
    EXPECT_NE(file.TemporaryPath(), other.TemporaryPath());
    // a writer that opens the file by name (as libpng and avio do)
    FILE* f = std::fopen(file.TemporaryPath().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("half a video", f);
    std::fclose(f);
    EXPECT_TRUE(fs::exists(file.TemporaryPath()));
  }
  EXPECT_EQ(test::ReadFile(path), "previous video");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"video.mp4"});
}

TEST(AtomicFile, CommitOfAFileWrittenByName) {
  const fs::path dir = FreshDir("commit");
  const fs::path path = dir / "still.png";
  AtomicFile file(path.string());
  FILE* f = std::fopen(file.TemporaryPath().c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("png bytes", f);
  std::fclose(f);
  EXPECT_FALSE(fs::exists(path));  // nothing visible before Commit
  file.Commit();
  EXPECT_TRUE(file.Committed());
  file.Commit();  // a second call does nothing
  EXPECT_EQ(test::ReadFile(path), "png bytes");
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"still.png"});
}

}  // namespace
}  // namespace teletwin

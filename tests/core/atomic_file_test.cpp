#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("dtf_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  fs::path d = freshDir("replace");
  writeBytesAtomically(d / "a.txt", "old");
  writeBytesAtomically(d / "a.txt", "new");
  EXPECT_EQ(readAll(d / "a.txt"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, FailedWriterKeepsTheOldFile) {
  fs::path d = freshDir("fail");
  writeBytesAtomically(d / "a.txt", "old");
  EXPECT_THROW(writeFileAtomically(d / "a.txt",
                                   [](const fs::path& tmp) {
                                     std::ofstream(tmp) << "half";
                                     throw std::runtime_error("interrupted");
                                   }),
               std::runtime_error);
  EXPECT_EQ(readAll(d / "a.txt"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 1);
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  try {
    writeBytesAtomically("/nonexistent_dtf_folder/x.txt", "x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dtf_folder/x.txt"), std::string::npos);
  }
}

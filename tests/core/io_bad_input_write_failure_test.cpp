// Output that cannot be written: the writer must say which file and why, and leave neither a
// temporary file nor a changed target. Permission bits do not stop root (CI and the dev container
// run as root), so besides chmod -- tested only when not root -- the failures are ones root meets
// too: a "folder" that is a regular file, a folder in /proc (the directory passes access(W_OK)
// for root but creating a file there fails), and a target that is itself a folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/mesh_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
size_t entriesIn(const fs::path& d) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

TriangleMesh tetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}
TEST(IoBadInputWriteFailure, FifoOrSymlinkTargetIsNotReplaced) {
  const fs::path d = dtf::test::freshTestDir();
  ASSERT_EQ(::mkfifo((d / "pipe.ply").c_str(), 0644), 0);
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "pipe.ply", tetrahedron()), (d / "pipe.ply").string(), "not a regular file");
  EXPECT_TRUE(fs::is_fifo(d / "pipe.ply"));
  fs::create_symlink(d / "elsewhere.ply", d / "link.ply");
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "link.ply", tetrahedron()), (d / "link.ply").string(), "not a regular file");
  EXPECT_TRUE(fs::is_symlink(d / "link.ply"));
  EXPECT_EQ(entriesIn(d), 2u);
}

}  // namespace

TEST(IoBadInputWriteFailure, ReadOnlyFolderWhenNotRoot) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permission bits do not stop root; the other tests here cover failures root meets";
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "out.ply", "old");
  ASSERT_EQ(::chmod(d.c_str(), 0555), 0);
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "out.ply", tetrahedron()), (d / "out.ply").string(), "not writable");
  ::chmod(d.c_str(), 0755);
  EXPECT_EQ(dtf::test::readAllBytes(d / "out.ply"), "old");
  EXPECT_EQ(entriesIn(d), 1u);
}

TEST(IoBadInputWriteFailure, FolderThatIsARegularFile) {
  const fs::path d = dtf::test::freshTestDir();
  dtf::test::writeAllBytes(d / "results", "a file, not a folder");
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "results" / "mug.ply", tetrahedron()), (d / "results" / "mug.ply").string(),
                     "output folder does not exist");
  EXPECT_INPUT_ERROR(writeBytesAtomically(d / "results" / "m.json", "{}"), "results/m.json");
  EXPECT_EQ(dtf::test::readAllBytes(d / "results"), "a file, not a folder");
  EXPECT_EQ(entriesIn(d), 1u);
}

TEST(IoBadInputWriteFailure, FolderWhereCreatingFilesFails) {
  // /proc passes the access(W_OK) check for root, so this reaches the open of the temporary file.
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc on this system";
  const fs::path target = "/proc/dtf_io_bad_input.ply";
  EXPECT_INPUT_ERROR(writeTriangleMesh(target, tetrahedron()), target.string());
  EXPECT_FALSE(fs::exists(target));
  for (const auto& e : fs::directory_iterator("/proc"))
    EXPECT_EQ(e.path().filename().string().find("dtf_io_bad_input"), std::string::npos) << e.path();
}

TEST(IoBadInputWriteFailure, TargetThatIsAFolderKeepsItAndLeavesNoTemporary) {
  const fs::path d = dtf::test::freshTestDir();
  fs::create_directories(d / "mesh.ply" / "inside");
  EXPECT_INPUT_ERROR(writeTriangleMesh(d / "mesh.ply", tetrahedron()), (d / "mesh.ply").string(), "is a folder");
  EXPECT_TRUE(fs::is_directory(d / "mesh.ply" / "inside"));
  EXPECT_EQ(entriesIn(d), 1u);
}

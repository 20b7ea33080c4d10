// An interrupted run leaves the old file or the new one, never a torn one: a child process writes
// a large file through writeFileAtomically and is killed with SIGKILL part-way; the target must
// then hold exactly the old content or exactly one complete new content. (A SIGKILLed process
// cannot clean up, so its temporary ".<name>.<pid>.*.tmp" may stay behind: it is never the target.)
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "core/common/atomic_file.h"
#include "core/io/mesh_file.h"
#include "io_test_util.h"

namespace fs = std::filesystem;
using namespace dtf;

namespace {
// Kills `child` with SIGKILL and reaps it; true when it was still running (really interrupted).
bool killAndReap(pid_t child) {
  const bool alive = ::kill(child, 0) == 0 && ::waitpid(child, nullptr, WNOHANG) == 0;
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  return alive;
}
}  // namespace

TEST(IoBadInputInterruptedWrite, KilledInsideTheWriterKeepsTheOldFile) {
  const fs::path d = dtf::test::freshTestDir(), target = d / "checkpoint.bin";
  const std::string old(1 << 20, 'A');
  dtf::test::writeAllBytes(target, old);
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    writeFileAtomically(target, [&](const fs::path& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      const std::string chunk(1 << 16, 'B');
      out.write(chunk.data(), chunk.size());
      out.flush();
      (void)!::write(ready[1], "x", 1);  // half-written: tell the parent to kill now
      for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    });
    ::_exit(0);
  }
  ::close(ready[1]);
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::close(ready[0]);
  EXPECT_TRUE(killAndReap(child));
  EXPECT_EQ(dtf::test::readAllBytes(target), old);
}

TEST(IoBadInputInterruptedWrite, KilledAtRandomTimesNeverTearsTheTarget) {
  const fs::path d = dtf::test::freshTestDir(), target = d / "big.bin";
  const size_t kBytes = 8 << 20;
  dtf::test::writeAllBytes(target, std::string(kBytes, 'A'));
  int interrupted = 0;
  for (int round = 0; round < 6; ++round) {
    pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Rewrites the target over and over with alternating complete contents until killed.
      for (int i = 0;; ++i) writeBytesAtomically(target, std::string(kBytes, i % 2 ? 'C' : 'B'));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + 17 * round));
    interrupted += killAndReap(child);
    const std::string now = dtf::test::readAllBytes(target);
    ASSERT_EQ(now.size(), kBytes) << "round " << round;
    EXPECT_TRUE(now == std::string(kBytes, now[0])) << "round " << round << ": torn content";
    EXPECT_TRUE(now[0] == 'A' || now[0] == 'B' || now[0] == 'C');
  }
  EXPECT_EQ(interrupted, 6);
}

TEST(IoBadInputInterruptedWrite, KilledMeshExportLeavesAReadableMesh) {
  const fs::path d = dtf::test::freshTestDir(), target = d / "export.ply";
  TriangleMesh small;
  small.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  small.triangles = {{0, 1, 2}};
  writeTriangleMesh(target, small);
  pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    TriangleMesh big;  // a strip of 60000 triangles: each export takes a while
    for (int i = 0; i < 60002; ++i) big.vertices.emplace_back(i * 1e-3f, (i % 2) * 1.0f, 0.0f);
    for (int i = 0; i < 60000; ++i) big.triangles.emplace_back(i, i + 1 + (i % 2), i + 2 - (i % 2));
    for (;;) writeTriangleMesh(target, big);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(killAndReap(child));
  TriangleMesh back = readTriangleMesh(target);
  EXPECT_TRUE(back.vertices.size() == 3 || back.vertices.size() == 60002) << back.vertices.size();
}

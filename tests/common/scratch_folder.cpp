// Linked into every GoogleTest program: its scratch files (std::filesystem::temp_directory_path)
// go under the build folder, which its owner can always write, so a root run and a user's run on
// one machine never meet over a fixed name in /tmp. A user who cannot write there (the tests that
// run as nobody from a copy of the program) keeps the TMPDIR it was given. Set before main.
#include <unistd.h>

#include <cstdlib>

namespace {
const bool kScratchFolderSet = [] {
  return ::access(DTF_TEST_TMPDIR, W_OK | X_OK) == 0 && ::setenv("TMPDIR", DTF_TEST_TMPDIR, 1) == 0;
}();
}  // namespace

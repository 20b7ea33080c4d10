// Linked into every GoogleTest program: its scratch files (std::filesystem::temp_directory_path)
// go under the build folder, which its owner can always write, so a root run and a user's run on
// one machine never meet over a fixed name in /tmp. Set before main, read at each call.
#include <cstdlib>

namespace {
const bool kScratchFolderSet = [] { return ::setenv("TMPDIR", DTF_TEST_TMPDIR, 1) == 0; }();
}  // namespace

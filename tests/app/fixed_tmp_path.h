// A fixed path in /tmp for the tests whose pictures show the path they opened (the suite's
// TMPDIR lies inside the build folder, which differs from clone to clone). When another user's
// leftover already holds the name, the path is unusable: the caller skips, naming it.
#pragma once
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace dtf::test {

// Empty when /tmp/NAME exists and belongs to another user.
inline std::filesystem::path fixedTmpPath(const std::string& name) {
  const std::filesystem::path path = std::filesystem::path("/tmp") / name;
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0 && info.st_uid != ::geteuid()) return {};
  return path;
}

#define DTF_SKIP_UNLESS_FIXED_PATH(path, name) \
  if ((path).empty()) GTEST_SKIP() << "/tmp/" name " belongs to another user; remove it to run this test"

}  // namespace dtf::test

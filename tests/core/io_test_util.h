// Helpers shared by the io_* tests: a fresh temporary folder per test, whole-file read/write.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <string>

namespace dtf::test {

// A new, empty folder under the system temp dir, named after the running test.
inline std::filesystem::path freshTestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path d = std::filesystem::temp_directory_path() /
                            ("dtf_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                             std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string readAllBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void writeAllBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Expects `call` to throw dtf::InputError whose message contains every one of `parts`.
#define EXPECT_INPUT_ERROR(call, ...)                                                        \
  do {                                                                                       \
    try {                                                                                    \
      call;                                                                                  \
      ADD_FAILURE() << "expected InputError from " #call;                                    \
    } catch (const dtf::InputError& e) {                                                     \
      for (const std::string& part : std::initializer_list<std::string>{__VA_ARGS__})        \
        EXPECT_NE(std::string(e.what()).find(part), std::string::npos)                       \
            << "message '" << e.what() << "' lacks '" << part << "'";                        \
    }                                                                                        \
  } while (0)

}  // namespace dtf::test

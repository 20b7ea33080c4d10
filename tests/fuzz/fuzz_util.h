// What every libFuzzer target here shares: a scratch folder private to the fuzzing process (the
// loaders read paths, so the input is written to a file first) and the rule that bad input must
// end in an exception. dtf::InputError is the expected answer; any other std::exception is
// accepted too (it still reaches the command line's error path), unless DTF_FUZZ_STRICT is set,
// in which case it aborts so the fuzzer records it. Anything else -- a crash, a sanitizer report,
// a non-std exception, a hang past libFuzzer's -timeout -- is a bug.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/error.h"

namespace dtf::fuzz {

inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("dtf_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void writeBytes(const std::filesystem::path& file, const uint8_t* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Runs `read`, swallowing the exceptions bad input is allowed to produce.
template <class Read>
void expectReadOrError(Read read) {
  static const bool strict = std::getenv("DTF_FUZZ_STRICT") != nullptr;
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    if (strict) {
      std::fprintf(stderr, "dtf fuzz: not an InputError: %s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace dtf::fuzz

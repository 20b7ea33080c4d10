// libFuzzer target: intrinsics.json (readIntrinsicsFile, through a file as the tools read it).
#include "core/io/intrinsics_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = dtf::fuzz::scratchDir() / "intrinsics.json";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] { dtf::readIntrinsicsFile(file); });
  return 0;
}

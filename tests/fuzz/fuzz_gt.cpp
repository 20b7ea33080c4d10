// libFuzzer target: NNNN_gt.json (readGtFile).
#include "core/io/gt_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = dtf::fuzz::scratchDir() / "0000_gt.json";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] { dtf::readGtFile(file); });
  return 0;
}

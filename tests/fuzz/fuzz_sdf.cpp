// libFuzzer target: the binary .sdf sample files (readSdfSamples).
#include "core/data/sdf_samples.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = dtf::fuzz::scratchDir() / "shape.sdf";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] { dtf::readSdfSamples(file); });
  return 0;
}

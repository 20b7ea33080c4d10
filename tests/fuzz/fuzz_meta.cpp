// libFuzzer target: NNNN_meta.txt (parseMetaText, the in-memory half of readMetaFile).
#include <string>

#include "core/io/meta_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dtf::fuzz::expectReadOrError([&] { dtf::parseMetaText(text, "fuzz_meta.txt"); });
  return 0;
}

// libFuzzer target: the `dtf metrics` ground-truth and prediction JSON (parseEvalJson). The first
// byte picks the kind, so both sets of rules (handle_visible, score) are exercised.
#include <string>

#include "core/eval/eval_file.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const auto kind = (data[0] & 1) ? dtf::EvalFileKind::Prediction : dtf::EvalFileKind::GroundTruth;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  dtf::fuzz::expectReadOrError([&] { dtf::parseEvalJson(text, "fuzz.json", kind); });
  return 0;
}

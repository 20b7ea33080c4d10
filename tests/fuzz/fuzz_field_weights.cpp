// libFuzzer target: the field weights reader (core/field/field_weights.h), which the viewer runs
// on assets/field/field.dtfw. Input: the file's bytes. A file the reader accepts must also
// evaluate: every layer's shapes chain, so an SDF query of the first category template runs.
#include "core/field/field_evaluator.h"
#include "core/field/field_weights.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path file = dtf::fuzz::scratchDir() / "field.dtfw";
  dtf::fuzz::writeBytes(file, data, size);
  dtf::fuzz::expectReadOrError([&] {
    const dtf::field::FieldWeights w = dtf::field::readFieldWeights(file);
    std::vector<float> sdf;
    dtf::field::FieldEvaluator(w, dtf::field::categoryTemplate(w, dtf::Category::Mug)).sdf({{0.f, 0.f, 0.f}}, sdf);
  });
  return 0;
}

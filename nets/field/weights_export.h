// The field's weights in a plain binary format that needs no libtorch to read (a shader or the
// viewer can evaluate the MLPs itself); the layout is documented in nets/field/weights_format.md.
#pragma once
#include <filesystem>
#include <memory>

#include "core/field/field_weights.h"

#include "nets/field/model.h"

namespace dtf::nets {

// Atomic write of FILE.dtfw.
void exportFieldWeights(FieldModel& model, const std::filesystem::path& file);
// The bytes of that file (field::parseFieldWeights reads them back).
std::string fieldWeightsBytes(FieldModel& model);
// The same weights read back for core/field's libtorch-free evaluator (the pipeline's category
// and heading checks score shapes with it).
std::shared_ptr<const field::FieldWeights> plainFieldWeights(FieldModel& model);

}  // namespace dtf::nets

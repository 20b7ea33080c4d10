#include "nets/field/config.h"

#include <limits>

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/training/config_fields.h"
#include "core/training/learning_rate.h"

namespace dtf::nets {
namespace {

const ConfigFields<FieldConfig>& fields() {
  static const ConfigFields<FieldConfig> table = [] {
    using C = FieldConfig;
    constexpr double kMaxInt = std::numeric_limits<int>::max();
    ConfigFields<C> f;
    f.field("template_width", &C::templateWidth, 1, kMaxInt)
        .field("template_depth", &C::templateDepth, 1, kMaxInt)
        .field("template_code_dim", &C::templateCodeDim, 1, kMaxInt)
        .field("deform_width", &C::deformWidth, 1, kMaxInt)
        .field("deform_depth", &C::deformDepth, 1, kMaxInt)
        .field("deform_code_dim", &C::deformCodeDim, 1, kMaxInt)
        .field("sdf_clamp", &C::sdfClamp)
        .field("instances_per_step", &C::instancesPerStep, 1, kMaxInt)
        .field("points_per_instance", &C::pointsPerInstance, 1, kMaxInt)
        .field("surface_fraction", &C::surfaceFraction, 0, 1)
        .field("stage1_steps", &C::stage1Steps, 0, kMaxInt)
        .field("stage1_net_lr", &C::stage1NetLr)
        .field("stage1_code_lr", &C::stage1CodeLr)
        .field("code_regularization", &C::codeRegularization)
        .field("code_init_std", &C::codeInitStd)
        .field("stage2_steps", &C::stage2Steps, 0, kMaxInt)
        .field("stage2_net_lr", &C::stage2NetLr)
        .field("stage2_code_lr", &C::stage2CodeLr)
        .field("template_fine_tune_lr", &C::templateFineTuneLr)
        .field("correction_weight", &C::correctionWeight)
        .field("offset_weight", &C::offsetWeight)
        .field("smoothness_weight", &C::smoothnessWeight)
        .field("smoothness_step", &C::smoothnessStep)
        .field("inference_steps", &C::inferenceSteps, 0, kMaxInt)
        .field("inference_points", &C::inferencePoints, 1, kMaxInt)
        .field("inference_lr", &C::inferenceLr)
        .field("inference_code_regularization", &C::inferenceCodeRegularization)
        .field("checkpoint_every", &C::checkpointEvery, 0, kMaxInt)
        .field("log_every", &C::logEvery, 0, kMaxInt)
        .field("seed", &C::seed)
        .check([](const C& c, const std::string& where) {
          if (c.sdfClamp <= 0) throw InputError(where, "field 'sdf_clamp' must be positive");
          checkLearningRate(c.stage1NetLr, "stage1_net_lr", where);
          checkLearningRate(c.stage1CodeLr, "stage1_code_lr", where);
          checkLearningRate(c.stage2NetLr, "stage2_net_lr", where);
          checkLearningRate(c.stage2CodeLr, "stage2_code_lr", where);
          checkLearningRate(c.templateFineTuneLr, "template_fine_tune_lr", where, true);
          checkLearningRate(c.inferenceLr, "inference_lr", where);
        });
    return f;
  }();
  return table;
}

}  // namespace

FieldConfig fieldConfigFromJson(const nlohmann::json& j, const std::string& where) { return fields().read(j, where); }

nlohmann::json fieldConfigToJson(const FieldConfig& c) { return fields().write(c); }

FieldConfig loadFieldConfig(const std::filesystem::path& file) {
  const nlohmann::json j = readJsonFile(file);
  return fieldConfigFromJson(j, file.string());
}

bool sameArchitecture(const FieldConfig& a, const FieldConfig& b) {
  return a.templateWidth == b.templateWidth && a.templateDepth == b.templateDepth &&
         a.templateCodeDim == b.templateCodeDim && a.deformWidth == b.deformWidth &&
         a.deformDepth == b.deformDepth && a.deformCodeDim == b.deformCodeDim;
}

}  // namespace dtf::nets

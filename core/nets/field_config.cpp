#include "core/nets/field_config.h"

#include <fstream>
#include <functional>
#include <map>

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/nets/training_learning_rate.h"

namespace dtf::nets {
namespace {

// One table of (key, field) drives both directions, so reading and writing cannot drift apart.
template <typename F>
void forEachField(FieldConfig& c, F&& f) {
  f("template_width", c.templateWidth);
  f("template_depth", c.templateDepth);
  f("template_code_dim", c.templateCodeDim);
  f("deform_width", c.deformWidth);
  f("deform_depth", c.deformDepth);
  f("deform_code_dim", c.deformCodeDim);
  f("sdf_clamp", c.sdfClamp);
  f("instances_per_step", c.instancesPerStep);
  f("points_per_instance", c.pointsPerInstance);
  f("surface_fraction", c.surfaceFraction);
  f("stage1_steps", c.stage1Steps);
  f("stage1_net_lr", c.stage1NetLr);
  f("stage1_code_lr", c.stage1CodeLr);
  f("code_regularization", c.codeRegularization);
  f("code_init_std", c.codeInitStd);
  f("stage2_steps", c.stage2Steps);
  f("stage2_net_lr", c.stage2NetLr);
  f("stage2_code_lr", c.stage2CodeLr);
  f("template_fine_tune_lr", c.templateFineTuneLr);
  f("correction_weight", c.correctionWeight);
  f("offset_weight", c.offsetWeight);
  f("smoothness_weight", c.smoothnessWeight);
  f("smoothness_step", c.smoothnessStep);
  f("inference_steps", c.inferenceSteps);
  f("inference_points", c.inferencePoints);
  f("inference_lr", c.inferenceLr);
  f("inference_code_regularization", c.inferenceCodeRegularization);
  f("checkpoint_every", c.checkpointEvery);
  f("log_every", c.logEvery);
  f("seed", c.seed);
}

template <typename T>
void readValue(const nlohmann::json& v, T& out, const std::string& where, const std::string& key) {
  if (!v.is_number()) throw InputError(where, "field '" + key + "' must be a number");
  if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer()) throw InputError(where, "field '" + key + "' must be an integer");
    if (v.get<long long>() < 0) throw InputError(where, "field '" + key + "' must not be negative");
  }
  out = v.get<T>();
}

}  // namespace

FieldConfig fieldConfigFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where, "a field config must be a JSON object");
  FieldConfig c;
  std::map<std::string, bool> known;
  forEachField(c, [&](const char* key, auto& field) {
    known[key] = true;
    if (j.contains(key)) readValue(j.at(key), field, where, key);
  });
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key()) && it.key().rfind("_", 0) != 0)  // "_comment" style keys are allowed
      throw InputError(where, "unknown field '" + it.key() + "'");
  auto positive = [&](int v, const char* key) {
    if (v <= 0) throw InputError(where, std::string("field '") + key + "' must be positive");
  };
  positive(c.templateWidth, "template_width");
  positive(c.templateDepth, "template_depth");
  positive(c.templateCodeDim, "template_code_dim");
  positive(c.deformWidth, "deform_width");
  positive(c.deformDepth, "deform_depth");
  positive(c.deformCodeDim, "deform_code_dim");
  positive(c.instancesPerStep, "instances_per_step");
  positive(c.pointsPerInstance, "points_per_instance");
  positive(c.inferencePoints, "inference_points");
  if (c.sdfClamp <= 0) throw InputError(where, "field 'sdf_clamp' must be positive");
  if (c.surfaceFraction < 0 || c.surfaceFraction > 1)
    throw InputError(where, "field 'surface_fraction' must be in [0, 1]");
  checkLearningRate(c.stage1NetLr, "stage1_net_lr", where);
  checkLearningRate(c.stage1CodeLr, "stage1_code_lr", where);
  checkLearningRate(c.stage2NetLr, "stage2_net_lr", where);
  checkLearningRate(c.stage2CodeLr, "stage2_code_lr", where);
  checkLearningRate(c.templateFineTuneLr, "template_fine_tune_lr", where, true);
  checkLearningRate(c.inferenceLr, "inference_lr", where);
  return c;
}

nlohmann::json fieldConfigToJson(const FieldConfig& config) {
  FieldConfig c = config;
  nlohmann::json j = nlohmann::json::object();
  forEachField(c, [&](const char* key, auto& field) { j[key] = field; });
  return j;
}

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

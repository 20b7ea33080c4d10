// Hyper-parameters of the deformable template field and its two-stage training, read from a JSON
// config (assets/field/*.json). Header free of libtorch so commands and tools can read configs.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

namespace dtf::nets {

struct FieldConfig {
  // Template network T(p, z) -> s: DeepSDF-style MLP, code re-injected at the middle layer.
  int templateWidth = 128;
  int templateDepth = 5;  // hidden layers
  int templateCodeDim = 64;
  // Deformation network D(p, v) -> (o, ds).
  int deformWidth = 128;
  int deformDepth = 4;
  int deformCodeDim = 32;
  float sdfClamp = 0.1f;  // targets and predictions are compared through clamp * tanh(s / clamp)

  // Batches: instancesPerStep shapes, pointsPerInstance samples each; surfaceFraction of them are
  // surface points with target 0, the rest volume samples with their true SDF.
  int instancesPerStep = 16;
  int pointsPerInstance = 512;
  float surfaceFraction = 0.2f;

  // Stage 1: T and the per-instance codes z.
  int stage1Steps = 3000;
  float stage1NetLr = 1e-3f;
  float stage1CodeLr = 2e-3f;
  float codeRegularization = 1e-4f;  // weight of mean ||z||^2 (and ||v||^2 in stage 2)
  float codeInitStd = 0.01f;

  // Stage 2: D and the per-instance codes v, T and g frozen unless templateFineTuneLr > 0.
  int stage2Steps = 3000;
  float stage2NetLr = 1e-3f;
  float stage2CodeLr = 2e-3f;
  float templateFineTuneLr = 0.0f;
  float correctionWeight = 0.05f;   // mean |ds|: keeps corrections small, so offsets do the work
  float offsetWeight = 0.01f;       // mean ||o||^2
  float smoothnessWeight = 0.002f;  // mean ||o(p + e) - o(p)||^2 / |e|^2 (finite-difference Jacobian)
  float smoothnessStep = 0.02f;     // |e|

  // Code inference for unseen shapes (back-propagation through the frozen field).
  int inferenceSteps = 200;
  int inferencePoints = 2048;
  float inferenceLr = 5e-3f;
  float inferenceCodeRegularization = 1e-3f;

  int checkpointEvery = 500;  // steps
  int logEvery = 25;          // steps between CSV rows
  unsigned seed = 1;
};

// Missing keys keep their defaults; unknown keys and bad values throw InputError naming `where`.
FieldConfig fieldConfigFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json fieldConfigToJson(const FieldConfig& c);
// Throws InputError naming the file when it is missing or not valid JSON.
FieldConfig loadFieldConfig(const std::filesystem::path& file);

// True when the two configs describe networks of the same shape (what a saved model must match).
bool sameArchitecture(const FieldConfig& a, const FieldConfig& b);

}  // namespace dtf::nets

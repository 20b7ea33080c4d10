// Hyper-parameters of the pose regression network and its training, read from JSON
// (assets/pose/*.json). Every training strategy of the paper (3.4) is a switch here so that the
// ablation of its Table 3 is a set of configs, not code edits.
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "nets/pointnet/encoder.h"

namespace dtf::nets {

struct PoseStrategies {
  bool poseChamfer = true;        // L_pose: Chamfer of model points under predicted vs true sRT
  bool shapeInvariant = true;     // L_t-r through the frozen template network (needs a field)
  bool viewpointSampling = true;  // extra partial clouds from a hemisphere of viewpoints
  bool residual = true;           // s = s_res + mean size, t = t_res + mean of points (else direct)
  bool useCodes = true;           // feed [g, v] to the heads (else a category one-hot only)
  // Finer switches under useCodes, for the ablation of the template and the deformation network
  // (paper Table 3, cases 3-5): drop g (the template network's category code) or v (the
  // deformation network's instance code) from the heads' input.
  bool useTemplateCode = true;
  bool useDeformationCode = true;
  bool directLoss = true;         // L1 on R (y axis only for symmetric), t and size; not in the paper
};

struct PoseLossWeights {
  double pose = 10.0;  // the paper's lambda_1
  double tr = 2.0;     // the paper's lambda_2 (shape-invariant)
  double rotation = 1.0, translation = 1.0, size = 1.0;  // the direct terms
};

struct PoseTrainingOptions {
  int64_t steps = 3000;
  int64_t batch = 32;
  double learningRate = 1e-3;
  double learningRateFinal = 1e-4;  // cosine decay from learningRate to this
  int64_t modelPoints = 256;        // surface points per instance for L_pose
  int64_t shapeInvariantPoints = 256;
  int64_t viewsPerInstance = 12;    // viewpoint sampling: hemisphere views per training instance
  double viewFraction = 0.3;        // share of each batch drawn from the viewpoint-sampled clouds
  int64_t minPoints = 32;           // objects with fewer valid depth points are skipped
  int64_t logEvery = 20;
  int64_t checkpointEvery = 200;
  uint64_t seed = 1;
  // Not in the JSON: stop after this step (0: run to `steps`) with a checkpoint, as an interrupted
  // run would leave it; `dtf train pose --stop-after` uses it to split a run over sessions.
  int64_t stopAfterStep = 0;
};

struct PoseConfig {
  int64_t points = 512;  // points per object fed to the encoder (resampled)
  PointNetEncoderOptions encoder;
  int64_t headWidth = 256;
  PoseStrategies strategies;
  PoseLossWeights weights;
  PoseTrainingOptions training;

  nlohmann::json toJson() const;
};

// Missing keys keep their defaults; unknown keys, wrong types and out-of-range values throw
// InputError naming `where` (core/training/config_fields.h).
PoseConfig poseConfigFromJson(const nlohmann::json& j, const std::string& where);
PoseConfig readPoseConfig(const std::filesystem::path& file);

}  // namespace dtf::nets

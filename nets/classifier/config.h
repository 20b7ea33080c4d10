// Hyper-parameters of the point-cloud category classifier (nets/classifier/network.h) and its
// training, read from JSON (assets/classifier/classifier.json).
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace dtf::nets {

struct PointClassifierEncoder {
  int64_t sa1Centroids = 64, sa2Centroids = 16, neighbours = 24;
  double sa1Radius = 0.15, sa2Radius = 0.3;  // in normalised units (metres / scaleM)
  int64_t width = 32;                        // SA1 w,w,2w; SA2 2w,2w,4w; global 4w,8w
  int64_t headWidth = 128;
};

// How a ground-truth cloud is spoiled into one the detector's masks would give (mask edges that
// take in the table or a neighbour, masks that miss part of the object, depth noise).
struct PointClassifierAugmentation {
  double bleedProbability = 0.5;  // chance a cloud gets foreign points
  double maxBleedFraction = 0.2;  // of its points, from another object placed beside it
  double cutProbability = 0.5;    // chance a cloud loses the points on one side of a plane
  double maxCutFraction = 0.3;
  double noiseM = 0.002;          // Gaussian jitter of every point
};

struct PointClassifierTraining {
  int64_t steps = 3000;
  int64_t batch = 32;
  double learningRate = 2e-3;
  double learningRateFinal = 5e-5;  // cosine decay to this
  int64_t minPoints = 32;           // objects with fewer valid depth points are not trained on
  int64_t logEvery = 20;
  int64_t checkpointEvery = 200;
  uint64_t seed = 1;
  // Not in the JSON: stop after this step (0: run to `steps`) with a checkpoint, as an
  // interrupted run would leave it (the resume test's interruption).
  int64_t stopAfterStep = 0;
};

struct PointClassifierConfig {
  int64_t points = 256;   // points per object fed to the encoder (resampled)
  // Points are centred on their component-wise median and divided by this, one scale for every
  // category: an object's metric size is part of what tells a can from a bottle.
  double scaleM = 0.25;
  // A seventh class, "none of the six": the scenes' distractors (NOCS class 0), which the detector
  // sometimes takes for objects. A classifier without it (v1, assets/classifier/COMMAND.md) has six outputs.
  bool distractorClass = false;
  PointClassifierEncoder encoder;
  PointClassifierAugmentation augmentation;
  PointClassifierTraining training;

  int classes() const { return distractorClass ? 7 : 6; }
  nlohmann::json toJson() const;
};

// Missing keys keep their defaults; unknown keys, wrong types and out-of-range values throw
// InputError naming `where`.
PointClassifierConfig pointClassifierConfigFromJson(const nlohmann::json& j, const std::string& where);
PointClassifierConfig readPointClassifierConfig(const std::filesystem::path& file);

}  // namespace dtf::nets

#include "core/nets/point_classifier_config.h"

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/nets/config_fields.h"
#include "core/nets/training_learning_rate.h"

namespace dtf::nets {

namespace {
using nlohmann::json;

void checkProbability(double p, const char* key, const std::string& where) {
  if (!(p >= 0 && p <= 1)) throw InputError(where, std::string(key) + " must be in [0, 1], got " + std::to_string(p));
}
}  // namespace

json PointClassifierConfig::toJson() const {
  return json{{"points", points},
              {"scale_m", scaleM},
              {"distractor_class", distractorClass},
              {"encoder",
               {{"sa1_centroids", encoder.sa1Centroids},
                {"sa2_centroids", encoder.sa2Centroids},
                {"neighbours", encoder.neighbours},
                {"sa1_radius", encoder.sa1Radius},
                {"sa2_radius", encoder.sa2Radius},
                {"width", encoder.width},
                {"head_width", encoder.headWidth}}},
              {"augmentation",
               {{"bleed_probability", augmentation.bleedProbability},
                {"max_bleed_fraction", augmentation.maxBleedFraction},
                {"cut_probability", augmentation.cutProbability},
                {"max_cut_fraction", augmentation.maxCutFraction},
                {"noise_m", augmentation.noiseM}}},
              {"training",
               {{"steps", training.steps},
                {"batch", training.batch},
                {"lr", training.learningRate},
                {"lr_final", training.learningRateFinal},
                {"min_points", training.minPoints},
                {"log_every", training.logEvery},
                {"checkpoint_every", training.checkpointEvery},
                {"seed", training.seed}}}};
}

PointClassifierConfig pointClassifierConfigFromJson(const json& j, const std::string& where) {
  PointClassifierConfig c;
  checkKeys(j, {"points", "scale_m", "distractor_class", "encoder", "augmentation", "training", "comment"}, where);
  readField(j, "points", c.points, where);
  readField(j, "scale_m", c.scaleM, where);
  readField(j, "distractor_class", c.distractorClass, where);
  if (j.contains("encoder")) {
    const json& e = j["encoder"];
    const std::string w = where + " encoder";
    checkKeys(e, {"sa1_centroids", "sa2_centroids", "neighbours", "sa1_radius", "sa2_radius", "width", "head_width"}, w);
    readField(e, "sa1_centroids", c.encoder.sa1Centroids, w);
    readField(e, "sa2_centroids", c.encoder.sa2Centroids, w);
    readField(e, "neighbours", c.encoder.neighbours, w);
    readField(e, "sa1_radius", c.encoder.sa1Radius, w);
    readField(e, "sa2_radius", c.encoder.sa2Radius, w);
    readField(e, "width", c.encoder.width, w);
    readField(e, "head_width", c.encoder.headWidth, w);
  }
  if (j.contains("augmentation")) {
    const json& a = j["augmentation"];
    const std::string w = where + " augmentation";
    checkKeys(a, {"bleed_probability", "max_bleed_fraction", "cut_probability", "max_cut_fraction", "noise_m"}, w);
    readField(a, "bleed_probability", c.augmentation.bleedProbability, w);
    readField(a, "max_bleed_fraction", c.augmentation.maxBleedFraction, w);
    readField(a, "cut_probability", c.augmentation.cutProbability, w);
    readField(a, "max_cut_fraction", c.augmentation.maxCutFraction, w);
    readField(a, "noise_m", c.augmentation.noiseM, w);
    checkProbability(c.augmentation.bleedProbability, "bleed_probability", w);
    checkProbability(c.augmentation.maxBleedFraction, "max_bleed_fraction", w);
    checkProbability(c.augmentation.cutProbability, "cut_probability", w);
    checkProbability(c.augmentation.maxCutFraction, "max_cut_fraction", w);
    if (!(c.augmentation.noiseM >= 0)) throw InputError(w, "noise_m must be >= 0");
  }
  if (j.contains("training")) {
    const json& t = j["training"];
    const std::string w = where + " training";
    checkKeys(t, {"steps", "batch", "lr", "lr_final", "min_points", "log_every", "checkpoint_every", "seed"}, w);
    readField(t, "steps", c.training.steps, w);
    readField(t, "batch", c.training.batch, w);
    readField(t, "lr", c.training.learningRate, w);
    readField(t, "lr_final", c.training.learningRateFinal, w);
    readField(t, "min_points", c.training.minPoints, w);
    readField(t, "log_every", c.training.logEvery, w);
    readField(t, "checkpoint_every", c.training.checkpointEvery, w);
    readField(t, "seed", c.training.seed, w);
    if (c.training.batch < 1 || c.training.steps < 0 || c.training.logEvery < 1 || c.training.checkpointEvery < 1)
      throw InputError(w, "batch, log_every and checkpoint_every must be >= 1 and steps >= 0");
    checkLearningRate(c.training.learningRate, "lr", w);
    checkLearningRate(c.training.learningRateFinal, "lr_final", w, true);
  }
  if (c.points < 16) throw InputError(where, "points must be at least 16");
  if (!(c.scaleM > 0)) throw InputError(where, "scale_m must be > 0");
  const PointClassifierEncoder& e = c.encoder;
  if (e.sa1Centroids > c.points || e.sa2Centroids > e.sa1Centroids || e.sa2Centroids < 1)
    throw InputError(where, "encoder centroids must satisfy 1 <= sa2_centroids <= sa1_centroids <= points");
  if (e.width < 1 || e.headWidth < 1 || e.neighbours < 1 || !(e.sa1Radius > 0) || !(e.sa2Radius > 0))
    throw InputError(where, "encoder widths, neighbours and radii must be positive");
  return c;
}

PointClassifierConfig readPointClassifierConfig(const std::filesystem::path& file) {
  return pointClassifierConfigFromJson(readJsonFile(file), file.string());
}

}  // namespace dtf::nets

#include "nets/classifier/config.h"

#include <limits>

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/training/config_fields.h"
#include "core/training/schedule_fields.h"
#include "nets/pointnet/encoder_fields.h"

namespace dtf::nets {

using nlohmann::json;

namespace {

const ConfigFields<PointClassifierConfig>& classifierFields() {
  static const ConfigFields<PointClassifierConfig> table = [] {
    ConfigFields<PointClassifierEncoder> encoder = setAbstractionFields<PointClassifierEncoder>();
    encoder.field("head_width", &PointClassifierEncoder::headWidth, 1, 1e9);
    ConfigFields<PointClassifierAugmentation> augmentation;
    augmentation.field("bleed_probability", &PointClassifierAugmentation::bleedProbability, 0, 1)
        .field("max_bleed_fraction", &PointClassifierAugmentation::maxBleedFraction, 0, 1)
        .field("cut_probability", &PointClassifierAugmentation::cutProbability, 0, 1)
        .field("max_cut_fraction", &PointClassifierAugmentation::maxCutFraction, 0, 1)
        .field("noise_m", &PointClassifierAugmentation::noiseM, 0, std::numeric_limits<double>::infinity());
    ConfigFields<PointClassifierConfig> t;
    t.field("points", &PointClassifierConfig::points)
        .field("scale_m", &PointClassifierConfig::scaleM)
        .field("distractor_class", &PointClassifierConfig::distractorClass)
        .section("encoder", &PointClassifierConfig::encoder, encoder)
        .section("augmentation", &PointClassifierConfig::augmentation, augmentation)
        .section("training", &PointClassifierConfig::training, trainingScheduleFields<PointClassifierTraining>())
        .check([](const PointClassifierConfig& c, const std::string& where) {
          checkEncoderCentroids(c.points, c.encoder.sa1Centroids, c.encoder.sa2Centroids, where);
          if (!(c.scaleM > 0)) throw InputError(where, "scale_m must be > 0");
        });
    return t;
  }();
  return table;
}

}  // namespace

json PointClassifierConfig::toJson() const { return classifierFields().write(*this); }

PointClassifierConfig pointClassifierConfigFromJson(const json& j, const std::string& where) {
  return classifierFields().read(j, where);
}

PointClassifierConfig readPointClassifierConfig(const std::filesystem::path& file) {
  return pointClassifierConfigFromJson(readJsonFile(file), file.string());
}

}  // namespace dtf::nets

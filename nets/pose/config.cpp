#include "nets/pose/config.h"

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/training/config_fields.h"
#include "core/training/schedule_fields.h"
#include "nets/pointnet/encoder_fields.h"

namespace dtf::nets {

using nlohmann::json;

namespace {

const ConfigFields<PoseConfig>& poseFields() {
  static const ConfigFields<PoseConfig> table = [] {
    ConfigFields<PointNetEncoderOptions> encoder = setAbstractionFields<PointNetEncoderOptions>();
    encoder.field("feature_dim", &PointNetEncoderOptions::featureDim, 1, 1e9);
    ConfigFields<PoseStrategies> strategies;
    strategies.field("pose_chamfer", &PoseStrategies::poseChamfer)
        .field("shape_invariant", &PoseStrategies::shapeInvariant)
        .field("viewpoint_sampling", &PoseStrategies::viewpointSampling)
        .field("residual", &PoseStrategies::residual)
        .field("use_codes", &PoseStrategies::useCodes)
        .field("use_template_code", &PoseStrategies::useTemplateCode)
        .field("use_deformation_code", &PoseStrategies::useDeformationCode)
        .field("direct_loss", &PoseStrategies::directLoss);
    ConfigFields<PoseLossWeights> weights;
    weights.field("pose", &PoseLossWeights::pose)
        .field("t_r", &PoseLossWeights::tr)
        .field("rotation", &PoseLossWeights::rotation)
        .field("translation", &PoseLossWeights::translation)
        .field("size", &PoseLossWeights::size);
    ConfigFields<PoseTrainingOptions> training = trainingScheduleFields<PoseTrainingOptions>();
    training.field("model_points", &PoseTrainingOptions::modelPoints)
        .field("shape_invariant_points", &PoseTrainingOptions::shapeInvariantPoints)
        .field("views_per_instance", &PoseTrainingOptions::viewsPerInstance)
        .field("view_fraction", &PoseTrainingOptions::viewFraction);
    ConfigFields<PoseConfig> t;
    t.field("points", &PoseConfig::points)
        .section("encoder", &PoseConfig::encoder, encoder)
        .field("head_width", &PoseConfig::headWidth, 1, 1e9)
        .section("strategies", &PoseConfig::strategies, strategies)
        .section("loss_weights", &PoseConfig::weights, weights)
        .section("training", &PoseConfig::training, training)
        // Never read (refinement iterations are a pipeline option); older pose manifests carry it.
        .retired("refine_iterations")
        .check([](const PoseConfig& c, const std::string& where) {
          checkEncoderCentroids(c.points, c.encoder.sa1Centroids, c.encoder.sa2Centroids, where);
        });
    return t;
  }();
  return table;
}

}  // namespace

json PoseConfig::toJson() const { return poseFields().write(*this); }

PoseConfig poseConfigFromJson(const json& j, const std::string& where) { return poseFields().read(j, where); }

PoseConfig readPoseConfig(const std::filesystem::path& file) {
  const json j = readJsonFile(file);
  return poseConfigFromJson(j, file.string());
}

}  // namespace dtf::nets

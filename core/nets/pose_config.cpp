#include "core/nets/pose_config.h"

#include <fstream>

#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/nets/config_fields.h"
#include "core/nets/training_learning_rate.h"

namespace dtf::nets {

using nlohmann::json;

json PoseConfig::toJson() const {
  return json{
      {"points", points},
      {"encoder",
       {{"sa1_centroids", encoder.sa1Centroids},
        {"sa2_centroids", encoder.sa2Centroids},
        {"neighbours", encoder.neighbours},
        {"sa1_radius", encoder.sa1Radius},
        {"sa2_radius", encoder.sa2Radius},
        {"width", encoder.width},
        {"feature_dim", encoder.featureDim}}},
      {"head_width", headWidth},
      {"strategies",
       {{"pose_chamfer", strategies.poseChamfer},
        {"shape_invariant", strategies.shapeInvariant},
        {"viewpoint_sampling", strategies.viewpointSampling},
        {"residual", strategies.residual},
        {"use_codes", strategies.useCodes},
        {"use_template_code", strategies.useTemplateCode},
        {"use_deformation_code", strategies.useDeformationCode},
        {"direct_loss", strategies.directLoss}}},
      {"loss_weights",
       {{"pose", weights.pose},
        {"t_r", weights.tr},
        {"rotation", weights.rotation},
        {"translation", weights.translation},
        {"size", weights.size}}},
      {"training",
       {{"steps", training.steps},
        {"batch", training.batch},
        {"lr", training.learningRate},
        {"lr_final", training.learningRateFinal},
        {"model_points", training.modelPoints},
        {"shape_invariant_points", training.shapeInvariantPoints},
        {"views_per_instance", training.viewsPerInstance},
        {"view_fraction", training.viewFraction},
        {"min_points", training.minPoints},
        {"log_every", training.logEvery},
        {"checkpoint_every", training.checkpointEvery},
        {"seed", training.seed}}},
      {"refine_iterations", refineIterations}};
}

PoseConfig poseConfigFromJson(const json& j, const std::string& where) {
  PoseConfig c;
  checkKeys(j, {"points", "encoder", "head_width", "strategies", "loss_weights", "training", "refine_iterations",
                "comment"},
            where);
  readField(j, "points", c.points, where);
  readField(j, "head_width", c.headWidth, where);
  readField(j, "refine_iterations", c.refineIterations, where);
  if (j.contains("encoder")) {
    const json& e = j["encoder"];
    const std::string w = where + " encoder";
    checkKeys(e, {"sa1_centroids", "sa2_centroids", "neighbours", "sa1_radius", "sa2_radius", "width", "feature_dim"}, w);
    readField(e, "sa1_centroids", c.encoder.sa1Centroids, w);
    readField(e, "sa2_centroids", c.encoder.sa2Centroids, w);
    readField(e, "neighbours", c.encoder.neighbours, w);
    readField(e, "sa1_radius", c.encoder.sa1Radius, w);
    readField(e, "sa2_radius", c.encoder.sa2Radius, w);
    readField(e, "width", c.encoder.width, w);
    readField(e, "feature_dim", c.encoder.featureDim, w);
  }
  if (j.contains("strategies")) {
    const json& s = j["strategies"];
    const std::string w = where + " strategies";
    checkKeys(s,
              {"pose_chamfer", "shape_invariant", "viewpoint_sampling", "residual", "use_codes", "use_template_code",
               "use_deformation_code", "direct_loss"},
              w);
    readField(s, "pose_chamfer", c.strategies.poseChamfer, w);
    readField(s, "shape_invariant", c.strategies.shapeInvariant, w);
    readField(s, "viewpoint_sampling", c.strategies.viewpointSampling, w);
    readField(s, "residual", c.strategies.residual, w);
    readField(s, "use_codes", c.strategies.useCodes, w);
    readField(s, "use_template_code", c.strategies.useTemplateCode, w);
    readField(s, "use_deformation_code", c.strategies.useDeformationCode, w);
    readField(s, "direct_loss", c.strategies.directLoss, w);
  }
  if (j.contains("loss_weights")) {
    const json& s = j["loss_weights"];
    const std::string w = where + " loss_weights";
    checkKeys(s, {"pose", "t_r", "rotation", "translation", "size"}, w);
    readField(s, "pose", c.weights.pose, w);
    readField(s, "t_r", c.weights.tr, w);
    readField(s, "rotation", c.weights.rotation, w);
    readField(s, "translation", c.weights.translation, w);
    readField(s, "size", c.weights.size, w);
  }
  if (j.contains("training")) {
    const json& s = j["training"];
    const std::string w = where + " training";
    checkKeys(s, {"steps", "batch", "lr", "lr_final", "model_points", "shape_invariant_points", "views_per_instance",
                  "view_fraction", "min_points", "log_every", "checkpoint_every", "seed"},
              w);
    readField(s, "steps", c.training.steps, w);
    readField(s, "batch", c.training.batch, w);
    readField(s, "lr", c.training.learningRate, w);
    readField(s, "lr_final", c.training.learningRateFinal, w);
    readField(s, "model_points", c.training.modelPoints, w);
    readField(s, "shape_invariant_points", c.training.shapeInvariantPoints, w);
    readField(s, "views_per_instance", c.training.viewsPerInstance, w);
    readField(s, "view_fraction", c.training.viewFraction, w);
    readField(s, "min_points", c.training.minPoints, w);
    readField(s, "log_every", c.training.logEvery, w);
    readField(s, "checkpoint_every", c.training.checkpointEvery, w);
    readField(s, "seed", c.training.seed, w);
    checkLearningRate(c.training.learningRate, "lr", w);
    checkLearningRate(c.training.learningRateFinal, "lr_final", w, true);
  }
  if (c.points < 16) throw InputError(where, "points must be at least 16");
  if (c.encoder.sa1Centroids > c.points || c.encoder.sa2Centroids > c.encoder.sa1Centroids || c.encoder.sa2Centroids < 1)
    throw InputError(where, "encoder centroids must satisfy 1 <= sa2_centroids <= sa1_centroids <= points");
  if (c.training.batch < 1 || c.training.steps < 0) throw InputError(where, "training batch must be >= 1, steps >= 0");
  return c;
}

PoseConfig readPoseConfig(const std::filesystem::path& file) {
  const json j = readJsonFile(file);
  return poseConfigFromJson(j, file.string());
}

}  // namespace dtf::nets

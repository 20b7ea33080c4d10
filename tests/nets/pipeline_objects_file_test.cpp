// `dtf eval --objects DIR`: the true and predicted objects the evaluation scored, written in the
// format of `dtf metrics`, must score the same again when read back, and carry what the pipeline
// knew of each prediction.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/eval/eval_file.h"
#include "nets/classifier/model_io.h"
#include "nets/detector/model.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/evaluation.h"
#include "nets/pose/model_io.h"

using namespace dtf;
using namespace dtf::nets;

TEST(PipelineObjectsFile, ScoresTheSameWhenReadBackAndKeepsTheClassifiersOpinion) {
  torch::set_num_threads(1);
  const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  const auto dir = std::filesystem::temp_directory_path() / ("dtf_objects_file_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "set" / "scenes");
  std::filesystem::create_directory_symlink(assets / "demo" / "clean", dir / "set" / "scenes" / "test");

  FieldModel field = loadFieldModel(assets / "field/model");
  PoseNetwork pose = loadPoseModel(assets / "pose");
  DetectorModel detector = DetectorModel::load((assets / "detector").string(), torch::kCPU);
  PipelineEvalOptions o;
  o.chamfer = false;
  o.pipeline.pointCategory.classifier = std::make_shared<PointClassifier>(loadPointClassifier(assets / "classifier"));
  PipelineEvaluation ev = evaluatePipeline(&detector, pose, field, dir / "set", "test", o);
  ASSERT_EQ(ev.frames, 4);

  writePipelineObjects(dir / "objects", ev);
  const auto truths = readEvalFile(dir / "objects" / "gt.json", EvalFileKind::GroundTruth);
  const auto predictions = readEvalFile(dir / "objects" / "pred.json", EvalFileKind::Prediction);
  ASSERT_EQ(predictions.size(), 4u);
  size_t predicted = 0;
  for (const EvalFrame& f : predictions) predicted += f.objects.size();
  EXPECT_GE(predicted, 10u);
  for (IouMode mode : {IouMode::Exact, IouMode::Nocs}) {
    const NocsMetrics again = evaluateNocs(truths, predictions, mode);
    const NocsMetrics& before = mode == IouMode::Exact ? ev.exact : ev.nocs;
    ASSERT_EQ(again.mAP.size(), before.mAP.size());
    for (size_t k = 0; k < again.mAP.size(); ++k) EXPECT_NEAR(again.mAP[k], before.mAP[k], 1e-6) << k;
  }
  // The extras `dtf metrics` ignores: the detector's name, the points and the seven probabilities.
  nlohmann::json pred;
  std::ifstream(dir / "objects" / "pred.json") >> pred;
  const nlohmann::json& first = pred["frames"][0]["objects"][0];
  EXPECT_TRUE(first.contains("detected_category"));
  EXPECT_GT(first["points"].get<int>(), 0);
  ASSERT_TRUE(first.contains("point_probabilities"));
  EXPECT_EQ(first["point_probabilities"].size(), 7u);
  EXPECT_EQ(first["heatmap_scores"].size(), 6u);
  std::filesystem::remove_all(dir);
}

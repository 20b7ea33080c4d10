// A loss that turns NaN or infinite stops training at that step with an error naming the step and
// the loss term, instead of training on to the end with NaN weights; and configs refuse learning
// rates that can only diverge.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "core/common/error.h"
#include "core/samples/pose_samples.h"
#include "core/training/divergence.h"
#include "nets/classifier/config.h"
#include "nets/classifier/trainer.h"
#include "nets/detector/trainer.h"
#include "nets/field/config.h"
#include "nets/field/trainer.h"
#include "nets/pose/config.h"
#include "nets/pose/trainer.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"
#include "field_test_shapes.h"
#include "pose_test_objects.h"

namespace dtf::nets {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("dtf_divergence_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

FieldConfig tinyField() {
  FieldConfig c = loadFieldConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/tiny.json");
  c.stage1Steps = 20;
  c.stage2Steps = 20;
  c.checkpointEvery = 5;
  return c;
}

// The message of the TrainingDiverged that f throws ("" when it throws none).
template <typename F>
std::string divergence(F&& f) {
  try {
    f();
  } catch (const TrainingDiverged& e) {
    return e.what();
  }
  return "";
}

TEST(TrainingDivergence, NaNSdfSamplesStopTheFieldAtTheFirstStepThatDrawsOne) {
  configureTorchThreads(1);
  std::vector<FieldShape> shapes = test::analyticShapes();
  for (float& v : shapes[0].samples.sdf) v = std::numeric_limits<float>::quiet_NaN();
  FieldModel model = makeFieldModel(tinyField(), shapes);
  const std::string message = divergence([&] { trainField(model, shapes, {}); });
  EXPECT_NE(message.find("stage 1 step 1 of 20: sdf loss is NaN"), std::string::npos) << message;
  // Stopped before the optimiser step: the weights it leaves are finite.
  for (const auto& p : model.net->parameters()) EXPECT_TRUE(torch::isfinite(p).all().item<bool>());
}

TEST(TrainingDivergence, AHugeLearningRateStopsTheFieldNamingTheStepAndTheLastCheckpoint) {
  configureTorchThreads(1);
  const std::vector<FieldShape> shapes = test::analyticShapes();
  FieldConfig c = tinyField();
  c.stage2NetLr = 1e30;  // set past the config reader, which refuses it
  FieldModel model = makeFieldModel(c, shapes);
  FieldTrainingOptions options;
  options.checkpointDir = freshDir("field");
  const std::string message = divergence([&] { trainField(model, shapes, options); });
  EXPECT_NE(message.find("stage 2 step "), std::string::npos) << message;
  EXPECT_NE(message.find(" loss is "), std::string::npos) << message;
  EXPECT_NE(message.find("learning rate 1e+30"), std::string::npos) << message;
  EXPECT_NE(message.find(options.checkpointDir.string()), std::string::npos) << message;
  std::filesystem::remove_all(options.checkpointDir);
}

TEST(TrainingDivergence, AHugeLearningRateStopsTheDetector) {
  configureTorchThreads(1);
  DetectorConfig c = toy::tinyDetectorConfig();
  c.steps = 10;
  c.learningRate = 1e30;
  const std::vector<DetectorFrame> frames = {toy::toyFrame(c, {{0, cv::Rect(8, 8, 16, 20)}}, 3)};
  torch::manual_seed(0);
  DetectorNet net(c);
  const std::string message = divergence([&] { trainDetector(net, frames, c, {}); });
  EXPECT_NE(message.find(" of 10: "), std::string::npos) << message;
  EXPECT_NE(message.find(" loss is "), std::string::npos) << message;
}

TEST(TrainingDivergence, AHugeLearningRateStopsThePoseTrainer) {
  torch::set_num_threads(1);
  const dtf::test::PoseToyData d = dtf::test::makePoseToyData(24, 3);
  PoseTrainerInputs in;
  in.config = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
  in.config.training.steps = 10;
  in.config.training.learningRate = in.config.training.learningRateFinal = 1e30;
  in.sceneSamples = d.samples;
  in.modelPoints = d.modelPoints;
  in.meanSizes = meanCategorySizes(d.samples);
  std::ostringstream log;
  const auto dir = freshDir("pose");
  const std::string message = divergence([&] { trainPoseNetwork(in, dir, torch::kCPU, false, log); });
  EXPECT_NE(message.find(" of 10: "), std::string::npos) << message;
  // Either a loss term turns NaN or, first, the rotation head's SVD meets non-finite features.
  EXPECT_TRUE(message.find(" loss is ") != std::string::npos || message.find("SVD got non-finite") != std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(dir / "pose.pt"));
  std::filesystem::remove_all(dir);
}

TEST(TrainingDivergence, AHugeLearningRateStopsThePointClassifier) {
  torch::set_num_threads(1);
  PointClassifierConfig c =
      readPointClassifierConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/classifier/tiny.json");
  c.training.steps = 10;
  c.training.learningRate = c.training.learningRateFinal = 1e30;
  const Eigen::Vector3d extents[6] = {{0.07, 0.24, 0.07}, {0.16, 0.06, 0.16}, {0.12, 0.08, 0.06},
                                      {0.07, 0.11, 0.07}, {0.32, 0.22, 0.25}, {0.12, 0.10, 0.09}};
  std::mt19937 rng(5);
  std::vector<PoseTrainingSample> train;
  for (int k = 0; k < 6; ++k) {
    PoseTrainingSample s;
    s.category = kCategories[static_cast<size_t>(k)];
    dtf::test::boxSurface(extents[k], 200, rng, s.points);
    for (auto& p : s.points) p = (extents[k].norm() * p.cast<double>() + Eigen::Vector3d(0, 0, 0.8)).cast<float>();
    train.push_back(std::move(s));
  }
  std::ostringstream log;
  const auto dir = freshDir("classifier");
  const std::string message = divergence([&] { trainPointClassifier(c, train, {}, dir, torch::kCPU, false, log); });
  EXPECT_NE(message.find(" of 10: cross-entropy loss is "), std::string::npos) << message;
  std::filesystem::remove_all(dir);
}

TEST(TrainingDivergence, ConfigsRefuseLearningRatesThatCanOnlyDiverge) {
  const auto dir = freshDir("configs");
  std::filesystem::create_directories(dir);
  auto expectRefused = [&](const std::string& name, const std::string& text, const std::string& key,
                           const std::function<void(const std::filesystem::path&)>& load) {
    const auto file = dir / name;
    std::ofstream(file) << text;
    try {
      load(file);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
    }
  };
  expectRefused("field.json", R"({"stage1_net_lr": 1e30})", "stage1_net_lr",
                [](const auto& f) { loadFieldConfig(f); });
  expectRefused("field_negative.json", R"({"stage2_code_lr": -0.001})", "stage2_code_lr",
                [](const auto& f) { loadFieldConfig(f); });
  expectRefused("pose.json", R"({"training": {"lr": 1e30}})", "lr", [](const auto& f) { readPoseConfig(f); });
  expectRefused("classifier.json", R"({"training": {"lr": 50}})", "lr",
                [](const auto& f) { readPointClassifierConfig(f); });
  // The shipped configs pass.
  EXPECT_NO_THROW(loadFieldConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.json"));
  EXPECT_NO_THROW(readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/pose.json"));
  EXPECT_NO_THROW(readPointClassifierConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/classifier/classifier.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dtf::nets

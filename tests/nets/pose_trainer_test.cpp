#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.h"
#include "core/samples/pose_samples.h"
#include "nets/pose/config.h"
#include "nets/pose/inference.h"
#include "nets/pose/model_io.h"
#include "nets/pose/trainer.h"
#include "tests/nets/pose_test_objects.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
PoseConfig tinyConfig() { return readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json"); }

std::filesystem::path freshDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("dtf_pose_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

int csvRows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  int n = -1;  // header
  while (std::getline(in, line)) ++n;
  return n;
}

PoseTrainerInputs toyInputs(int steps) {
  test::PoseToyData d = test::makePoseToyData(48, 3);
  PoseTrainerInputs in;
  in.config = tinyConfig();
  in.config.training.steps = steps;
  in.sceneSamples = d.samples;
  in.modelPoints = d.modelPoints;
  in.meanSizes = meanCategorySizes(d.samples);
  return in;
}
}  // namespace

TEST(PoseConfig, TinyConfigParsesAndRejectsUnknownKeys) {
  PoseConfig c = tinyConfig();
  EXPECT_EQ(c.points, 128);
  EXPECT_DOUBLE_EQ(c.weights.pose, 10.0);
  EXPECT_DOUBLE_EQ(c.weights.tr, 2.0);
  EXPECT_THROW(poseConfigFromJson(nlohmann::json{{"pointz", 3}}, "x.json"), InputError);
  EXPECT_THROW(poseConfigFromJson(nlohmann::json{{"strategies", {{"residual", "yes"}}}}, "x.json"), InputError);
  PoseConfig back = poseConfigFromJson(c.toJson(), "round trip");
  EXPECT_EQ(back.toJson(), c.toJson());
}

TEST(PoseTrainer, LowersItsLossInAFewSteps) {
  torch::set_num_threads(1);
  PoseTrainerInputs in = toyInputs(40);
  std::ostringstream log;
  auto dir = freshDir("lowers");
  PoseTrainingResult r = trainPoseNetwork(in, dir, torch::kCPU, false, log);
  EXPECT_EQ(r.steps, 40);
  EXPECT_LT(r.lastLoss, 0.9 * r.firstLoss) << "first " << r.firstLoss << " last " << r.lastLoss;
  EXPECT_EQ(csvRows(dir / "log.csv"), 8);
  EXPECT_TRUE(std::filesystem::exists(dir / "loss_curve.png"));

  // The saved model loads and gives proper poses of the right count.
  PoseNetwork net = loadPoseModel(dir);
  PoseQuery q{in.sceneSamples[0].category, in.sceneSamples[0].points, {}, {}};
  std::vector<ObjectPose> poses = estimatePoses(net, {q, q});
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR(poses[0].R.determinant(), 1.0, 1e-4);
  // Deterministic for a seed: each object's draws come from its own points (cloudSeed), so the
  // same query twice in one call agrees with itself, and two calls agree exactly.
  EXPECT_TRUE(poses[0].R.isApprox(poses[1].R, 1e-5));
  std::vector<ObjectPose> again = estimatePoses(net, {q, q});
  EXPECT_TRUE(again[1].R.isApprox(poses[1].R, 1e-9));
  EXPECT_GT(poses[0].size.minCoeff(), 0);
}

TEST(PoseTrainer, ResumesFromItsCheckpoint) {
  torch::set_num_threads(1);
  auto dir = freshDir("resume");
  std::ostringstream log;
  PoseTrainerInputs in = toyInputs(10);
  in.config.training.checkpointEvery = 5;
  trainPoseNetwork(in, dir, torch::kCPU, false, log);
  EXPECT_EQ(csvRows(dir / "log.csv"), 2);
  in.config.training.steps = 15;
  PoseTrainingResult r = trainPoseNetwork(in, dir, torch::kCPU, true, log);
  EXPECT_NE(log.str().find("resuming pose training at step 10"), std::string::npos) << log.str();
  EXPECT_EQ(csvRows(dir / "log.csv"), 3);
  EXPECT_EQ(r.steps, 15);
}

// An interrupted run resumed from its checkpoint ends with the same weights as the run that was
// never interrupted (same seed, one thread): weights, Adam state and every random draw carry over.
TEST(PoseTrainer, ResumedRunEqualsTheUninterruptedOne) {
  torch::set_num_threads(1);
  PoseTrainerInputs in = toyInputs(12);
  in.config.training.checkpointEvery = 4;
  in.config.training.logEvery = 2;
  std::ostringstream log;
  const auto whole = freshDir("whole"), parts = freshDir("parts");
  trainPoseNetwork(in, whole, torch::kCPU, false, log);
  PoseTrainerInputs interrupted = in;
  interrupted.config.training.stopAfterStep = 6;
  EXPECT_EQ(trainPoseNetwork(interrupted, parts, torch::kCPU, false, log).steps, 6);
  EXPECT_FALSE(std::filesystem::exists(parts / "pose.pt"));
  trainPoseNetwork(in, parts, torch::kCPU, true, log);
  PoseNetwork a = loadPoseModel(whole), b = loadPoseModel(parts);
  const auto pa = a->named_parameters(), pb = b->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) {
    const torch::Tensor* other = pb.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key() << " differs after resuming";
  }
  EXPECT_EQ(csvRows(whole / "log.csv"), csvRows(parts / "log.csv"));
}

TEST(PoseTrainer, DirectRegressionAblationTrainsToo) {
  torch::set_num_threads(1);
  PoseTrainerInputs in = toyInputs(30);
  in.config.strategies.residual = false;
  std::ostringstream log;
  PoseTrainingResult r = trainPoseNetwork(in, freshDir("direct"), torch::kCPU, false, log);
  EXPECT_LT(r.lastLoss, r.firstLoss);
}

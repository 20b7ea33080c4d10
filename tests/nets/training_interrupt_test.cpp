// Ctrl-C during training: the SIGINT handler raises a flag, the trainer finishes the step in
// progress, writes its checkpoint there and returns as interrupted; resuming that checkpoint ends
// with the very weights (and loss log) of the run that was never interrupted. For all four
// trainers, interrupted between two checkpoints and between two log rows.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/json_file.h"
#include "core/samples/pose_samples.h"
#include "core/training/interrupt.h"
#include "nets/classifier/model_io.h"
#include "nets/classifier/trainer.h"
#include "nets/detector/trainer.h"
#include "nets/field/model_io.h"
#include "nets/field/trainer.h"
#include "nets/pose/model_io.h"
#include "nets/pose/trainer.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"
#include "field_test_shapes.h"
#include "pose_test_objects.h"

namespace dtf::nets {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("dtf_interrupt_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// A test program started with SIGINT ignored (a background job of a shell without job control)
// would keep it ignored under TrainingInterruptScope, and raise(SIGINT) would do nothing.
class TrainingInterrupt : public ::testing::Test {
 protected:
  void SetUp() override {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
};

template <typename Named>
void expectSameTensors(const Named& a, const Named& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& item : a) {
    const torch::Tensor* other = b.find(item.key());
    ASSERT_NE(other, nullptr) << item.key();
    EXPECT_TRUE(torch::equal(item.value(), *other)) << item.key() << " differs after the interrupted run resumed";
  }
}

void expectSameState(torch::nn::Module& a, torch::nn::Module& b) {
  expectSameTensors(a.named_parameters(), b.named_parameters());
  expectSameTensors(a.named_buffers(), b.named_buffers());
}

// A trainer's log.csv without its last column (the wall-clock seconds, which differ run to run).
std::vector<std::string> lossColumns(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

TEST_F(TrainingInterrupt, TheHandlerRaisesTheFlagAndIsRemovedAfterItsScope) {
  {
    TrainingInterruptScope scope;
    EXPECT_FALSE(trainingInterruptRequested());
    std::raise(SIGINT);  // would end the test program without the handler
    EXPECT_TRUE(trainingInterruptRequested());
    EXPECT_EQ(trainingInterruptSignal(), SIGINT);
    EXPECT_EQ(interruptedExitStatus(), 130);
    EXPECT_EQ(trainingInterruptName(), "Ctrl-C");
    EXPECT_THROW(TrainingInterruptScope second, std::logic_error);
  }
  clearTrainingInterrupt();
  // An ignored signal stays ignored.
  std::signal(SIGINT, SIG_IGN);
  {
    TrainingInterruptScope scope;
    std::raise(SIGINT);
    EXPECT_FALSE(trainingInterruptRequested());
  }
  std::signal(SIGINT, SIG_DFL);
  struct sigaction now = {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
  clearTrainingInterrupt();
  EXPECT_FALSE(trainingInterruptRequested());
}

// Interrupted in stage 1 (step 13: neither a checkpoint nor a log step), resumed and interrupted
// in stage 2 (step 7), resumed to the end: the weights, codes and log of the uninterrupted run.
TEST_F(TrainingInterrupt, FieldCheckpointsAtTheInterruptedStepAndResumesBitEqual) {
  configureTorchThreads(1);
  const std::vector<FieldShape> shapes = test::analyticShapes();
  FieldConfig cfg = loadFieldConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/tiny.json");
  cfg.stage1Steps = 20;
  cfg.stage2Steps = 20;
  cfg.checkpointEvery = 10;
  cfg.logEvery = 5;
  FieldModel whole = makeFieldModel(cfg, shapes);
  FieldTrainingOptions options;
  options.checkpointDir = freshDir("field_whole");
  const FieldTrainingReport wholeReport = trainField(whole, shapes, options);
  EXPECT_FALSE(wholeReport.interrupted);

  options.checkpointDir = freshDir("field_parts");
  auto interruptAt = [&](int stage, int step) {
    options.onStep = [stage, step](const TrainingStatus& s) {
      if (s.stage == stage && s.step == step) std::raise(SIGINT);
    };
  };
  interruptAt(1, 13);
  FieldModel first = makeFieldModel(cfg, shapes);
  {
    TrainingInterruptScope scope;
    const FieldTrainingReport r = trainField(first, shapes, options);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.stoppedStage, 1);
    EXPECT_EQ(r.stoppedStep, 13);
  }
  const nlohmann::json state = readJsonFile(options.checkpointDir / "checkpoint.json");
  EXPECT_EQ(state.at("stage").get<int>(), 1);
  EXPECT_EQ(state.at("step").get<int>(), 13);
  clearTrainingInterrupt();

  options.resume = true;
  interruptAt(2, 7);
  FieldModel second = makeFieldModel(cfg, shapes);
  {
    TrainingInterruptScope scope;
    const FieldTrainingReport r = trainField(second, shapes, options);
    EXPECT_EQ(r.resumedStep, 13);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.stoppedStage, 2);
    EXPECT_EQ(r.stoppedStep, 7);
  }
  clearTrainingInterrupt();

  options.onStep = nullptr;
  FieldModel last = makeFieldModel(cfg, shapes);
  const FieldTrainingReport lastReport = trainField(last, shapes, options);
  EXPECT_FALSE(lastReport.interrupted);
  EXPECT_EQ(lastReport.resumedStage, 2);
  EXPECT_EQ(lastReport.resumedStep, 7);
  expectSameState(*whole.net, *last.net);
  ASSERT_EQ(wholeReport.log.size(), lastReport.log.size());
  for (size_t i = 0; i < wholeReport.log.size(); ++i) {
    EXPECT_EQ(wholeReport.log[i].step, lastReport.log[i].step);
    EXPECT_EQ(wholeReport.log[i].loss, lastReport.log[i].loss) << "log row " << i;
  }
  std::filesystem::remove_all(freshDir("field_whole"));
  std::filesystem::remove_all(freshDir("field_parts"));
}

TEST_F(TrainingInterrupt, DetectorCheckpointsAtTheInterruptedStepAndResumesBitEqual) {
  configureTorchThreads(1);
  DetectorConfig c = toy::tinyDetectorConfig();
  c.steps = 10;
  c.checkpointEvery = 4;
  c.logEvery = 3;
  const std::vector<DetectorFrame> frames = {
      toy::toyFrame(c, {{0, cv::Rect(8, 8, 16, 20)}, {4, cv::Rect(38, 14, 18, 14)}}, 3)};
  DetectorTrainingOptions options;
  options.checkpointDir = freshDir("detector_whole");
  torch::manual_seed(0);
  DetectorNet a(c);
  const DetectorTrainingReport wholeReport = trainDetector(a, frames, c, options);

  options.checkpointDir = freshDir("detector_parts");
  options.onStep = [](int step, int, const DetectorLogRow&) {
    if (step == 5) std::raise(SIGINT);
  };
  torch::manual_seed(0);
  DetectorNet b(c);
  {
    TrainingInterruptScope scope;
    const DetectorTrainingReport r = trainDetector(b, frames, c, options);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.stoppedAt, 5);
  }
  clearTrainingInterrupt();
  options.onStep = nullptr;
  options.resume = true;
  torch::manual_seed(1);  // overwritten by the checkpoint
  DetectorNet resumed(c);
  const DetectorTrainingReport resumedReport = trainDetector(resumed, frames, c, options);
  EXPECT_EQ(resumedReport.resumedFrom, 5);
  EXPECT_FALSE(resumedReport.interrupted);
  expectSameState(*a, *resumed);
  ASSERT_EQ(wholeReport.log.size(), resumedReport.log.size());
  for (size_t i = 0; i < wholeReport.log.size(); ++i) {
    EXPECT_EQ(wholeReport.log[i].step, resumedReport.log[i].step);
    // Rows before the interruption are read back from the CSV (8 significant digits).
    EXPECT_NEAR(wholeReport.log[i].total, resumedReport.log[i].total, 1e-6 * std::abs(wholeReport.log[i].total))
        << "log row " << i;
  }
  std::filesystem::remove_all(freshDir("detector_whole"));
  std::filesystem::remove_all(freshDir("detector_parts"));
}

TEST_F(TrainingInterrupt, PoseCheckpointsAtTheInterruptedStepAndResumesBitEqual) {
  torch::set_num_threads(1);
  const dtf::test::PoseToyData d = dtf::test::makePoseToyData(48, 3);
  PoseTrainerInputs in;
  in.config = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
  in.config.training.steps = 12;
  in.config.training.checkpointEvery = 4;
  in.config.training.logEvery = 3;
  in.sceneSamples = d.samples;
  in.modelPoints = d.modelPoints;
  in.meanSizes = meanCategorySizes(d.samples);
  std::ostringstream log;
  const auto whole = freshDir("pose_whole"), parts = freshDir("pose_parts");
  trainPoseNetwork(in, whole, torch::kCPU, false, log);
  {
    TrainingInterruptScope scope;
    const PoseTrainingResult r = trainPoseNetwork(in, parts, torch::kCPU, false, log, [](int64_t step) {
      if (step == 5) std::raise(SIGINT);
    });
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.steps, 5);
  }
  clearTrainingInterrupt();
  EXPECT_EQ(readJsonFile(parts / "checkpoint" / "state.json").at("step").get<int>(), 5);
  EXPECT_FALSE(std::filesystem::exists(parts / "pose.pt"));
  const PoseTrainingResult r = trainPoseNetwork(in, parts, torch::kCPU, true, log);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.steps, 12);
  PoseNetwork a = loadPoseModel(whole), b = loadPoseModel(parts);
  expectSameState(*a, *b);
  EXPECT_EQ(lossColumns(whole / "log.csv"), lossColumns(parts / "log.csv"));
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

// Six box categories seen from the camera side: enough for a balanced batch.
std::vector<PoseTrainingSample> classifierClouds() {
  const Eigen::Vector3d extents[6] = {{0.07, 0.24, 0.07}, {0.16, 0.06, 0.16}, {0.12, 0.08, 0.06},
                                      {0.07, 0.11, 0.07}, {0.32, 0.22, 0.25}, {0.12, 0.10, 0.09}};
  std::mt19937 rng(5);
  std::vector<PoseTrainingSample> out;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 6; ++c) {
      PoseTrainingSample s;
      s.category = kCategories[static_cast<size_t>(c)];
      std::vector<Eigen::Vector3f> pts, normals;
      dtf::test::boxSurface(extents[c], 400, rng, pts, &normals);
      const Eigen::Vector3d t(0.0, 0.0, 0.8);
      for (size_t j = 0; j < pts.size(); ++j) {
        Eigen::Vector3d p = extents[c].norm() * pts[j].cast<double>() + t;
        if (normals[j].cast<double>().dot(p) < 0) s.points.push_back(p.cast<float>());
      }
      out.push_back(std::move(s));
    }
  return out;
}

TEST_F(TrainingInterrupt, PointClassifierCheckpointsAtTheInterruptedStepAndResumesBitEqual) {
  torch::set_num_threads(1);
  PointClassifierConfig c =
      readPointClassifierConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/classifier/tiny.json");
  c.training.steps = 12;
  c.training.logEvery = 3;
  c.training.checkpointEvery = 4;
  const auto train = classifierClouds();
  std::ostringstream log;
  const auto whole = freshDir("classifier_whole"), parts = freshDir("classifier_parts");
  trainPointClassifier(c, train, {}, whole, torch::kCPU, false, log);
  {
    TrainingInterruptScope scope;
    const auto r = trainPointClassifier(c, train, {}, parts, torch::kCPU, false, log, nullptr, [](int64_t step) {
      if (step == 7) std::raise(SIGINT);
    });
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.steps, 7);
  }
  clearTrainingInterrupt();
  EXPECT_EQ(readJsonFile(parts / "checkpoint" / "state.json").at("step").get<int>(), 7);
  EXPECT_FALSE(std::filesystem::exists(parts / "classifier.pt"));
  EXPECT_EQ(trainPointClassifier(c, train, {}, parts, torch::kCPU, true, log).steps, 12);
  PointClassifier a = loadPointClassifier(whole), b = loadPointClassifier(parts);
  expectSameState(*a, *b);
  EXPECT_EQ(lossColumns(whole / "log.csv"), lossColumns(parts / "log.csv"));
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

}  // namespace
}  // namespace dtf::nets

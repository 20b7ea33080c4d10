// The detector learns: on a fixed toy batch every loss (heatmap, code, segmentation) goes down in
// a few Adam steps; a checkpointed run resumes where it stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/common/error.h"

#include "nets/detector/losses.h"
#include "nets/detector/model.h"
#include "nets/detector/trainer.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"

using namespace dtf;
using namespace dtf::nets;
using dtf::nets::toy::tinyDetectorConfig;
using dtf::nets::toy::toyFrame;

namespace {
std::vector<DetectorFrame> oneToyFrame(const DetectorConfig& c) {
  return {toyFrame(c, {{0, cv::Rect(8, 8, 16, 20)}, {4, cv::Rect(38, 14, 18, 14)}}, 3)};
}
}  // namespace

TEST(DetectorTraining, EveryLossDecreasesInAFewSteps) {
  configureTorchThreads(1);
  torch::manual_seed(0);
  DetectorConfig c = tinyDetectorConfig();
  auto frames = oneToyFrame(c);
  DetectorNet net(c);
  auto report = trainDetector(net, frames, c, DetectorTrainingOptions{});
  ASSERT_EQ(report.log.size(), 30u);
  const auto& first = report.log.front();
  DetectorLogRow last;  // mean of the last five steps
  for (size_t i = report.log.size() - 5; i < report.log.size(); ++i) {
    last.heatmap += report.log[i].heatmap / 5;
    last.code += report.log[i].code / 5;
    last.seg += report.log[i].seg / 5;
  }
  EXPECT_LT(last.heatmap, 0.8 * first.heatmap);
  EXPECT_LT(last.code, 0.8 * first.code);
  EXPECT_LT(last.seg, 0.8 * first.seg);
}

TEST(DetectorTraining, ResumesFromItsCheckpoint) {
  configureTorchThreads(1);
  torch::manual_seed(0);
  DetectorConfig c = tinyDetectorConfig();
  c.steps = 4;
  c.checkpointEvery = 2;
  auto frames = oneToyFrame(c);
  const auto dir = std::filesystem::temp_directory_path() / "dtf_detector_resume_test";
  std::filesystem::remove_all(dir);
  DetectorTrainingOptions options;
  options.checkpointDir = dir;
  DetectorNet a(c);
  trainDetector(a, frames, c, options);
  ASSERT_TRUE(std::filesystem::exists(dir / "detector_checkpoint.pt"));
  c.steps = 6;
  options.resume = true;
  DetectorNet b(c);
  auto report = trainDetector(b, frames, c, options);
  EXPECT_EQ(report.resumedFrom, 4);
  ASSERT_EQ(report.log.size(), 6u);
  EXPECT_EQ(report.log[3].step, 4);
  EXPECT_EQ(report.log[5].step, 6);
  EXPECT_EQ(readDetectorLog(dir / "training_log.csv").size(), 6u);
  std::filesystem::remove_all(dir);
}

// A run killed after its step-4 checkpoint and resumed ends with the very weights and losses of
// the run that was never interrupted (one thread, same seed).
TEST(DetectorTraining, ResumedRunEqualsTheUninterruptedOne) {
  configureTorchThreads(1);
  DetectorConfig c = tinyDetectorConfig();
  c.steps = 8;
  c.checkpointEvery = 2;
  c.logEvery = 1;
  auto frames = oneToyFrame(c);
  const auto whole = std::filesystem::temp_directory_path() / "dtf_detector_resume_whole";
  const auto parts = std::filesystem::temp_directory_path() / "dtf_detector_resume_parts";
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
  DetectorTrainingOptions options;
  options.checkpointDir = whole;
  torch::manual_seed(0);
  DetectorNet a(c);
  const auto wholeReport = trainDetector(a, frames, c, options);
  options.checkpointDir = parts;
  options.stopAfterStep = 4;
  torch::manual_seed(0);
  DetectorNet b(c);
  trainDetector(b, frames, c, options);
  options.stopAfterStep = 0;
  options.resume = true;
  torch::manual_seed(1);  // the resumed run's fresh network is overwritten by the checkpoint
  DetectorNet resumed(c);
  const auto resumedReport = trainDetector(resumed, frames, c, options);
  EXPECT_EQ(resumedReport.resumedFrom, 4);
  const auto pa = a->named_parameters(), pb = resumed->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& item : pa) EXPECT_TRUE(torch::equal(item.value(), *pb.find(item.key()))) << item.key();
  ASSERT_EQ(wholeReport.log.size(), resumedReport.log.size());
  for (size_t i = 0; i < wholeReport.log.size(); ++i)
    EXPECT_NEAR(wholeReport.log[i].total, resumedReport.log[i].total, 1e-6 * std::abs(wholeReport.log[i].total))
        << "log row " << i << " (rows before the stop are read back from the CSV)";
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

TEST(DetectorTraining, AFrameWithNoObjectsYieldsNone) {
  configureTorchThreads(1);
  torch::manual_seed(0);
  DetectorConfig c = tinyDetectorConfig();
  c.steps = 15;
  std::vector<DetectorFrame> empty = {toyFrame(c, {}, 1)};
  // Targets of an empty frame: all zero, and the losses stay finite (no keypoint, no code weight).
  auto batch = makeDetectorBatch({&empty[0]}, c, nullptr, torch::kCPU);
  EXPECT_EQ(batch.heatmap.sum().item<float>(), 0.0f);
  EXPECT_EQ(batch.codeWeight.sum().item<float>(), 0.0f);
  DetectorModel model(c, torch::kCPU);
  auto out = model.net->forward(batch.color, batch.depth);
  auto l = detectorLosses(out, batch.heatmap, batch.codes, batch.codeWeight, batch.segmentation, c);
  EXPECT_TRUE(std::isfinite(l.total.item<float>()));
  EXPECT_EQ(l.code.item<float>(), 0.0f);

  trainDetector(model.net, empty, c, DetectorTrainingOptions{});
  model.net->eval();
  cv::Mat color = empty[0].colorBgr, depth = empty[0].depthMm;
  EXPECT_TRUE(model.detect(color, depth).empty());
}

TEST(DetectorTraining, ModelFolderRoundTrips) {
  configureTorchThreads(1);
  DetectorConfig c = tinyDetectorConfig();
  DetectorModel a(c, torch::kCPU);
  const auto dir = std::filesystem::temp_directory_path() / "dtf_detector_model_test";
  std::filesystem::remove_all(dir);
  a.save(dir);
  DetectorModel b = DetectorModel::load(dir, torch::kCPU);
  auto pa = a.net->parameters(), pb = b.net->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i]));
  DetectorConfig other = c;
  other.baseWidth = 8;
  dtf::nets::writeDetectorConfig(dir / "detector_config.json", other);
  EXPECT_THROW(DetectorModel::load(dir, torch::kCPU), dtf::InputError);
  std::filesystem::remove_all(dir);
}

// The training loop on a toy regression (a linear map fitted to a fixed one): a run stopped and
// resumed from its checkpoint ends with the weights and log of the uninterrupted run; an
// interrupt between two checkpoints writes one at the step in progress; a non-finite loss stops
// before the optimiser step, naming the term; the log CSV reads back and a malformed line names
// its file and line.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/common/text_file.h"
#include "core/training/divergence.h"
#include "core/training/interrupt.h"
#include "core/training/learning_rate.h"
#include "nets/training/training_loop.h"

namespace dtf::nets {
namespace {

std::filesystem::path freshDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("dtf_loop_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

torch::nn::Linear seededLinear(uint64_t seed) {
  torch::manual_seed(seed);
  return torch::nn::Linear(torch::nn::LinearOptions(3, 2));
}

struct Toy {
  explicit Toy(uint64_t seed = 5) : net(seededLinear(seed)), optimizer(net->parameters(), torch::optim::AdamOptions(0.05)) {}
  torch::nn::Linear net;
  torch::optim::Adam optimizer;
};

TrainingLoopSpec toySpec(Toy& toy, const std::filesystem::path& dir, bool resume) {
  std::filesystem::create_directories(dir);
  TrainingLoopSpec spec;
  spec.steps = 23;
  spec.logEvery = 4;
  spec.checkpointEvery = 5;
  spec.resume = resume;
  spec.checkpoint = directoryCheckpoint(*toy.net, toy.optimizer, dir / "checkpoint", torch::kCPU);
  spec.learningRate = [](int64_t step, double) { return cosineLearningRate(0.05, 0.01, 23, step); };
  spec.clipGradNorm = 1.0;
  spec.columns = {"loss", "half", "lr", "seconds"};
  spec.logFile = dir / "log.csv";
  return spec;
}

// Every draw of step s from a generator seeded by s.
StepLoss toyStep(Toy& toy, const StepContext& context) {
  torch::manual_seed(1000 + static_cast<uint64_t>(context.step));
  torch::Tensor x = torch::randn({8, 3});
  torch::Tensor target = x.matmul(torch::tensor({{1.0f, -2.0f}, {0.5f, 0.0f}, {3.0f, 1.0f}}));
  torch::Tensor loss = (toy.net->forward(x) - target).pow(2).mean();
  return StepLoss{loss, {{"mse", loss}}, {loss.item<double>(), loss.item<double>() / 2}};
}

void expectSameWeights(Toy& a, Toy& b) {
  const auto pa = a.net->named_parameters(), pb = b.net->named_parameters();
  for (const auto& item : pa) EXPECT_TRUE(torch::equal(item.value(), *pb.find(item.key()))) << item.key();
}

void expectSameLosses(const std::vector<TrainingLogRow>& a, const std::vector<TrainingLogRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].step, b[i].step);
    // Rows before the stop come back from the CSV, written with 6 digits.
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(a[i].cells[c], b[i].cells[c], 1e-5 * std::abs(a[i].cells[c])) << i;
  }
}

TEST(TrainingLoop, StoppedAndResumedRunEqualsTheWholeOne) {
  const auto wholeDir = freshDir("whole"), partsDir = freshDir("parts");
  Toy whole;
  TrainingLoop wholeLoop(whole.optimizer, toySpec(whole, wholeDir, false));
  const TrainingLoopResult w = wholeLoop.run([&](const StepContext& c) { return toyStep(whole, c); });
  EXPECT_FALSE(w.stopped);
  EXPECT_EQ(w.steps, 23);
  ASSERT_EQ(w.rows.size(), 6u);  // steps 4, 8, ..., 20 and the last
  EXPECT_EQ(w.rows.back().step, 23);
  EXPECT_DOUBLE_EQ(w.rows.back().cells[2], cosineLearningRate(0.05, 0.01, 23, 22));
  EXPECT_EQ(readTrainingLog(wholeDir / "log.csv", 4).size(), 6u);
  EXPECT_TRUE(readWholeFile(wholeDir / "log.csv").rfind("step,loss,half,lr,seconds\n", 0) == 0);

  // Stopped at step 7: between two log rows and two checkpoints, so the checkpoint carries a
  // window of 3 steps.
  Toy first;
  TrainingLoopSpec spec = toySpec(first, partsDir, false);
  spec.stopAfterStep = 7;
  TrainingLoop firstLoop(first.optimizer, std::move(spec));
  const TrainingLoopResult f = firstLoop.run([&](const StepContext& c) { return toyStep(first, c); });
  EXPECT_TRUE(f.stopped);
  EXPECT_FALSE(f.interrupted);
  EXPECT_EQ(f.steps, 7);
  EXPECT_EQ(readJsonFile(partsDir / "checkpoint" / "state.json").at("step").get<int>(), 7);

  Toy resumed(99);  // other initial weights: the checkpoint replaces them
  TrainingLoop resumedLoop(resumed.optimizer, toySpec(resumed, partsDir, true));
  const TrainingLoopResult r = resumedLoop.run([&](const StepContext& c) { return toyStep(resumed, c); });
  EXPECT_EQ(r.startStep, 7);
  EXPECT_EQ(r.steps, 23);
  expectSameWeights(whole, resumed);
  expectSameLosses(w.rows, r.rows);
  std::filesystem::remove_all(wholeDir);
  std::filesystem::remove_all(partsDir);
}

// A schedule that scales the group's own rate (the field's steps down at 60% and 85%): resumed
// after a drop, it scales the rate the optimiser was built with, not the dropped one a checkpoint
// holds, so the rest of the run trains as the uninterrupted one did.
TEST(TrainingLoop, AScheduleOnTheGroupsRateResumesAtTheRightRate) {
  const auto wholeDir = freshDir("scaled_whole"), partsDir = freshDir("scaled_parts");
  const auto scaled = [](int64_t step, double base) { return step < 5 ? base : base * 0.3; };
  Toy whole;
  TrainingLoopSpec wholeSpec = toySpec(whole, wholeDir, false);
  wholeSpec.learningRate = scaled;
  TrainingLoop wholeLoop(whole.optimizer, std::move(wholeSpec));
  const TrainingLoopResult w = wholeLoop.run([&](const StepContext& c) { return toyStep(whole, c); });

  Toy first;
  TrainingLoopSpec firstSpec = toySpec(first, partsDir, false);
  firstSpec.learningRate = scaled;
  firstSpec.stopAfterStep = 7;  // after the drop at step 5
  TrainingLoop firstLoop(first.optimizer, std::move(firstSpec));
  EXPECT_TRUE(firstLoop.run([&](const StepContext& c) { return toyStep(first, c); }).stopped);

  Toy resumed(99);
  TrainingLoopSpec resumedSpec = toySpec(resumed, partsDir, true);
  resumedSpec.learningRate = scaled;
  TrainingLoop resumedLoop(resumed.optimizer, std::move(resumedSpec));
  const TrainingLoopResult r = resumedLoop.run([&](const StepContext& c) { return toyStep(resumed, c); });
  EXPECT_EQ(r.startStep, 7);
  EXPECT_DOUBLE_EQ(r.rows.back().cells[2], 0.05 * 0.3);
  expectSameWeights(whole, resumed);
  expectSameLosses(w.rows, r.rows);
  std::filesystem::remove_all(wholeDir);
  std::filesystem::remove_all(partsDir);
}

TEST(TrainingLoop, AnInterruptCheckpointsTheStepInProgress) {
  std::signal(SIGINT, SIG_DFL);
  const auto dir = freshDir("interrupt");
  Toy toy;
  TrainingLoopSpec spec = toySpec(toy, dir, false);
  spec.onStep = [](const StepReport& s) {
    if (s.done == 12) std::raise(SIGINT);
  };
  TrainingLoop loop(toy.optimizer, std::move(spec));
  TrainingLoopResult result;
  {
    TrainingInterruptScope scope;
    result = loop.run([&](const StepContext& c) { return toyStep(toy, c); });
  }
  clearTrainingInterrupt();
  EXPECT_TRUE(result.interrupted);
  EXPECT_EQ(result.steps, 12);
  const nlohmann::json state = readJsonFile(dir / "checkpoint" / "state.json");
  EXPECT_EQ(state.at("step").get<int>(), 12);
  // The window: the sums of steps 9 to 12 were logged at 12, so it is empty.
  EXPECT_EQ(state.at("window").back().get<double>(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(TrainingLoop, ANonFiniteLossStopsBeforeTheStepNamingTheTerm) {
  const auto dir = freshDir("nan");
  Toy toy;
  TrainingLoop loop(toy.optimizer, toySpec(toy, dir, false));
  torch::Tensor before;
  try {
    loop.run([&](const StepContext& c) {
      StepLoss L = toyStep(toy, c);
      if (c.step == 6) {
        before = toy.net->weight.clone();
        torch::Tensor bad = L.loss * std::nan("");
        return StepLoss{L.loss + bad, {{"mse", L.loss}, {"bad", bad}}, {0.0, 0.0}};
      }
      return L;
    });
    FAIL() << "no TrainingDiverged";
  } catch (const TrainingDiverged& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("step 7 of 23: bad loss is NaN"), std::string::npos) << m;
    EXPECT_NE(m.find((dir / "checkpoint").string()), std::string::npos) << m;  // the step-5 checkpoint
  }
  EXPECT_TRUE(torch::equal(before, toy.net->weight));
  std::filesystem::remove_all(dir);
}

TEST(TrainingLoop, AMalformedLogLineNamesTheFileAndLine) {
  const auto dir = freshDir("log");
  std::filesystem::create_directories(dir);
  writeTrainingLog(dir / "log.csv", {"a", "b"}, {{5, {1.5, 2}}, {10, {0.25, 1e-7}}}, 6);
  const auto rows = readTrainingLog(dir / "log.csv", 2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].step, 10);
  EXPECT_EQ(rows[1].cells[1], 1e-7);
  EXPECT_EQ(readTrainingLog(dir / "log.csv", 2, 5).size(), 1u);
  writeBytesAtomically(dir / "bad.csv", "step,a,b\n5,1,2\n10,x\n");
  try {
    readTrainingLog(dir / "bad.csv", 2);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dtf::nets

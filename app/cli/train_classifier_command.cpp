// `dtf train classifier --data DIR --config FILE --out DIR [--split train] [--validation DIR
// [--validation-split test]] [--steps N] [--device cpu] [--threads N] [--resume]`: trains the
// point classifier (nets/classifier/network.h) on the objects of DIR/scenes/<split>,
// back-projected through their ground-truth masks, and scores it on the validation scenes.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/local_ranks.h"
#include "app/cli/shared_options.h"
#include "app/cli/training_interruption.h"
#include "core/common/category.h"
#include "core/io/nocs_frame_reader.h"
#include "core/samples/pose_samples.h"
#include "core/samples/scene_sample_index.h"
#include "core/training/interrupt.h"
#include "nets/classifier/trainer.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct TrainClassifierArgs {
  std::string data, config, out, split = "train", validation, validationSplit = "test", device = "cpu",
      sceneSamples = "auto";
  int threads = 0;
  int steps = 0;
  bool resume = false;
  options::DistributedFlags dist;
};

void printScore(const nets::ClassifierScore& s) {
  std::cout << "validation: " << s.total() << " clouds, accuracy " << std::fixed << std::setprecision(3) << s.accuracy()
            << "\ntrue \\ called";
  for (int c = 0; c < s.classes; ++c) std::cout << std::setw(11) << nets::pointClassName(c);
  std::cout << "\n";
  for (int t = 0; t < s.classes; ++t) {
    std::cout << std::left << std::setw(13) << nets::pointClassName(t) << std::right;
    for (int p = 0; p < s.classes; ++p) std::cout << std::setw(11) << s.confusion[t][p];
    std::cout << "\n";
  }
}

void runTrainClassifier(const TrainClassifierArgs& a, const CLI::App& command) {
  if (runLocalRanks(a.dist)) return;
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  const auto group = joinTrainingGroup(a.dist, device);
  nets::PointClassifierConfig config = nets::readPointClassifierConfig(a.config);
  if (a.steps > 0) config.training.steps = a.steps;
  const int minPoints = static_cast<int>(config.training.minPoints);
  SceneSampleStats stats;
  const bool stream = a.sceneSamples == "stream" ||
                      (a.sceneSamples == "auto" &&
                       listNocsFrames(std::filesystem::path(a.data) / "scenes" / a.split).size() > kInMemorySceneFramesLimit);
  std::vector<PoseTrainingSample> train;
  std::unique_ptr<SceneSampleIndex> trainIndex;
  long trainDistractors = 0;
  if (stream) {
    trainIndex = std::make_unique<SceneSampleIndex>(
        SceneSampleIndex::build(a.data, a.split, minPoints, 2048, &stats, config.distractorClass));
    for (size_t i = 0; i < trainIndex->size(); ++i) trainDistractors += trainIndex->category(i) == Category::Distractor;
  } else {
    train = loadSceneSamples(a.data, a.split, minPoints, 2048, &stats, config.distractorClass);
  }
  auto distractors = [](const std::vector<PoseTrainingSample>& samples) {
    return std::count_if(samples.begin(), samples.end(), [](const auto& s) { return s.category == Category::Distractor; });
  };
  if (!stream) trainDistractors = distractors(train);
  std::cout << "training clouds: " << (stream ? trainIndex->size() : train.size()) << " (" << trainDistractors
            << " distractors) of " << stats.frames << " frames (" << stats.skippedFewPoints << " with fewer than "
            << minPoints << " points skipped" << (stream ? ", streamed from disk" : "") << "); "
            << torch::get_num_threads() << " thread(s), device " << a.device << "\n";
  std::vector<PoseTrainingSample> validation;
  if (!a.validation.empty()) {
    validation = loadSceneSamples(a.validation, a.validationSplit, minPoints, 2048, nullptr, config.distractorClass);
    std::cout << "validation clouds: " << validation.size() << " (" << distractors(validation) << " distractors) of "
              << a.validation << "\n";
  }
  nlohmann::json provenance{{"data", a.data},           {"split", a.split},   {"validation", a.validation},
                            {"validation_split", a.validationSplit}, {"device", a.device}, {"config_file", a.config}};
  nets::PointClassifierTrainingResult r;
  {
    TrainingInterruptScope interrupts;
    r = stream ? nets::trainPointClassifier(config, *trainIndex, validation, a.out, device, a.resume, std::cerr, provenance,
                                            nullptr, group)
               : nets::trainPointClassifier(config, train, validation, a.out, device, a.resume, std::cerr, provenance,
                                            nullptr, group);
  }
  if (r.interrupted)
    exitInterruptedTraining(command, "step " + std::to_string(r.steps) + " of " + std::to_string(config.training.steps),
                            (std::filesystem::path(a.out) / "checkpoint").string());
  std::cout << "trained " << r.steps << " steps in " << std::setprecision(1) << std::fixed << r.seconds << " s (loss "
            << std::setprecision(4) << r.firstLoss << " -> " << r.lastLoss << "); model in " << a.out << "\n";
  if (!validation.empty()) printScore(r.validation);
}

void registerTrainClassifier(CLI::App& app) {
  CLI::App* train = subcommandGroup(app, "train", "train a network");
  auto args = std::make_shared<TrainClassifierArgs>();
  CLI::App* cmd = train->add_subcommand("classifier", "train the point classifier (a second opinion on each detection's category)");
  cmd->add_option("--data", args->data, "data set folder (DIR/scenes/<split>)")->required();
  cmd->add_option("--config", args->config, "classifier config JSON (assets/classifier/classifier.json)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "model folder (checkpoint, manifest, weights, log, curve)")->required();
  cmd->add_option("--split", args->split, "split to train on")->capture_default_str();
  cmd->add_option("--validation", args->validation, "data set folder to score the trained classifier on");
  cmd->add_option("--validation-split", args->validationSplit, "its split")->capture_default_str();
  cmd->add_option("--steps", args->steps, "training steps instead of the config's (0 = the config's)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->add_option("--scene-samples", args->sceneSamples,
                  "how the training clouds are held: memory, stream (an index of the objects; each cloud read from "
                  "its frame when drawn, memory flat in the number of frames; the validation clouds stay in memory), "
                  "auto (stream above " + std::to_string(kInMemorySceneFramesLimit) + " frames)")
      ->check(CLI::IsMember({"auto", "memory", "stream"}))
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "continue from OUT's checkpoint");
  options::addDistributedOptions(cmd, args->dist);
  cmd->callback([args, cmd] { runTrainClassifier(*args, *cmd); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainClassifier)
}  // namespace dtf::cli

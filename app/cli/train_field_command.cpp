// `dtf train field --data DIR --config FILE --out DIR [--device cpu] [--threads N] [--resume]`:
// the two-stage training of the deformable template field on DIR/instances/train, with a progress
// bar, checkpoints in OUT (resumable), and beside the model the loss log (CSV) and its curve (PNG).
#include <iostream>
#include <sstream>

#include "app/cli/command.h"
#include "app/cli/local_ranks.h"
#include "app/cli/shared_options.h"
#include "app/cli/training_interruption.h"
#include "core/common/number_format.h"
#include "core/training/interrupt.h"
#include "core/training/loss_plot.h"
#include "nets/field/model_io.h"
#include "nets/field/trainer.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct TrainFieldArgs {
  std::string data, config, out, device = "cpu", split = "train";
  int threads = 0, maxPerCategory = 0;
  bool resume = false;
  options::DistributedFlags dist;
};

std::string throughput(double pps) { return rounded(pps / 1000) + "k pts/s"; }

void runTrainField(const TrainFieldArgs& a, const CLI::App& command) {
  if (runLocalRanks(a.dist)) return;
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  const auto group = joinTrainingGroup(a.dist, device);
  nets::FieldConfig config = nets::loadFieldConfig(a.config);
  auto shapes = loadFieldShapes(a.data, a.split, a.maxPerCategory);
  std::cout << "training the field on " << shapes.size() << " instances of " << a.data << " (" << a.split << "), "
            << torch::get_num_threads() << " thread(s), device " << a.device << "\n";
  nets::FieldModel model = nets::makeFieldModel(config, shapes);
  nets::FieldTrainingOptions options;
  options.device = device;
  options.checkpointDir = a.out;
  options.resume = a.resume;
  options.progress = &std::cerr;
  options.group = group;
  nets::FieldTrainingReport report;
  {
    TrainingInterruptScope interrupts;
    report = nets::trainField(model, shapes, options);
  }
  if (report.resumedStage) std::cout << "resumed from stage " << report.resumedStage << " step " << report.resumedStep << "\n";
  if (report.interrupted) {
    const int steps = report.stoppedStage == 1 ? config.stage1Steps : config.stage2Steps;
    exitInterruptedTraining(command,
                            "stage " + std::to_string(report.stoppedStage) + " step " + std::to_string(report.stoppedStep) +
                                " of " + std::to_string(steps),
                            a.out);
  }
  if (!group->isMain()) return;  // rank 0 writes the model
  nlohmann::json training = report.toJson();
  training["data"] = a.data;
  training["split"] = a.split;
  training["threads"] = torch::get_num_threads();
  training["device"] = a.device;
  nets::saveFieldModel(model, a.out, training);
  std::filesystem::path out(a.out);
  nets::writeLossCsv(out / "loss_log.csv", report.log);
  nets::writeFieldLossCurve(out / "loss_curve.png", report.log);
  std::cout << "stage 1: " << duration(1000 * report.stageSeconds[0]) << ", " << throughput(report.pointsPerSecond[0])
            << "; stage 2: " << duration(1000 * report.stageSeconds[1]) << ", " << throughput(report.pointsPerSecond[1]) << "\nwrote " << a.out
            << "/{manifest.json, field.pt, loss_log.csv, loss_curve.png}\n";
}

void registerTrainField(CLI::App& app) {
  CLI::App* train = subcommandGroup(app, "train", "train a network");
  auto args = std::make_shared<TrainFieldArgs>();
  CLI::App* cmd = train->add_subcommand("field", "train the deformable template field (two stages)");
  cmd->add_option("--data", args->data, "data set folder (DIR/instances/<split>/*.sdf)")->required();
  cmd->add_option("--config", args->config, "field config JSON (assets/field/field.json)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "model folder (checkpoints, manifest, weights, log)")->required();
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->add_option("--split", args->split, "instance split to train on")->capture_default_str();
  cmd->add_option("--max-per-category", args->maxPerCategory, "use at most N instances per category (0 = all)")
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "continue from OUT's checkpoint");
  options::addDistributedOptions(cmd, args->dist);
  cmd->callback([args, cmd] { runTrainField(*args, *cmd); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainField)
}  // namespace dtf::cli

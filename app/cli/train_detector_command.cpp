// `dtf train detector --data DIR --config FILE --out DIR [--field MODEL_DIR] [--split train]
//  [--device cpu|cuda] [--threads N] [--resume] [--max-frames N] [--init MODEL_DIR]
//  [--frames auto|memory|stream]`: trains the
// RGB-D detector on DIR/scenes/<split>, with its V map supervised by the field model's
// per-instance codes (no --field: no code loss). --init starts from a trained detector's weights
// (fine-tuning on more frames, or on another data set) instead of random ones. OUT receives the model (detector_config.json, detector.pt), the
// checkpoint (resumable with --resume), training_log.csv, loss_curve.png and training.json.
// --frames stream reads each batch's frames from disk when it is drawn (one batch read ahead), so
// memory does not grow with the set; the losses and weights are those of the in-memory run.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/command.h"
#include "app/cli/local_ranks.h"
#include "app/cli/shared_options.h"
#include "app/cli/training_interruption.h"
#include "core/common/atomic_file.h"
#include "core/common/number_format.h"
#include "core/io/meta_file.h"
#include "core/training/interrupt.h"
#include "nets/detector/model.h"
#include "nets/detector/trainer.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct TrainDetectorArgs {
  std::string data, config, out, field, init, split = "train", device = "cpu", frames = "auto";
  int threads = 0, maxFrames = 0;
  bool resume = false;
  options::DistributedFlags dist;
};

void runTrainDetector(const TrainDetectorArgs& a, const CLI::App& command) {
  if (runLocalRanks(a.dist)) return;
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  const auto group = joinTrainingGroup(a.dist, device);
  nets::DetectorConfig config = nets::readDetectorConfig(a.config);
  nets::FieldCodeTable codes;
  if (!a.field.empty()) {
    codes = nets::readFieldCodeTable(a.field);
    if (codes.codeSize != config.codeSize)
      std::cout << "codeSize " << config.codeSize << " -> " << codes.codeSize << " (the field's code size)\n";
    config.codeSize = codes.codeSize;
  }
  const auto sceneDir = std::filesystem::path(a.data) / "scenes" / a.split;
  const nets::FieldCodeTable* codeTable = a.field.empty() ? nullptr : &codes;
  const nets::FrameHolding holding = nets::parseFrameHolding(a.frames);
  // Listing first (cheap) decides whether the frames fit in memory.
  std::unique_ptr<nets::StreamedFrameSource> streamed =
      std::make_unique<nets::StreamedFrameSource>(sceneDir, config, codeTable, a.maxFrames);
  const size_t frameCount = streamed->size();
  const bool stream = nets::streamFrames(holding, frameCount, config);
  std::vector<nets::DetectorFrame> frames;
  std::unique_ptr<nets::InMemoryFrameSource> inMemory;
  // Objects are counted from the prepared frames in memory, and from meta.txt when streaming (so
  // that nothing but the listing is read ahead): there an object without mask pixels still counts.
  int objects = 0, withCode = 0;
  if (stream) {
    std::cout << frameCount << " frames in " << sceneDir.string() << ", streamed from disk ("
              << (holding == nets::FrameHolding::Auto ? "more than fit in memory" : "--frames stream") << ")\n";
    for (const std::string& prefix : streamed->prefixes())
      for (const MetaEntry& e : readMetaFile(prefix + "_meta.txt")) {
        if (e.category == Category::Distractor) continue;
        ++objects;
        withCode += codeTable && codeTable->find(e.model) ? 1 : 0;
      }
    std::cout << objects << " objects in meta.txt (" << withCode << " with a field code)\n";
  } else {
    std::cout << "loading frames of " << sceneDir.string() << " ...\n";
    streamed.reset();
    frames = nets::loadDetectorFrames(sceneDir, config, codeTable, a.maxFrames);
    inMemory = std::make_unique<nets::InMemoryFrameSource>(frames);
    for (const auto& f : frames)
      for (const auto& inst : f.instances) ++objects, withCode += inst.code.empty() ? 0 : 1;
    std::cout << frames.size() << " frames, " << objects << " objects (" << withCode << " with a field code)\n";
  }
  nets::DetectorFrameSource& source = stream ? static_cast<nets::DetectorFrameSource&>(*streamed) : *inMemory;
  if (!a.field.empty() && withCode == 0)
    std::cout << "warning: no object's model name is in " << a.field << "/manifest.json: the code loss is off\n";

  // The initial weights come from the config's seed, as the other trainers' do: the same command
  // trains the same detector.
  torch::manual_seed(static_cast<uint64_t>(config.seed));
  nets::DetectorModel model(config, device);
  if (!a.init.empty()) {
    // The weights must fit this config's network: the loader names the file and the tensor if not.
    nets::loadDetectorWeights(model.net, std::filesystem::path(a.init) / "detector.pt", device);
    std::cout << "starting from the weights of " << a.init << "\n";
  }
  const int64_t params = nets::countParameters(*model.net);
  const int64_t flops = nets::measureDetectorFlops(model.net, config);
  std::cout << "detector: w=" << config.baseWidth << ", input " << config.inputWidth << "x" << config.inputHeight
            << ", " << params << " parameters, " << std::fixed << std::setprecision(3) << flops / 1e9
            << " GFLOPs per frame; " << torch::get_num_threads() << " thread(s), device " << a.device << "\n";

  std::filesystem::path out(a.out);
  std::filesystem::create_directories(out);
  nets::DetectorTrainingOptions options;
  options.device = device;
  options.checkpointDir = out;
  options.resume = a.resume;
  options.progress = &std::cerr;
  options.group = group;
  nets::DetectorTrainingReport report;
  {
    TrainingInterruptScope interrupts;
    report = nets::trainDetector(model.net, source, config, options);
  }
  if (report.interrupted)
    exitInterruptedTraining(command, "step " + std::to_string(report.stoppedAt) + " of " + std::to_string(config.steps),
                            out.string());
  if (report.resumedFrom) std::cout << "resumed from step " << report.resumedFrom << "\n";
  if (!group->isMain()) return;  // rank 0 writes the model

  model.save(out);
  nets::writeDetectorLog(out / "training_log.csv", report.log);
  nets::writeDetectorLossCurve(out / "loss_curve.png", report.log);
  nlohmann::json training = {{"data", a.data},         {"split", a.split},
                             {"field", a.field},       {"init", a.init},
                             {"frames", frameCount},  {"frames_streamed", stream},
                             {"objects", objects},     {"objects_with_code", withCode},
                             {"steps", report.steps},  {"resumed_from", report.resumedFrom},
                             {"seconds", report.seconds}, {"threads", torch::get_num_threads()},
                             {"device", a.device},     {"parameters", params},
                             {"flops_per_frame", flops}};
  writeBytesAtomically(out / "training.json", training.dump(2) + "\n");
  std::cout << "trained in " << duration(1000 * report.seconds) << "; model in " << out.string() << "\n";
}

void registerTrainDetector(CLI::App& app) {
  CLI::App* train = subcommandGroup(app, "train", "train a network");
  auto args = std::make_shared<TrainDetectorArgs>();
  CLI::App* cmd = train->add_subcommand("detector", "train the RGB-D detector (heatmap, codes, masks)");
  cmd->add_option("--data", args->data, "data set folder (DIR/scenes/<split>)")->required();
  cmd->add_option("--config", args->config, "detector config JSON (assets/detector/train_config.json)")->required();
  cmd->add_option("--out", args->out, "output folder: model, checkpoint, log, curve")->required();
  cmd->add_option("--field", args->field, "trained field model folder: its codes supervise the V map (default: none, no code loss)");
  cmd->add_option("--split", args->split, "scene split to train on")->capture_default_str();
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->add_option("--max-frames", args->maxFrames, "use only the first N frames (0 = all)")->capture_default_str();
  cmd->add_option("--frames", args->frames,
                  "how the frames are held: memory, stream (read from disk batch by batch, memory flat in the "
                  "number of frames), auto (stream when the prepared frames would take more than " +
                      std::to_string(nets::kInMemoryFrameBytesLimit >> 20) + " MiB)")
      ->check(CLI::IsMember({"auto", "memory", "stream"}))
      ->capture_default_str();
  cmd->add_option("--init", args->init, "start from this trained detector folder's weights (fine-tuning)");
  cmd->add_flag("--resume", args->resume, "continue from OUT/detector_checkpoint.pt");
  options::addDistributedOptions(cmd, args->dist);
  cmd->callback([args, cmd] { runTrainDetector(*args, *cmd); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainDetector)
}  // namespace dtf::cli

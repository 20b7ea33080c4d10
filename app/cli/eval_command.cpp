// `dtf eval STAGE --data DIR --split test --out RESULT.json [...]`: evaluates one stage of the
// method on DIR/scenes/<split>, each stage a subcommand with only its own options:
//   detector  AP of the peaks per category and mean, mask IoU of hits, code error against the
//             field's codes (with --field: training instances from its manifest, unseen ones by
//             its auto-decoding on DIR/instances/<split>/*.sdf, cached in RESULT.codes.json),
//             milliseconds per frame. See nets/detector/evaluation.h.
//   pipeline  the whole method (detector or --masks gt, pose, --refine N, meshes): the NOCS table in
//             both IoU modes, Chamfer distance and FPS (nets/pipeline/evaluation.h). Its options are
//             the pipeline's (app/options/pipeline_flags.h), as in `dtf detect` and `dtf bench`.
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/pipeline_commands.h"
#include "app/cli/shared_options.h"
#include "app/options/pipeline_flags.h"
#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/number_format.h"
#include "core/io/nocs_frame_reader.h"
#include "core/training/progress_bar.h"
#include "nets/detector/dataset.h"
#include "nets/detector/evaluation.h"
#include "nets/detector/reference_codes.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/evaluation.h"
#include "nets/pipeline/settings.h"
#include "nets/pose/model_io.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

// What both stages read.
struct EvalArgs {
  std::string data, split = "test", out, device = "cpu";
  int threads = 0, maxFrames = 0;
};

struct DetectorEvalArgs : EvalArgs {
  nets::PipelineSettings pipeline;  // the detector's folder and decoding only
  std::string field;                // reference codes for the code error; empty: none
};

struct PipelineEvalArgs : EvalArgs {
  nets::PipelineSettings pipeline;
  std::string masks = "detector", objectsDir;  // objectsDir: where gt.json and pred.json go
  bool noChamfer = false;
  bool scored = true;  // false: a split of frames without ground truth, predictions only (checkSplit)
};

// The settings a run resolves: ground-truth masks come with the true categories, leaving nothing
// for the point classifier to correct (and the category check's auto rule sees it off).
nets::ResolvedPipelineSettings resolvedSettings(const PipelineEvalArgs& a) {
  nets::PipelineSettings s = a.pipeline;
  if (a.masks == "gt") s.pointClassifier = false;
  return s.resolve(s.refineIterations);
}

// The reference codes of instances the field was not trained on are fitted to their SDF samples,
// which `dtf synth` writes only with --sdf-samples: without them the code error would quietly
// leave those instances out.
void requireSamplesOfUnseenInstances(const DetectorEvalArgs& a) {
  const auto dir = std::filesystem::path(a.data) / "instances" / a.split;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  const nets::FieldCodeTable trained = nets::readFieldCodeTable(a.field);
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".ply") continue;
    const std::string name = entry.path().stem().string();
    const auto samples = dir / (name + ".sdf");
    if (!trained.find(name) && !std::filesystem::exists(samples, ec))
      throw InputError(samples.string(), "not found: --field fits the codes of instances it was not trained on to their SDF "
                                         "samples (write them with dtf synth --sdf-samples, or drop --field)");
  }
}

nlohmann::json evalDetectorStage(const DetectorEvalArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::DetectorModel model = nets::DetectorModel::load(a.pipeline.detector, device);
  // No refinement in this stage: auto switches resolve off.
  nets::configureDetector(a.pipeline.resolve(0), model);
  std::unique_ptr<nets::FieldCodeTable> codes;
  if (!a.field.empty()) {
    requireSamplesOfUnseenInstances(a);
    std::cout << "reference codes from " << a.field << " ...\n";
    const std::filesystem::path out(a.out);
    codes = std::make_unique<nets::FieldCodeTable>(nets::referenceCodesForSplit(
        a.field, a.data, a.split, device, (out.parent_path() / out.stem()).string() + ".codes.json", &std::cout));
  }
  const auto sceneDir = std::filesystem::path(a.data) / "scenes" / a.split;
  std::unique_ptr<TrainingProgressBar> bar;
  auto eval = nets::evaluateDetector(model, sceneDir, codes.get(), a.maxFrames, [&](int done, int total) {
    if (!bar) bar = std::make_unique<TrainingProgressBar>("eval detector", total, std::cerr);
    bar->update(done);
  });
  if (bar) bar->finish();
  nlohmann::json j = eval.toJson();
  j["stage"] = "detector";
  j["data"] = a.data;
  j["split"] = a.split;
  j["model"] = a.pipeline.detector;
  j["weak_score_threshold"] = model.config.weakScoreThreshold;
  j["detector_mirror"] = model.mirrorAverage;
  j["field"] = a.field;
  j["threads"] = torch::get_num_threads();
  j["device"] = a.device;
  j["input_size"] = {model.config.inputWidth, model.config.inputHeight};
  j["score_threshold"] = model.config.scoreThreshold;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "category  objects  hits  named wrongly  detections     AP\n";
  for (int i = 0; i < 6; ++i) {
    const auto& c = eval.categories[i];
    std::cout << std::left << std::setw(8) << categoryName(kCategories[i]) << std::right << std::setw(9)
              << c.groundTruths << std::setw(6) << c.hits << std::setw(15) << c.missedAsOtherCategory << std::setw(12)
              << c.detections << std::setw(7);
    if (c.groundTruths) std::cout << c.ap << "\n";
    else std::cout << "-" << "\n";  // no ground truth: left out of the mean
  }
  const nlohmann::json& meanAp = j["mean"]["ap"];
  std::cout << "mean AP ";
  if (meanAp.is_null()) std::cout << "- (no ground truth)";
  else std::cout << meanAp.get<double>() << " over the categories with ground truth";
  std::cout << ", " << duration(eval.msPerFrame) << "/frame over "
            << eval.frames << " frames\n";
  return j;
}

// The whole method on the split: detector (or ground-truth masks), pose regression, optional IR
// refinement, meshes from the field; NOCS metrics in both IoU modes, Chamfer distance and FPS.
nlohmann::json evalPipelineStage(const PipelineEvalArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  if (a.masks != "detector" && a.masks != "gt") throw InputError("--masks", "must be detector or gt, got '" + a.masks + "'");
  const nets::ResolvedPipelineSettings settings = resolvedSettings(a);
  nets::FieldModel field = nets::loadFieldModel(a.pipeline.field, device);
  nets::PoseNetwork pose = nets::loadPoseModel(a.pipeline.pose, device);
  std::unique_ptr<nets::DetectorModel> detector;
  if (a.masks == "detector") {
    detector = std::make_unique<nets::DetectorModel>(nets::DetectorModel::load(a.pipeline.detector, device));
    nets::configureDetector(settings, *detector);
  }
  nets::PipelineEvalOptions o;
  o.pipeline = nets::pipelineOptions(settings, field, nets::loadPointClassifierFor(settings));
  o.chamfer = !a.noChamfer;
  o.maxFrames = a.maxFrames;
  o.groundTruth = a.scored;
  std::unique_ptr<TrainingProgressBar> bar;
  nets::PipelineEvaluation ev = nets::evaluatePipeline(detector.get(), pose, field, a.data, a.split, o, [&](int done, int total) {
    if (!bar) bar = std::make_unique<TrainingProgressBar>("eval pipeline", total, std::cerr);
    bar->update(done);
  });
  if (bar) bar->finish();
  std::cout << ev.table();
  // Objects without points never reach the metrics as predictions: say so, or a broken depth
  // channel looks like a bad model.
  if (ev.droppedDistractors > 0)
    std::cout << ev.droppedDistractors << " detection(s) dropped as distractors by the point classifier\n";
  if (ev.droppedObjects > ev.droppedDistractors)
    std::cerr << "note: " << ev.droppedObjects - ev.droppedDistractors
              << " detected object(s) were dropped before pose estimation (no valid depth in their mask); "
                 "see \"dropped_objects\" in the report\n";
  if (!a.objectsDir.empty()) {
    nets::writePipelineObjects(a.objectsDir, ev);
    if (ev.scored) std::cout << "objects written to " << a.objectsDir << "/gt.json and pred.json (dtf metrics reads them)\n";
    else std::cout << "predicted objects written to " << a.objectsDir << "/pred.json\n";
  }
  nlohmann::json j = ev.toJson();
  j.update(settings.toJson());
  j["stage"] = "pipeline";
  j["data"] = a.data;
  j["split"] = a.split;
  j["masks"] = a.masks;
  j["point_classifier"]["distractor_class"] =
      o.pipeline.pointCategory.classifier && (*o.pipeline.pointCategory.classifier)->config().distractorClass;
  j["detector"] = detector ? a.pipeline.detector : "";
  // The detector's effective decoding; with ground-truth masks there is none.
  if (detector) {
    j["weak_score_threshold"] = detector->config.weakScoreThreshold;
    j["detector_mirror"] = detector->mirrorAverage;
  } else {
    j.erase("weak_score_threshold");
    j.erase("detector_mirror");
  }
  j["threads"] = torch::get_num_threads();
  j["device"] = a.device;
  return j;
}

// Checked before the run, not after minutes of it: the output first, then (checkSplit) the input.
void checkOutput(const EvalArgs& a) {
  nets::configureTorchThreads(a.threads);
  requireOutputFolder(a.out, "--out");
}

// `annotations`: the files every frame needs to be scored (the detector's mask and meta; the
// pipeline's gt.json too). A split of bare captures would otherwise stop at its first frame's
// missing mask, or, with masks but no gt.json, score every prediction a false positive and print
// a table of zeros. Returns true when every frame has them; false when none has and
// `allowUnscored` (predictions only); otherwise a split lacking them is an error ending in
// `advice` (and a split with some is always one: half a table would read like a whole one).
bool checkSplit(const EvalArgs& a, const std::vector<std::string>& annotations, bool allowUnscored = false,
                const std::string& advice = "run dtf detect --frame DIR/NNNN (or the viewer's Detect)") {
  // An empty split would print a table "over 0 frames" and exit 0: say what is missing instead.
  const std::filesystem::path scenes = std::filesystem::path(a.data) / "scenes" / a.split;
  if (!std::filesystem::is_directory(scenes)) throw InputError(scenes.string(), "no such folder (expected DIR/scenes/<split>)");
  std::vector<std::string> frames = listNocsFrames(scenes.string());
  if (frames.empty()) throw InputError(scenes.string(), "holds no frames (NNNN_color.png)");
  if (a.maxFrames > 0 && frames.size() > static_cast<size_t>(a.maxFrames)) frames.resize(static_cast<size_t>(a.maxFrames));
  std::string list;
  for (const std::string& suffix : annotations) list += (list.empty() ? "NNNN" : ", NNNN") + suffix;
  size_t without = 0;
  std::string firstMissing;
  for (const std::string& prefix : frames)
    for (const std::string& suffix : annotations)
      if (!std::filesystem::exists(prefix + suffix)) {
        if (without++ == 0) firstMissing = prefix + suffix;
        break;
      }
  if (without == 0) return true;
  if (without == frames.size() && allowUnscored) return false;
  const std::string why =
      ": dtf eval scores predictions against ground truth; for predictions on frames without it, " + advice;
  if (without == frames.size())
    throw InputError(scenes.string(), "has no ground truth to score (each frame needs " + list + "; none of its " +
                                          std::to_string(frames.size()) + " frame(s) has them all: " + firstMissing +
                                          " is missing)" + why);
  throw InputError(scenes.string(), std::to_string(without) + " of its " + std::to_string(frames.size()) +
                                        " frame(s) lack ground truth, the first " + firstMissing + why);
}

void writeResult(const EvalArgs& a, const nlohmann::json& result) {
  writeBytesAtomically(a.out, result.dump(2) + "\n");
  std::cout << "written " << a.out << "\n";
}

// The options of both stages.
void addEvalOptions(CLI::App* cmd, EvalArgs& a) {
  cmd->add_option("--data", a.data, "data set folder (DIR/scenes/<split>)")->required();
  cmd->add_option("--split", a.split, "scene split")->capture_default_str();
  cmd->add_option("--out", a.out, "result JSON")->required();
  cmd->add_option("--max-frames", a.maxFrames, "evaluate only the first N frames (0 = all)")->capture_default_str();
  addDeviceOption(cmd, a.device);
  addThreadsOption(cmd, a.threads);
}

// The detector's options under --masks gt, whose ground-truth masks and categories replace the
// detector and the point classifier: given, they fail instead of being ignored.
void rejectDetectorOptionsUnderGtMasks(const CLI::App& cmd, const PipelineEvalArgs& a) {
  if (a.masks != "gt") return;
  std::string list;
  for (const char* name : {"--detector", "--weak-score-threshold", "--detector-mirror", "--point-classifier", "--classifier",
                           "--point-classifier-probability", "--point-classifier-scores"})
    if (cmd.get_option(name)->count() > 0) list += (list.empty() ? "" : ", ") + std::string(name);
  if (!list.empty())
    throw InputError("--masks gt", "does not read " + list +
                                       ": the ground-truth masks and categories replace the detector and the point classifier");
}

// Every option of `other` that `cmd` lacks, hidden in cmd: given, it fails naming the subcommand
// that reads it, instead of CLI11's bare "not expected".
void refuseOptionsOf(CLI::App* cmd, const CLI::App& other) {
  const std::string message = " is an option of dtf " + other.get_parent()->get_name() + " " + other.get_name() +
                              ", not of dtf " + cmd->get_parent()->get_name() + " " + cmd->get_name();
  for (const CLI::Option* opt : other.get_options()) {
    const std::string name = opt->get_name();
    if (name.rfind("--", 0) != 0 || name == "--help" || cmd->get_option_no_throw(name) != nullptr) continue;
    auto refuse = [name, message](auto&&...) -> void {
      throw CLI::ValidationError(name + message, CLI::ExitCodes::ValidationError);
    };
    if (opt->get_items_expected_min() == 0) cmd->add_flag_function(name, [refuse](int64_t) { refuse(); }, "")->group("");
    else cmd->add_option_function<std::string>(name, [refuse](const std::string&) { refuse(); }, "")->group("");
  }
}

CLI::App* addPipelineStage(CLI::App* eval, const SettingsProbe& probe) {
  auto args = std::make_shared<PipelineEvalArgs>();
  CLI::App* cmd = eval->add_subcommand(
      "pipeline", "the whole method (detector or --masks gt, pose, refinement, meshes): the NOCS table in both IoU "
                  "modes, Chamfer distance and FPS");
  addEvalOptions(cmd, *args);
  options::addModelFolderFlags(cmd, args->pipeline);
  options::addPipelineFlags(cmd, args->pipeline);
  cmd->add_option("--masks", args->masks, "detector or gt (ground-truth masks)")
      ->check(CLI::IsMember({"detector", "gt"}))
      ->capture_default_str();
  cmd->add_option("--objects", args->objectsDir,
                  "also write the true and predicted objects as DIR/gt.json and DIR/pred.json (the format of dtf metrics)");
  cmd->add_flag("--no-chamfer", args->noChamfer, "skip meshes and the Chamfer distance");
  cmd->get_option("--point-classifier")->description(cmd->get_option("--point-classifier")->get_description() +
                                                     " (off with --masks gt, which carry the true categories)");
  cmd->callback([args, cmd, probe] {
    rejectDetectorOptionsUnderGtMasks(*cmd, *args);
    if (probe) return probe(args->pipeline);
    checkOutput(*args);
    if (!args->objectsDir.empty() && std::filesystem::exists(args->objectsDir) && !std::filesystem::is_directory(args->objectsDir))
      throw InputError(args->objectsDir, "is a file: --objects needs a folder for gt.json and pred.json");
    // A split of the user's own captures: their predictions are still worth a run (pred.json and
    // the timings), but only where they are written somewhere.
    const bool canRunUnscored = args->masks == "detector" && !args->objectsDir.empty();
    args->scored = checkSplit(*args, {"_mask.png", "_meta.txt", "_gt.json"}, canRunUnscored,
                              args->masks == "gt" ? "run dtf eval pipeline without --masks gt and with --objects DIR"
                                                  : "add --objects DIR to write them to DIR/pred.json");
    if (!args->scored)
      std::cout << "no ground truth in " << (std::filesystem::path(args->data) / "scenes" / args->split).string()
                << ": predictions only, nothing scored\n";
    writeResult(*args, evalPipelineStage(*args));
  });
  return cmd;
}

CLI::App* addDetectorStage(CLI::App* eval, const CLI::App& pipelineStage) {
  auto args = std::make_shared<DetectorEvalArgs>();
  CLI::App* cmd = eval->add_subcommand(
      "detector", "AP of the detector's peaks per category, mask IoU of hits, code error against the field's codes "
                  "(with --field), milliseconds per frame");
  addEvalOptions(cmd, *args);
  addDetectorOption(cmd, args->pipeline.detector);
  options::addDetectorDecodingFlags(cmd, args->pipeline);
  cmd->add_option("--field", args->field,
                  "field model folder whose codes the detector's are compared with (none when not given: no code error)");
  refuseOptionsOf(cmd, pipelineStage);
  cmd->callback([args] {
    checkOutput(*args);
    checkSplit(*args, {"_mask.png", "_meta.txt"});
    writeResult(*args, evalDetectorStage(*args));
  });
  return cmd;
}

}  // namespace

CLI::App* addEvalCommand(CLI::App& app, SettingsProbe probe) {
  CLI::App* eval = app.add_subcommand("eval", "evaluate a stage of the method on a data set split: dtf eval detector "
                                              "or dtf eval pipeline (each with its own options)");
  eval->require_subcommand(1);
  // The stage was an option before it was a subcommand.
  eval->add_option_function<std::string>(
          "--stage",
          [](const std::string& stage) {
            throw CLI::ValidationError("--stage " + stage + " is now a subcommand: dtf eval " + stage + " ...",
                                       CLI::ExitCodes::ValidationError);
          },
          "")
      ->group("");
  const CLI::App* pipeline = addPipelineStage(eval, probe);
  addDetectorStage(eval, *pipeline);
  return eval;
}

namespace {
void registerEval(CLI::App& app) { addEvalCommand(app); }
}  // namespace
DTF_REGISTER_COMMAND(registerEval)
}  // namespace dtf::cli

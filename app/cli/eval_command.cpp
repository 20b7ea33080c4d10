// `dtf eval --data DIR --split test --stage STAGE --out RESULT.json [...]`: evaluates one stage of
// the method on DIR/scenes/<split>. Stages:
//   detector  AP of the peaks per category and mean, mask IoU of hits, code error against the
//             field's codes (with --field: training instances from its manifest, unseen ones by
//             its auto-decoding on DIR/instances/<split>/*.sdf, cached in RESULT.codes.json),
//             milliseconds per frame. See core/nets/detector_evaluation.h.
//   pipeline  the whole method (detector or --masks gt, pose, --refine N, meshes): the NOCS table in
//             both IoU modes, Chamfer distance and FPS (core/nets/pipeline_evaluation.h).
// Extension point: a stage is one entry of stageRunners().
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "app/cli/command.h"
#include "app/cli/decoding_options.h"
#include "core/common/number_format.h"
#include "app/cli/shared_options.h"
#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nets/detector_dataset.h"
#include "core/nets/detector_evaluation.h"
#include "core/nets/detector_reference_codes.h"
#include "core/nets/field_model_io.h"
#include "core/nets/field_weights_export.h"
#include "core/nets/pipeline_evaluation.h"
#include "core/nets/pose_model_io.h"
#include "core/nets/torch_runtime.h"
#include "core/nets/training_progress_bar.h"

namespace dtf::cli {
namespace {

struct EvalArgs {
  // Empty model folders are the shipped ones (shared_options.h); an empty --field means no
  // reference codes in stage detector and the shipped field in stage pipeline.
  std::string data, split = "test", stage = "detector", out, detectorModel, field, device = "cpu";
  int threads = 0, maxFrames = 0;
  // The full pipeline.
  std::string poseModel, masks = "detector";
  int refine = 0;
  int poseSubsets = nets::PipelineOptions{}.poseSubsets;
  int refineSteps = nets::SdfAlignmentOptions{}.steps, refinePoints = nets::SdfAlignmentOptions{}.maxPoints;
  std::string refineScale = nets::SdfAlignmentOptions{}.optimiseScale ? "on" : "off";
  bool noChamfer = false;
  std::string pointClassifier = "on", classifierModel;
  float pointClassifierProbability = nets::PointCategoryOptions{}.minProbability;
  std::string pointClassifierScores = "on";
  std::string categoryCheck = "auto";
  float categorySwitchRatio = nets::CategoryCheckOptions{}.switchRatio;
  float categoryMinScore = nets::CategoryCheckOptions{}.minHeatmapScore;
  std::string headingCheck = "auto";
  field::HeadingSearchOptions heading;
  std::string objectsDir;  // stage pipeline: where gt.json and pred.json go
  std::optional<double> weakScoreThreshold;  // overrides the detector config's
  std::string detectorMirror = "auto";
  std::string mugHeading = "auto";
};

// The detector with the command's decoding overrides.
nets::DetectorModel loadDetector(const EvalArgs& a, torch::Device device) {
  nets::DetectorModel model = nets::DetectorModel::load(a.detectorModel, device);
  applyWeakScore(model, a.weakScoreThreshold);
  applyDetectorMirror(model, a.detectorMirror, a.refine);
  return model;
}

// The reference codes of instances the field was not trained on are fitted to their SDF samples,
// which `dtf synth` writes only with --sdf-samples: without them the code error would quietly
// leave those instances out.
void requireSamplesOfUnseenInstances(const EvalArgs& a) {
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

nlohmann::json evalDetectorStage(const EvalArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  nets::DetectorModel model = loadDetector(a, device);
  std::unique_ptr<nets::FieldCodeTable> codes;
  if (!a.field.empty()) {
    requireSamplesOfUnseenInstances(a);
    std::cout << "reference codes from " << a.field << " ...\n";
    const std::filesystem::path out(a.out);
    codes = std::make_unique<nets::FieldCodeTable>(nets::referenceCodesForSplit(
        a.field, a.data, a.split, device, (out.parent_path() / out.stem()).string() + ".codes.json", &std::cout));
  }
  const auto sceneDir = std::filesystem::path(a.data) / "scenes" / a.split;
  std::unique_ptr<nets::TrainingProgressBar> bar;
  auto eval = nets::evaluateDetector(model, sceneDir, codes.get(), a.maxFrames, [&](int done, int total) {
    if (!bar) bar = std::make_unique<nets::TrainingProgressBar>("eval detector", total, std::cerr);
    bar->update(done);
  });
  if (bar) bar->finish();
  nlohmann::json j = eval.toJson();
  j["stage"] = "detector";
  j["data"] = a.data;
  j["split"] = a.split;
  j["model"] = a.detectorModel;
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
nlohmann::json evalPipelineStage(const EvalArgs& a) {
  torch::Device device = nets::parseDevice(a.device);
  if (a.masks != "detector" && a.masks != "gt") throw InputError("--masks", "must be detector or gt, got '" + a.masks + "'");
  const std::string fieldDir = a.field.empty() ? shippedAssetPath("field/model") : a.field;
  nets::FieldModel field = nets::loadFieldModel(fieldDir, device);
  nets::PoseNetwork pose = nets::loadPoseModel(a.poseModel, device);
  std::unique_ptr<nets::DetectorModel> detector;
  if (a.masks == "detector") detector = std::make_unique<nets::DetectorModel>(loadDetector(a, device));
  nets::PipelineEvalOptions o;
  o.pipeline.refineIterations = a.refine;
  o.pipeline.poseSubsets = a.poseSubsets;
  o.pipeline.refine.alignment.steps = a.refineSteps;
  o.pipeline.refine.alignment.optimiseScale = a.refineScale == "on";
  o.pipeline.refine.alignment.maxPoints = a.refinePoints;
  // Ground-truth masks come with the true categories: nothing for the classifier to correct.
  o.pipeline.pointCategory.classifier =
      a.masks == "gt" ? nullptr : nets::pointClassifierFor(a.pointClassifier, a.classifierModel);
  o.pipeline.pointCategory.minProbability = a.pointClassifierProbability;
  o.pipeline.pointCategory.weightScores = a.pointClassifierScores == "on";
  o.pipeline.categoryCheck.enabled =
      nets::categoryCheckEnabled(a.categoryCheck, a.refine, o.pipeline.pointCategory.classifier != nullptr);
  o.pipeline.categoryCheck.switchRatio = a.categorySwitchRatio;
  o.pipeline.categoryCheck.minHeatmapScore = a.categoryMinScore;
  if (o.pipeline.categoryCheck.enabled) o.pipeline.categoryCheck.shapes = nets::categoryShapeSet(field);
  o.pipeline.headingCheck.enabled = nets::headingCheckEnabled(a.headingCheck, a.refine);
  o.pipeline.headingCheck.search = a.heading;
  o.pipeline.headingCheck.localEnabled = nets::mugHeadingEnabled(a.mugHeading, a.refine);
  if (o.pipeline.headingCheck.enabled || o.pipeline.headingCheck.localEnabled)
    o.pipeline.headingCheck.weights =
        o.pipeline.categoryCheck.shapes ? o.pipeline.categoryCheck.shapes->weights() : nets::plainFieldWeights(field);
  o.chamfer = !a.noChamfer;
  o.maxFrames = a.maxFrames;
  std::unique_ptr<nets::TrainingProgressBar> bar;
  nets::PipelineEvaluation ev = nets::evaluatePipeline(detector.get(), pose, field, a.data, a.split, o, [&](int done, int total) {
    if (!bar) bar = std::make_unique<nets::TrainingProgressBar>("eval pipeline", total, std::cerr);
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
    std::cout << "objects written to " << a.objectsDir << "/gt.json and pred.json (dtf metrics reads them)\n";
  }
  nlohmann::json j = ev.toJson();
  j["stage"] = "pipeline";
  j["data"] = a.data;
  j["split"] = a.split;
  j["masks"] = a.masks;
  j["refine_iterations"] = a.refine;
  j["refine_steps"] = a.refineSteps;
  j["refine_scale"] = a.refineScale;
  j["refine_points"] = a.refinePoints;
  j["point_classifier"] = {{"enabled", o.pipeline.pointCategory.classifier != nullptr},
                           {"model", o.pipeline.pointCategory.classifier ? a.classifierModel : ""},
                           {"min_probability", a.pointClassifierProbability},
                           {"weight_scores", o.pipeline.pointCategory.weightScores},
                           {"distractor_class", o.pipeline.pointCategory.classifier &&
                                                    (*o.pipeline.pointCategory.classifier)->config().distractorClass}};
  j["category_check"] = {{"enabled", o.pipeline.categoryCheck.enabled},
                         {"switch_ratio", o.pipeline.categoryCheck.switchRatio},
                         {"min_heatmap_score", o.pipeline.categoryCheck.minHeatmapScore}};
  j["mug_heading"] = o.pipeline.headingCheck.localEnabled;
  j["heading_check"] = {{"enabled", o.pipeline.headingCheck.enabled},
                        {"switch_ratio", a.heading.switchRatio},
                        {"coarse_headings", a.heading.coarseHeadings},
                        {"fine_rounds", a.heading.fineRounds},
                        {"points", a.heading.points},
                        {"translation_steps", a.heading.translationSteps}};
  j["pose_model"] = a.poseModel;
  j["pose_subsets"] = a.poseSubsets;
  j["field"] = fieldDir;
  j["detector"] = a.masks == "detector" ? a.detectorModel : "";
  if (detector) j["weak_score_threshold"] = detector->config.weakScoreThreshold;
  if (detector) j["detector_mirror"] = detector->mirrorAverage;
  j["threads"] = torch::get_num_threads();
  j["device"] = a.device;
  return j;
}

const std::map<std::string, std::function<nlohmann::json(const EvalArgs&)>>& stageRunners() {
  static const std::map<std::string, std::function<nlohmann::json(const EvalArgs&)>> runners = {
      {"detector", evalDetectorStage},
      {"pipeline", evalPipelineStage},
  };
  return runners;
}

void runEval(const EvalArgs& a) {
  nets::configureTorchThreads(a.threads);
  auto it = stageRunners().find(a.stage);
  if (it == stageRunners().end()) {
    std::string known;
    for (const auto& [name, _] : stageRunners()) known += (known.empty() ? "" : ", ") + name;
    throw InputError("--stage", "unknown stage '" + a.stage + "' (known: " + known + ")");
  }
  // Checked before the run, not after minutes of it.
  requireOutputFolder(a.out, "--out");
  if (!a.objectsDir.empty() && std::filesystem::exists(a.objectsDir) && !std::filesystem::is_directory(a.objectsDir))
    throw InputError(a.objectsDir, "is a file: --objects needs a folder for gt.json and pred.json");
  // An empty split would print a table "over 0 frames" and exit 0: say what is missing instead.
  const std::filesystem::path scenes = std::filesystem::path(a.data) / "scenes" / a.split;
  if (!std::filesystem::is_directory(scenes)) throw InputError(scenes.string(), "no such folder (expected DIR/scenes/<split>)");
  if (listNocsFrames(scenes.string()).empty()) throw InputError(scenes.string(), "holds no frames (NNNN_color.png)");
  nlohmann::json result = it->second(a);
  writeBytesAtomically(a.out, result.dump(2) + "\n");
  std::cout << "written " << a.out << "\n";
}

// Options that only one kind of run reads, so that giving them to another fails instead of being
// ignored: the pipeline's options under stage detector (the default stage), and the detector's
// under --masks gt, whose ground-truth masks and categories replace the detector and the point
// classifier.
void rejectOptionsOutsideTheirStage(const CLI::App& cmd, const EvalArgs& a) {
  auto given = [&](std::initializer_list<const char*> names) {
    std::string list;
    for (const char* name : names)
      if (cmd.get_option(name)->count() > 0) list += (list.empty() ? "" : ", ") + std::string(name);
    return list;
  };
  if (a.stage == "detector") {
    const std::string list =
        given({"--pose", "--refine", "--pose-subsets", "--refine-scale", "--refine-steps", "--refine-points", "--masks",
               "--objects", "--no-chamfer", "--point-classifier", "--classifier", "--point-classifier-probability",
               "--point-classifier-scores", "--mug-heading", "--category-check", "--category-switch-ratio",
               "--category-min-score", "--heading-check", "--heading-switch-ratio", "--heading-coarse",
               "--heading-fine-rounds", "--heading-points", "--heading-translation-steps"});
    if (!list.empty())
      throw InputError("--stage detector", "does not read " + list + ": they apply to --stage pipeline (add it, or drop them)");
  }
  if (a.stage == "pipeline" && a.masks == "gt") {
    const std::string list = given({"--detector", "--weak-score-threshold", "--detector-mirror", "--point-classifier",
                                    "--classifier", "--point-classifier-probability", "--point-classifier-scores"});
    if (!list.empty())
      throw InputError("--masks gt", "does not read " + list +
                                         ": the ground-truth masks and categories replace the detector and the point classifier");
  }
}

void registerEval(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "evaluate a stage of the method on a data set split");
  cmd->add_option("--data", args->data, "data set folder (DIR/scenes/<split>)")->required();
  cmd->add_option("--split", args->split, "scene split")->capture_default_str();
  cmd->add_option("--stage", args->stage, "what to evaluate: detector, or pipeline (the whole method)")->capture_default_str();
  cmd->add_option("--out", args->out, "result JSON")->required();
  addDetectorOption(cmd, args->detectorModel);
  cmd->add_option("--field", args->field,
                  "field model folder: stage detector, reference codes for the code error (none when not given); "
                  "stage pipeline, the shapes (default: the shipped one)");
  cmd->add_option("--max-frames", args->maxFrames, "evaluate only the first N frames (0 = all)")->capture_default_str();
  addPoseOption(cmd, args->poseModel, "stage pipeline: ");
  cmd->add_option("--refine", args->refine, "IR refinement iterations (stage pipeline)")->capture_default_str();
  addPoseSubsetsOption(cmd, args->poseSubsets, "stage pipeline: ");
  cmd->add_option("--refine-scale", args->refineScale,
                  "stage pipeline: on or off: each IR alignment also rescales the object (off: the pose regression's size stays)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--refine-steps", args->refineSteps, "stage pipeline: gradient steps of each IR alignment")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--refine-points", args->refinePoints, "stage pipeline: observed points each IR alignment fits (random subset)")
      ->check(CLI::Range(16, 100000))
      ->capture_default_str();
  cmd->add_option("--masks", args->masks, "stage pipeline: detector or gt (ground-truth masks)")->capture_default_str();
  cmd->add_option("--objects", args->objectsDir,
                  "stage pipeline: also write the true and predicted objects as DIR/gt.json and DIR/pred.json "
                  "(the format of dtf metrics)");
  cmd->add_flag("--no-chamfer", args->noChamfer, "stage pipeline: skip meshes and the Chamfer distance");
  cmd->add_option("--point-classifier", args->pointClassifier,
                  "stage pipeline: on or off: the point classifier's opinion on each detection's category, before the pose "
                  "(off with --masks gt, which carry the true categories)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  addClassifierOption(cmd, args->classifierModel, "stage pipeline: ");
  cmd->add_option("--point-classifier-probability", args->pointClassifierProbability,
                  "stage pipeline: rename a detection when the classifier gives another category at least this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  addWeakScoreOption(cmd, args->weakScoreThreshold);
  addDetectorMirrorOption(cmd, args->detectorMirror);
  addMugHeadingOption(cmd, args->mugHeading, "stage pipeline: ");
  cmd->add_option("--point-classifier-scores", args->pointClassifierScores,
                  "stage pipeline: on or off: multiply each object's score by the classifier's probability of its category")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_option("--category-check", args->categoryCheck,
                  "stage pipeline: auto (on with --refine when the point classifier is off), on or off: a second opinion on the detector's category "
                  "from the fit of each plausible category's shapes to the points")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd->add_option("--category-switch-ratio", args->categorySwitchRatio,
                  "stage pipeline: switch when another category's fit residual is below this times the detector's")
      ->capture_default_str();
  cmd->add_option("--category-min-score", args->categoryMinScore,
                  "stage pipeline: try only categories with at least this heatmap probability at the peak")
      ->capture_default_str();
  cmd->add_option("--heading-check", args->headingCheck,
                  "stage pipeline: auto (on with --refine), on or off: turn cameras and laptops to the heading "
                  "at which their shape fits the points best")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd->add_option("--heading-switch-ratio", args->heading.switchRatio,
                  "stage pipeline: take another heading when its fit residual is below this times the pose stage's")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--heading-coarse", args->heading.coarseHeadings, "stage pipeline: headings tried all round")
      ->check(CLI::Range(1, 360))
      ->capture_default_str();
  cmd->add_option("--heading-fine-rounds", args->heading.fineRounds,
                  "stage pipeline: rounds of halved turns around the best two headings")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  cmd->add_option("--heading-points", args->heading.points, "stage pipeline: observed points each heading is scored on")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();
  cmd->add_option("--heading-translation-steps", args->heading.translationSteps,
                  "stage pipeline: Gauss-Newton steps of the shape's position at each heading")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->callback([args, cmd] {
    rejectOptionsOutsideTheirStage(*cmd, *args);
    runEval(*args);
  });
}

}  // namespace
DTF_REGISTER_COMMAND(registerEval)
}  // namespace dtf::cli

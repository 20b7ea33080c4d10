// `dtf bench [--frames-dir DIR] [--out BENCH.json] [--repeats N] [--refine N] [--threads N] [--category-check M]
// [--heading-check M] [--point-classifier on|off] [--pose-subsets K]`: how fast the pipeline is, per stage, on a folder of NOCS-layout frames (default the shipped demo). Every frame
// runs `repeats` times as `dtf detect` runs it (detector, peaks, pose regression: the end-to-end
// FPS), then once with the optional stages (IR refinement, code inference, mesh extraction) to
// time them per object. Medians over all runs. BENCH.json:
//   {"fps_end_to_end":, "stages_ms": {"detector", "peaks", "point_classifier" (per frame), "pose_per_object",
//    "code_inference_per_object",
//    "category_check", "heading_check" (per frame, 0 unless --category-check / --heading-check on),
//    "mesh_extraction_per_object", "refinement_per_object", "end_to_end"}, "threads":, "resolution": [w, h], ...}
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/decoding_options.h"
#include "core/common/median.h"
#include "core/common/number_format.h"
#include "app/cli/shared_options.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/nocs_frame_reader.h"
#include "core/nets/detector_model.h"
#include "core/nets/field_model_io.h"
#include "core/nets/field_weights_export.h"
#include "core/nets/pipeline_estimator.h"
#include "core/nets/pose_model_io.h"
#include "core/nets/torch_runtime.h"
#include "core/nets/training_progress_bar.h"

namespace dtf::cli {
namespace {

struct BenchArgs {
  // Empty model folders are the shipped ones (shared_options.h).
  std::string frames = shippedAssetPath("demo"), out, detector, pose, field, device = "cpu";
  int repeats = 5, refine = 2, threads = 0;
  int poseSubsets = nets::PipelineOptions{}.poseSubsets;
  std::string detectorMirror = "auto";
  std::string mugHeading = "auto";
  std::string categoryCheck = "auto";  // of the end-to-end runs, which do not refine: auto is off
  std::string headingCheck = "auto";   // the same
  std::string pointClassifier = "on", classifier;
  bool endToEndOnly = false;           // skip the optional stages' pass (it takes minutes)
};

// The frames of `folder`, or when it holds none those of its subfolders (assets/demo keeps its
// clean and real-style frames in clean/ and real/), in name order.
std::vector<std::string> framesToBenchmark(const std::string& folder) {
  if (!std::filesystem::is_directory(folder)) throw InputError(folder, "--frames-dir must be a folder of NOCS-layout frames");
  std::vector<std::string> prefixes = listNocsFrames(folder);
  if (!prefixes.empty()) return prefixes;
  std::vector<std::filesystem::path> subfolders;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_directory()) subfolders.push_back(entry.path());
  std::sort(subfolders.begin(), subfolders.end());
  for (const auto& sub : subfolders)
    for (std::string& p : listNocsFrames(sub)) prefixes.push_back(std::move(p));
  if (prefixes.empty()) throw InputError(folder, "no frames (NNNN_color.png) here or in its subfolders to benchmark");
  return prefixes;
}

void runBench(const BenchArgs& a) {
  // A bad mode fails before the models load.
  const bool categoryCheck = nets::categoryCheckEnabled(a.categoryCheck, 0, a.pointClassifier == "on");
  const bool headingCheck = nets::headingCheckEnabled(a.headingCheck, 0);
  requireOutputFolder(a.out, "--out");
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  nets::DetectorModel detector = nets::DetectorModel::load(a.detector, device);
  // The end-to-end runs, which the table reports, do not refine: auto is off for them.
  applyDetectorMirror(detector, a.detectorMirror, 0);
  nets::PoseNetwork pose = nets::loadPoseModel(a.pose, device);
  nets::FieldModel field = nets::loadFieldModel(a.field, device);
  std::vector<std::string> prefixes = framesToBenchmark(a.frames);

  std::vector<double> det, peaks, classifier, posePerObject, check, heading, endToEnd, refine, code, mesh;
  int width = 0, height = 0, objects = 0;
  nets::PipelineOptions plain;
  plain.poseSubsets = a.poseSubsets;
  plain.pointCategory.classifier = nets::pointClassifierFor(a.pointClassifier, a.classifier);
  plain.categoryCheck.enabled = categoryCheck;
  if (plain.categoryCheck.enabled) plain.categoryCheck.shapes = nets::categoryShapeSet(field);
  plain.headingCheck.enabled = headingCheck;
  plain.headingCheck.localEnabled = nets::mugHeadingEnabled(a.mugHeading, 0);
  if (plain.headingCheck.enabled || plain.headingCheck.localEnabled) plain.headingCheck.weights = nets::plainFieldWeights(field);
  nets::PipelineOptions full;
  full.refineIterations = a.refine;
  full.poseSubsets = a.poseSubsets;
  full.inferCode = true;
  full.meshes = true;
  // Minutes on the full demo set: a line on stderr keeps the wait from looking like a hang.
  nets::TrainingProgressBar bar("bench frames", static_cast<int>(prefixes.size()), std::cerr);
  int framesDone = 0;
  for (const std::string& prefix : prefixes) {
    bar.update(framesDone++);
    RgbdFrame frame = readNocsFrame(prefix, FrameReadOptions{false});
    width = frame.depthMm.cols;
    height = frame.depthMm.rows;
    nets::runPipeline(detector, pose, field, frame, plain);  // warm-up
    for (int r = 0; r < a.repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      nets::PipelineResult res = nets::runPipeline(detector, pose, field, frame, plain);
      endToEnd.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      det.push_back(res.timing.detectorMs);
      peaks.push_back(res.timing.peaksMs);
      classifier.push_back(res.timing.classifierMs);
      check.push_back(res.timing.categoryMs);
      heading.push_back(res.timing.headingMs);
      if (r == 0) objects += res.timing.objects;
      if (res.timing.objects > 0) posePerObject.push_back(res.timing.poseMs / res.timing.objects);
    }
    if (a.endToEndOnly) continue;
    nets::PipelineResult res = nets::runPipeline(detector, pose, field, frame, full);
    if (res.timing.objects > 0) {
      refine.push_back(res.timing.refineMs / res.timing.objects);
      code.push_back(res.timing.codeMs / res.timing.objects);
      mesh.push_back(res.timing.meshMs / res.timing.objects);
    }
  }
  bar.finish();
  const double e2e = median(endToEnd);
  nlohmann::json j = {{"fps_end_to_end", e2e > 0 ? 1000.0 / e2e : 0.0},
                      {"stages_ms",
                       {{"detector", median(det)},
                        {"peaks", median(peaks)},
                        {"point_classifier", median(classifier)},
                        {"pose_per_object", median(posePerObject)},
                        {"category_check", median(check)},
                        {"heading_check", median(heading)},
                        {"code_inference_per_object", median(code)},
                        {"mesh_extraction_per_object", median(mesh)},
                        {"refinement_per_object", median(refine)},
                        {"end_to_end", e2e}}},
                      {"refine_iterations", a.refine},
                      {"point_classifier", plain.pointCategory.classifier != nullptr},
                      {"category_check", plain.categoryCheck.enabled},
                      {"heading_check", plain.headingCheck.enabled},
                      {"mug_heading", plain.headingCheck.localEnabled},
                      {"threads", torch::get_num_threads()},
                      {"pose_subsets", a.poseSubsets},
                      {"detector_mirror", a.detectorMirror == "on"},
                      {"device", a.device},
                      {"resolution", {width, height}},
                      {"detector_input", {detector.config.inputWidth, detector.config.inputHeight}},
                      {"frames", prefixes.size()},
                      {"repeats", a.repeats},
                      {"objects_per_frame", static_cast<double>(objects) / prefixes.size()}};
  std::cout << "end to end (detector + peaks + pose): " << duration(e2e) << " = " << rounded(j["fps_end_to_end"].get<double>())
            << " FPS at " << width << "x" << height << ", " << torch::get_num_threads() << " thread(s)\n"
            << "  detector " << duration(median(det)) << ", peaks " << duration(median(peaks));
  if (plain.pointCategory.classifier) std::cout << ", point classifier " << duration(median(classifier)) << "/frame";
  std::cout << ", pose " << duration(median(posePerObject)) << "/object (" << a.poseSubsets << " point subset"
            << (a.poseSubsets == 1 ? "" : "s") << ")";
  if (plain.categoryCheck.enabled) std::cout << ", category check " << duration(median(check)) << "/frame";
  if (plain.headingCheck.enabled || plain.headingCheck.localEnabled)
    std::cout << ", heading check " << duration(median(heading)) << "/frame";
  std::cout << "\n";
  if (!a.endToEndOnly)
    std::cout << "  optional: refinement (" << a.refine << " it.) " << duration(median(refine)) << "/object, code inference "
              << duration(median(code)) << "/object, mesh extraction " << duration(median(mesh)) << "/object\n";
  if (!a.out.empty()) {
    writeBytesAtomically(a.out, j.dump(2) + "\n");
    std::cout << "written " << a.out << "\n";
  }
}

void registerBench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "time the pipeline per stage (median ms) and end to end (FPS)");
  cmd->add_option("--frames-dir", args->frames, "folder of NOCS-layout frames (or of folders of them)")->capture_default_str();
  addRenamedOption(cmd, "--frames", "--frames-dir");
  cmd->add_option("--out", args->out, "BENCH.json");
  cmd->add_option("--repeats", args->repeats, "runs per frame for the end-to-end timing")->capture_default_str();
  cmd->add_option("--refine", args->refine, "IR iterations timed as the refinement stage")->capture_default_str();
  addPoseSubsetsOption(cmd, args->poseSubsets);
  addDetectorMirrorOption(cmd, args->detectorMirror);
  addMugHeadingOption(cmd, args->mugHeading);
  cmd->add_flag("--end-to-end-only", args->endToEndOnly,
               "time only the end-to-end runs (no refinement, code inference or meshes)");
  cmd->add_option("--category-check", args->categoryCheck,
                  "auto, on or off: the category check in the end-to-end runs (auto: off, as they do not refine)")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  cmd->add_option("--heading-check", args->headingCheck,
                  "auto, on or off: the heading check in the end-to-end runs (auto: off, as they do not refine)")
      ->capture_default_str();
  cmd->add_option("--point-classifier", args->pointClassifier, "on or off: the point classifier in every run")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  addClassifierOption(cmd, args->classifier);
  addDetectorOption(cmd, args->detector);
  addPoseOption(cmd, args->pose);
  addFieldOption(cmd, args->field);
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->callback([args] { runBench(*args); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerBench)
}  // namespace dtf::cli

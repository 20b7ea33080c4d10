// `dtf bench [--frames-dir DIR] [--out BENCH.json] [--repeats N] [--refine N] [--threads N] [the pipeline's options,
// app/options/pipeline_flags.h]`: how fast the pipeline is, per stage, on a folder of NOCS-layout frames (default the shipped demo). Every frame
// runs `repeats` times as `dtf detect` runs it (detector, peaks, pose regression: the end-to-end
// FPS), then once with the optional stages (IR refinement, code inference, mesh extraction) to
// time them per object. Medians over all runs. BENCH.json:
//   {"fps_end_to_end":, "stages_ms": {"detector", "peaks", "point_classifier" (per frame), "pose_per_object",
//    "code_inference_per_object",
//    "category_check", "heading_check" (per frame, 0 unless --category-check / --heading-check on),
//    "mesh_extraction_per_object", "refinement_per_object", "end_to_end" (PipelineTiming::totalMs)}, "threads":, "resolution": [w, h], ...}
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/pipeline_commands.h"
#include "app/cli/shared_options.h"
#include "app/options/capture_flags.h"
#include "app/options/pipeline_flags.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/median.h"
#include "core/common/number_format.h"
#include "core/io/nocs_frame_reader.h"
#include "core/training/progress_bar.h"
#include "nets/detector/model.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/estimator.h"
#include "nets/pipeline/settings.h"
#include "nets/pose/model_io.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct BenchArgs {
  std::string frames = shippedAssetPath("demo"), out, device = "cpu";
  int repeats = 5, threads = 0;
  // Its refineIterations are those of the refinement stage's pass; the end-to-end runs, which
  // the table reports, do not refine, and their auto switches resolve as without refinement.
  nets::PipelineSettings pipeline = [] {
    nets::PipelineSettings s;
    s.refineIterations = 2;
    return s;
  }();
  bool endToEndOnly = false;  // skip the optional stages' pass (it takes minutes)
  CaptureSpec camera;         // --intrinsics, --depth-scale for every frame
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
  requireOutputFolder(a.out, "--out");
  const FrameReadOptions readOptions = captureReadOptions(a.camera, FrameAnnotations::Auto);
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  const nets::ResolvedPipelineSettings endToEndSettings = a.pipeline.resolve(0);
  nets::DetectorModel detector = nets::DetectorModel::load(a.pipeline.detector, device);
  nets::configureDetector(endToEndSettings, detector);
  nets::PoseNetwork pose = nets::loadPoseModel(a.pipeline.pose, device);
  nets::FieldModel field = nets::loadFieldModel(a.pipeline.field, device);
  std::vector<std::string> prefixes = framesToBenchmark(a.frames);

  std::vector<double> det, peaks, classifier, posePerObject, check, heading, endToEnd, refine, code, mesh;
  int width = 0, height = 0, objects = 0;
  const nets::PipelineOptions plain =
      nets::pipelineOptions(endToEndSettings, field, nets::loadPointClassifierFor(endToEndSettings));
  // The optional stages' pass times refinement, code inference and meshes alone: no point
  // classifier, no checks.
  nets::PipelineSettings optionalStages = a.pipeline;
  optionalStages.pointClassifier = false;
  optionalStages.categoryCheck = optionalStages.headingCheck = optionalStages.mugHeading = nets::Switch::Off;
  nets::PipelineOptions full = nets::pipelineOptions(optionalStages.resolve(a.pipeline.refineIterations), field, nullptr);
  full.inferCode = true;
  full.meshes = true;
  // Minutes on the full demo set: a line on stderr keeps the wait from looking like a hang.
  TrainingProgressBar bar("bench frames", static_cast<int>(prefixes.size()), std::cerr);
  int framesDone = 0;
  for (const std::string& prefix : prefixes) {
    bar.update(framesDone++);
    RgbdFrame frame = readNocsFrame(prefix, readOptions);
    width = frame.depthMm.cols;
    height = frame.depthMm.rows;
    nets::runPipeline(detector, pose, field, frame, plain);  // warm-up
    for (int r = 0; r < a.repeats; ++r) {
      nets::PipelineResult res = nets::runPipeline(detector, pose, field, frame, plain);
      endToEnd.push_back(res.timing.totalMs());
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
                      {"refine_iterations", a.pipeline.refineIterations},
                      {"point_classifier", plain.pointCategory.classifier != nullptr},
                      {"category_check", plain.categoryCheck.enabled},
                      {"heading_check", plain.headingCheck.enabled},
                      {"mug_heading", plain.headingCheck.localEnabled},
                      {"threads", torch::get_num_threads()},
                      {"pose_subsets", a.pipeline.poseSubsets},
                      {"detector_mirror", detector.mirrorAverage},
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
  std::cout << ", pose " << duration(median(posePerObject)) << "/object (" << a.pipeline.poseSubsets << " point subset"
            << (a.pipeline.poseSubsets == 1 ? "" : "s") << ")";
  if (plain.categoryCheck.enabled) std::cout << ", category check " << duration(median(check)) << "/frame";
  if (plain.headingCheck.enabled || plain.headingCheck.localEnabled)
    std::cout << ", heading check " << duration(median(heading)) << "/frame";
  std::cout << "\n";
  if (!a.endToEndOnly)
    std::cout << "  optional: refinement (" << a.pipeline.refineIterations << " it.) " << duration(median(refine)) << "/object, code inference "
              << duration(median(code)) << "/object, mesh extraction " << duration(median(mesh)) << "/object\n";
  if (!a.out.empty()) {
    writeBytesAtomically(a.out, j.dump(2) + "\n");
    std::cout << "written " << a.out << "\n";
  }
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, SettingsProbe probe) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "time the pipeline per stage (median ms) and end to end (FPS)");
  cmd->add_option("--frames-dir", args->frames, "folder of NOCS-layout frames (or of folders of them)")->capture_default_str();
  addRenamedOption(cmd, "--frames", "--frames-dir");
  cmd->add_option("--out", args->out, "BENCH.json");
  cmd->add_option("--repeats", args->repeats, "runs per frame for the end-to-end timing")->capture_default_str();
  options::addModelFolderFlags(cmd, args->pipeline);
  options::addPipelineFlags(cmd, args->pipeline);
  cmd->get_option("--refine")->description(
      "IR iterations timed as the refinement stage (the end-to-end runs do not refine: there, auto switches are off)");
  cmd->add_flag("--end-to-end-only", args->endToEndOnly,
               "time only the end-to-end runs (no refinement, code inference or meshes)");
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  options::addCameraFlags(cmd, args->camera);
  cmd->callback([args, probe] {
    if (probe) probe(args->pipeline);
    else runBench(*args);
  });
  return cmd;
}

namespace {
void registerBench(CLI::App& app) { addBenchCommand(app); }
}  // namespace
DTF_REGISTER_COMMAND(registerBench)
}  // namespace dtf::cli

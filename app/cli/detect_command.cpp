// `dtf detect --frame PREFIX | --color FILE --depth FILE [--intrinsics fx,fy,cx,cy] [--depth-scale S]
//  --out RESULT.json [--detector DIR] [--overlay PNG] [--device] [--threads]`:
// runs the RGB-D detector on one frame (PREFIX_color.png or .jpg and PREFIX_depth.png, camera from
// the nearest intrinsics.json; or two files and the camera on the command line; annotations
// beside it are read when there, never needed: core/io/capture_files.h) and writes
//   RESULT.json  {"frame": PREFIX, "model": DIR, "image_size": [w, h], "timing_ms": {...} (the whole
//                 run and its parts: see runDetect),
//                 "objects": [{"category": "mug", "score": 0.91, "center_px": [u, v],
//                              "code": [v_1 .. v_D], "mask": "RESULT_mask_0.png",
//                              "mask_pixels": N}, ...]}     (objects in descending score)
//   RESULT_mask_K.png  beside it, one per object: 8-bit, 255 on the object, 0 elsewhere, the
//                      frame's size (K is the object's index in "objects").
// With a pose model (--pose, default the shipped one; off with --no-pose) each object also gets "R",
// "t", "size" (the `dtf metrics` object format), a refined "code" and "pose_points"
// (nets/pipeline/pose_stage.h); --refine N runs IR, --meshes DIR writes a .glb per object at
// its pose, --boxes PNG draws predicted (red) and true (green) boxes.
// Every file is written atomically. Later stages (pose, size, mesh) plug in as DetectionStages
// (nets/pipeline/stage.h): see makeStages below.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/command.h"
#include "app/cli/pipeline_commands.h"
#include "app/cli/shared_options.h"
#include "app/options/capture_flags.h"
#include "app/options/pipeline_flags.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/number_format.h"
#include "core/io/capture_files.h"
#include "core/io/frame_warnings.h"
#include "core/io/image_file.h"
#include "core/io/nocs_frame_reader.h"
#include "nets/detector/model.h"
#include "nets/detector/overlay.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/pose_stage.h"
#include "nets/pipeline/settings.h"
#include "nets/pipeline/stage.h"
#include "nets/pose/model_io.h"
#include "nets/training/torch_runtime.h"

namespace dtf::cli {
namespace {

struct DetectArgs {
  CaptureSpec capture;  // --frame, or --color and --depth; --intrinsics, --depth-scale
  std::string frame, out, overlay, device = "cpu";
  int threads = 0;
  // The models and the pipeline's options. The pose stage is on when the pose model folder holds
  // a model.
  nets::PipelineSettings pipeline;
  std::string meshes, boxes;
  bool noPose = false;
};

void writePng(const std::filesystem::path& file, const cv::Mat& image) {
  if (file.extension() != ".png") throw InputError(file.string(), "must be a .png file name (the picture is a PNG)");
  writePngAtomically(file, image);
}

// Extension point: the stages that run after the detector, built from the command's options (the
// pose stage adds its own option and appends itself here).
// The pose stage with the models it owns.
class OwnedPoseStage : public nets::DetectionStage {
 public:
  OwnedPoseStage(const DetectArgs& a, torch::Device device)
      : pose_(nets::loadPoseModel(a.pipeline.pose, device)),
        field_(nets::loadFieldModel(a.pipeline.field, device)),
        stage_(pose_, field_, options(a, field_), a.meshes, a.boxes) {}
  std::string name() const override { return stage_.name(); }
  const nets::PipelineTiming& lastTiming() const { return stage_.lastTiming(); }
  void run(const RgbdFrame& frame, const std::vector<nets::Detection>& detections, nlohmann::json& objects,
           const std::string& resultPath) override {
    stage_.run(frame, detections, objects, resultPath);
  }

 private:
  static nets::PipelineOptions options(const DetectArgs& a, nets::FieldModel& field) {
    const nets::ResolvedPipelineSettings resolved = a.pipeline.resolve(a.pipeline.refineIterations);
    return nets::pipelineOptions(resolved, field, nets::loadPointClassifierFor(resolved));
  }
  nets::PoseNetwork pose_;
  nets::FieldModel field_;
  nets::PoseStage stage_;
};

std::vector<std::unique_ptr<OwnedPoseStage>> makeStages(const DetectArgs& a) {
  std::vector<std::unique_ptr<OwnedPoseStage>> stages;
  const bool havePose = std::filesystem::exists(std::filesystem::path(a.pipeline.pose) / "pose_manifest.json");
  if (a.noPose) {
    if (a.pipeline.refineIterations > 0 || !a.meshes.empty() || !a.boxes.empty())
      throw InputError("--no-pose", "--refine, --meshes and --boxes need the pose stage (drop --no-pose)");
    return stages;
  }
  if (!havePose) {
    if (a.pipeline.refineIterations > 0 || !a.meshes.empty() || !a.boxes.empty())
      throw InputError(a.pipeline.pose, "--refine, --meshes and --boxes need a trained pose model (pose_manifest.json) here");
    std::cout << "note: no pose model in " << a.pipeline.pose << ": detections only\n";
    return stages;
  }
  stages.push_back(std::make_unique<OwnedPoseStage>(a, nets::parseDevice(a.device)));
  return stages;
}

// What the overlay draws: the objects as the pipeline gives them (the point classifier's category
// and score where it ran), without those it dropped (no depth under the mask, or a distractor).
std::vector<nets::Detection> finalDetections(const std::vector<nets::Detection>& dets, const nlohmann::json& objects) {
  std::vector<nets::Detection> out;
  for (size_t k = 0; k < dets.size() && k < objects.size(); ++k) {
    if (objects[k].contains("dropped")) continue;
    nets::Detection d = dets[k];
    if (const auto c = categoryFromName(objects[k]["category"].get<std::string>())) d.category = *c;
    d.score = objects[k]["score"].get<float>();
    out.push_back(std::move(d));
  }
  return out;
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The printed timing names every part of the run, so that they add up to the whole: loading the
// models, reading the frame, the detector, the pose stage (its own parts from PipelineTiming),
// writing the results.
void runDetect(DetectArgs a) {
  const auto start = std::chrono::steady_clock::now();
  nets::configureTorchThreads(a.threads);
  a.capture.frame = a.frame;
  a.frame = capturePrefix(a.capture);
  const FrameReadOptions readOptions = captureReadOptions(a.capture, FrameAnnotations::Auto);
  for (const std::string& png : {a.overlay, a.boxes})
    if (!png.empty() && std::filesystem::path(png).extension() != ".png")
      throw InputError(png, "must be a .png file name (the picture is a PNG)");
  requireOutputFolder(a.out, "--out");
  requireOutputFolder(a.overlay, "--overlay");
  requireOutputFolder(a.boxes, "--boxes");
  torch::Device device = nets::parseDevice(a.device);
  auto t0 = std::chrono::steady_clock::now();
  nets::DetectorModel model = nets::DetectorModel::load(a.pipeline.detector, device);
  nets::configureDetector(a.pipeline.resolve(a.pipeline.refineIterations), model);
  // The later stages' models load before the frame is read, so a bad pose model fails first too.
  auto stages = makeStages(a);
  const double loadMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  RgbdFrame frame = readNocsFrame(a.frame, readOptions);
  for (const std::string& w : frameWarnings(frame)) std::cerr << "warning: " << w << "\n";
  requireDepthReadings(frame);
  const double readMs = msSince(t0);
  nets::DetectionTiming timing;
  t0 = std::chrono::steady_clock::now();
  auto dets = model.detect(frame, &timing);
  const double detectorMs = msSince(t0);

  const std::filesystem::path out(a.out);
  const std::string stem = (out.parent_path() / out.stem()).string();
  t0 = std::chrono::steady_clock::now();
  nlohmann::json objects = nlohmann::json::array();
  for (size_t k = 0; k < dets.size(); ++k) {
    const std::filesystem::path maskFile = stem + "_mask_" + std::to_string(k) + ".png";
    writePng(maskFile, dets[k].mask);
    objects.push_back({{"category", categoryName(dets[k].category)},
                       {"score", dets[k].score},
                       {"center_px", {dets[k].centerPx.x, dets[k].centerPx.y}},
                       {"code", dets[k].code},
                       {"mask", maskFile.filename().string()},
                       {"mask_pixels", cv::countNonZero(dets[k].mask)}});
  }
  double writeMs = msSince(t0);  // the masks, the overlay and RESULT.json
  t0 = std::chrono::steady_clock::now();
  for (auto& stage : stages) stage->run(frame, dets, objects, a.out);
  const double stagesMs = msSince(t0);
  // An object the pose stage had to leave out is said here too, not only in RESULT.json.
  for (size_t k = 0; k < objects.size(); ++k)
    if (objects[k].contains("dropped"))
      std::cerr << "note: " << a.frame << " object " << k << " (" << objects[k]["category"].get<std::string>()
                << "): no pose, " << objects[k]["dropped"].get<std::string>() << "\n";
  nlohmann::json timingJson = {{"load_models", loadMs}, {"read_frame", readMs},         {"detector", detectorMs},
                                {"network", timing.networkMs}, {"decode", timing.decodeMs}, {"pose_stage", stagesMs}};
  std::string poseParts;
  if (!stages.empty()) {
    const nets::PipelineTiming& p = stages.front()->lastTiming();
    const std::pair<const char*, double> parts[] = {{"point classifier", p.classifierMs}, {"category check", p.categoryMs},
                                                    {"heading check", p.headingMs},       {"pose", p.poseMs},
                                                    {"refinement", p.refineMs},           {"code", p.codeMs},
                                                    {"meshes", p.meshMs}};
    for (const auto& [name, ms] : parts) {
      if (ms <= 0) continue;
      std::string key = name;
      std::replace(key.begin(), key.end(), ' ', '_');
      timingJson["pose_stage_parts"][key] = ms;
      poseParts += (poseParts.empty() ? "" : ", ") + std::string(name) + " " + duration(ms);
    }
  }
  t0 = std::chrono::steady_clock::now();
  if (!a.overlay.empty()) writePng(a.overlay, nets::drawDetections(frame.colorBgr, finalDetections(dets, objects)));
  writeMs += msSince(t0);
  // Up to the result file's own write, which cannot hold its own time.
  timingJson["write"] = writeMs;
  timingJson["total"] = msSince(start);
  t0 = std::chrono::steady_clock::now();
  nlohmann::json result = {{"frame", a.frame},
                           {"model", a.pipeline.detector},
                           {"image_size", {frame.colorBgr.cols, frame.colorBgr.rows}},
                           {"timing_ms", timingJson},
                           {"objects", objects}};
  writeBytesAtomically(out, result.dump(2) + "\n");
  writeMs += msSince(t0);
  std::cout << dets.size() << " object(s) in " << a.frame << "; written " << a.out << "\n"
            << duration(msSince(start)) << " in all: loading models " << duration(loadMs) << ", reading the frame "
            << duration(readMs) << ", detector " << duration(detectorMs);
  if (!stages.empty())
    std::cout << ", pose stage " << duration(stagesMs) << (poseParts.empty() ? "" : " (" + poseParts + ")");
  std::cout << ", writing " << duration(writeMs) << "\n";
}

}  // namespace

CLI::App* addDetectCommand(CLI::App& app, SettingsProbe probe) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect",
      "detect objects in one frame: category, score, centre pixel, code and mask per object. Writes RESULT.json "
      "and, beside it, RESULT_mask_K.png (8-bit, 255 = object K of \"objects\", the frame's size)");
  cmd->add_option("--frame", args->frame,
                  "frame prefix DIR/NNNN (NNNN_color.png or .jpg, NNNN_depth.png), or one of its files; or give "
                  "--color and --depth");
  options::addCaptureFlags(cmd, args->capture);
  cmd->add_option("--out", args->out, "RESULT.json (masks are written beside it)")->required();
  options::addModelFolderFlags(cmd, args->pipeline);
  cmd->get_option("--pose")->description(
      "pose model folder (adds R, t, size per object when it exists; default: the shipped one)");
  addRenamedOption(cmd, "--model", "--detector");
  cmd->add_option("--overlay", args->overlay, "also write a PNG with the objects' masks, peaks, categories and scores as the pipeline gives them (objects it dropped left out)");
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  options::addPipelineFlags(cmd, args->pipeline);
  cmd->add_option("--meshes", args->meshes, "write each object's mesh at its pose as DIR/RESULT_object_K.glb");
  cmd->add_option("--boxes", args->boxes, "write a PNG with predicted (red) and true (green, from PREFIX_gt.json) boxes");
  cmd->add_flag("--no-pose", args->noPose, "detections only, even when a pose model exists");
  cmd->callback([args, probe] {
    if (probe) probe(args->pipeline);
    else runDetect(*args);
  });
  return cmd;
}

namespace {
void registerDetect(CLI::App& app) { addDetectCommand(app); }
}  // namespace
DTF_REGISTER_COMMAND(registerDetect)
}  // namespace dtf::cli

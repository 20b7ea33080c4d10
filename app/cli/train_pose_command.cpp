// `dtf train pose --data DIR --config FILE --out DIR [--field DIR] [--split train] [--device cpu]
// [--threads N] [--resume]`: trains the pose regression on the objects of DIR/scenes/<split>
// (ground-truth masks) plus, with the viewpoint-sampling strategy, partial clouds of the split's
// instances rendered from a hemisphere of viewpoints (render's offscreen renderer, EGL/OSMesa).
// The field (g, v, and the frozen template network for the shape-invariant loss) comes from --field.
#include <iostream>
#include <map>
#include <memory>

#include "app/cli/command.h"
#include "app/cli/local_ranks.h"
#include "app/cli/shared_options.h"
#include "app/cli/training_interruption.h"
#include "core/common/error.h"
#include "core/common/number_format.h"
#include "core/io/intrinsics_file.h"
#include "core/io/nocs_frame_reader.h"
#include "core/samples/pose_samples.h"
#include "core/samples/scene_sample_index.h"
#include "core/training/interrupt.h"
#include "nets/field/model_io.h"
#include "nets/pose/field_link.h"
#include "nets/pose/trainer.h"
#include "nets/training/torch_runtime.h"
#include "render/gl_context.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_renderer.h"

namespace dtf::cli {
namespace {

struct TrainPoseArgs {
  std::string data, config, out, field, split = "train", device = "cpu", sceneSamples = "auto";
  int threads = 0;
  int steps = 0;  // > 0 replaces the config's training.steps (the ablation runs shorter)
  int stopAfter = 0;
  bool resume = false;
  options::DistributedFlags dist;
};

// Depth of one canonical mesh through the offscreen renderer; the GPU copy of each mesh is kept
// (every instance is rendered from many viewpoints).
class ViewRenderer {
 public:
  ViewRenderer() : context_(render::createOffscreenContext()) {}
  cv::Mat operator()(const TriangleMesh& mesh, const Eigen::Matrix4d& modelToCamera, const CameraIntrinsics& camera) {
    context_->makeCurrent();
    if (!renderer_ || renderer_->width() != camera.width || renderer_->height() != camera.height)
      renderer_ = std::make_unique<render::OffscreenRenderer>(camera.width, camera.height);
    renderer_->setCamera(camera);
    auto& gpu = meshes_[&mesh];
    if (!gpu) gpu = std::make_unique<render::GpuMesh>(mesh);
    renderer_->clear();
    renderer_->drawMesh(*gpu, modelToCamera.cast<float>());
    return renderer_->readDepthMetres();
  }

 private:
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::map<const TriangleMesh*, std::unique_ptr<render::GpuMesh>> meshes_;
};

void runTrainPose(const TrainPoseArgs& a, const CLI::App& command) {
  if (runLocalRanks(a.dist)) return;
  nets::configureTorchThreads(a.threads);
  torch::Device device = nets::parseDevice(a.device);
  const auto group = joinTrainingGroup(a.dist, device);
  nets::PoseTrainerInputs in;
  in.config = nets::readPoseConfig(a.config);
  if (a.steps > 0) in.config.training.steps = a.steps;
  in.config.training.stopAfterStep = a.stopAfter;

  std::unique_ptr<nets::FieldModel> field;
  std::unique_ptr<nets::PoseFieldLink> link;
  if (!a.field.empty()) {
    field = std::make_unique<nets::FieldModel>(nets::loadFieldModel(a.field, device));
    link = std::make_unique<nets::PoseFieldLink>(nets::makePoseFieldLink(*field, static_cast<int>(in.config.training.shapeInvariantPoints), 48, device));
    in.field = link.get();
  } else if (in.config.strategies.useCodes || in.config.strategies.shapeInvariant) {
    std::cout << "note: no --field given: training without codes and without the shape-invariant loss\n";
  }

  std::vector<ViewInstance> instances;
  const bool haveScenes = std::filesystem::is_directory(std::filesystem::path(a.data) / "scenes" / a.split);
  std::unique_ptr<SceneSampleIndex> sceneIndex;
  if (haveScenes) {
    SceneSampleStats stats;
    const int minPoints = static_cast<int>(in.config.training.minPoints);
    const bool stream = a.sceneSamples == "stream" ||
                        (a.sceneSamples == "auto" &&
                         listNocsFrames(std::filesystem::path(a.data) / "scenes" / a.split).size() > kInMemorySceneFramesLimit);
    if (stream) {
      sceneIndex = std::make_unique<SceneSampleIndex>(SceneSampleIndex::build(a.data, a.split, minPoints, 2048, &stats));
      in.sceneIndex = sceneIndex.get();
      instances = loadViewInstances(a.data, a.split, *sceneIndex);
    } else {
      in.sceneSamples = loadSceneSamples(a.data, a.split, minPoints, 2048, &stats);
      instances = loadViewInstances(a.data, a.split, in.sceneSamples);
    }
    std::cout << "scenes: " << stats.frames << " frames, " << (sceneIndex ? sceneIndex->size() : in.sceneSamples.size())
              << " objects (" << stats.skippedFewPoints << " with fewer than " << minPoints << " points skipped)"
              << (sceneIndex ? ", streamed from disk" : "") << "\n";
  } else {
    // No scenes of this split: the viewpoint-sampled clouds of its instances are the training set.
    if (!in.config.strategies.viewpointSampling || in.config.training.viewsPerInstance <= 0)
      throw InputError((std::filesystem::path(a.data) / "scenes" / a.split).string(),
                       "no scenes to train on, and viewpoint sampling is off in the config");
    instances = loadViewInstancesFromIndex(a.data, a.split);
    std::cout << "no scenes in " << a.data << ": training on viewpoint-sampled clouds of " << instances.size()
              << " instances\n";
  }
  in.modelPoints = sampleModelPoints(instances, static_cast<int>(in.config.training.modelPoints), 11);
  if (in.config.strategies.viewpointSampling && in.config.training.viewsPerInstance > 0) {
    ViewRenderer renderer;
    // The scenes' own camera, so the rendered clouds have their density and perspective.
    const std::filesystem::path k = findIntrinsicsFile(std::filesystem::path(a.data) / "scenes" / a.split);
    CameraIntrinsics camera = k.empty() ? CameraIntrinsics::camera25() : readIntrinsicsFile(k);
    in.viewSamples = sampleViewpoints(
        instances, static_cast<int>(in.config.training.viewsPerInstance),
        [&](const TriangleMesh& m, const Eigen::Matrix4d& T, const CameraIntrinsics& c) { return renderer(m, T, c); },
        camera, static_cast<int>(in.config.training.minPoints), in.config.training.seed);
    std::cout << "viewpoint sampling: " << in.viewSamples.size() << " partial clouds of " << instances.size()
              << " instances\n";
  }
  in.meanSizes = sceneIndex ? meanCategorySizes(*sceneIndex) : meanCategorySizes(haveScenes ? in.sceneSamples : in.viewSamples);
  in.provenance = {{"data", a.data}, {"split", a.split}, {"field", a.field}, {"device", a.device}, {"config_file", a.config}};
  nets::PoseTrainingResult r;
  {
    TrainingInterruptScope interrupts;
    in.group = group;
    r = nets::trainPoseNetwork(in, a.out, device, a.resume, std::cerr);
  }
  const std::string at = "step " + std::to_string(r.steps) + " of " + std::to_string(in.config.training.steps);
  const std::string checkpoint = (std::filesystem::path(a.out) / "checkpoint").string();
  if (r.interrupted) exitInterruptedTraining(command, at, checkpoint);
  if (r.stopped) {  // --stop-after: a checkpoint, no model yet
    printResumeHint(command, at + " (--stop-after)", checkpoint, {"stop-after"});
    return;
  }
  std::cout << "trained " << r.steps << " steps in " << duration(1000 * r.seconds) << " (loss " << rounded(r.firstLoss)
            << " -> " << rounded(r.lastLoss) << "); model in " << a.out << "\n";
}

void registerTrainPose(CLI::App& app) {
  CLI::App* train = subcommandGroup(app, "train", "train a network");
  auto args = std::make_shared<TrainPoseArgs>();
  CLI::App* cmd = train->add_subcommand("pose", "train the pose regression (PointNet++ with the field's codes)");
  cmd->add_option("--data", args->data, "data set folder (DIR/scenes/<split>, DIR/instances/<split>)")->required();
  cmd->add_option("--config", args->config, "pose config JSON (assets/pose/pose.json)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "model folder (checkpoint, manifest, weights, log, curve)")->required();
  cmd->add_option("--field", args->field, "trained field model folder (codes g, v and the template network; default: none)");
  cmd->add_option("--split", args->split, "split to train on")->capture_default_str();
  addDeviceOption(cmd, args->device);
  addThreadsOption(cmd, args->threads);
  cmd->add_option("--steps", args->steps, "training steps instead of the config's (0 = the config's)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--stop-after", args->stopAfter, "stop after step N with a checkpoint (continue later with --resume)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--scene-samples", args->sceneSamples,
                  "how the scenes' object clouds are held: memory, stream (an index of the objects; each batch's "
                  "clouds read from their frames when drawn, memory flat in the number of frames), auto (stream "
                  "above " + std::to_string(kInMemorySceneFramesLimit) + " frames)")
      ->check(CLI::IsMember({"auto", "memory", "stream"}))
      ->capture_default_str();
  cmd->add_flag("--resume", args->resume, "continue from OUT's checkpoint");
  options::addDistributedOptions(cmd, args->dist);
  cmd->callback([args, cmd] { runTrainPose(*args, *cmd); });
}

}  // namespace
DTF_REGISTER_COMMAND(registerTrainPose)
}  // namespace dtf::cli

#include "core/data/scene_synthesizer.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/common/error.h"
#include "core/data/camera_effects.h"
#include "core/data/random.h"
#include "core/data/scene_appearance_randomizer.h"
#include "core/data/scene_catalog.h"
#include "core/data/scene_clutter.h"
#include "core/data/scene_room.h"
#include "core/data/scanned_models.h"
#include "core/data/scene_ground_truth.h"
#include "core/data/sensor_randomization.h"
#include "core/io/intrinsics_file.h"
#include "core/io/nocs_frame_writer.h"

namespace dtf {
namespace fs = std::filesystem;
namespace {

// The stream that decides which category slots of a scene take a scanned instance.
constexpr std::uint64_t kScanStreamTag = 0x5CA45;
// The streams of the clutter placement and of the room around the table.
constexpr std::uint64_t kClutterStreamTag = 0xC1077E5, kRoomStreamTag = 0x4007;

std::uint64_t splitTag(const std::string& split) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : split) h = (h ^ c) * 1099511628211ull;
  return h;
}

struct FrameJob {
  int index = 0;
  std::uint64_t seed = 0;
  SceneLayout layout;
  SceneView view;
  SceneFrameImages images;
};

// Turns a rendered frame into files (runs on a worker thread).
void writeFrame(const FrameJob& job, const SceneCatalog& catalog, const SceneSynthOptions& options) {
  const SceneGroundTruth gt = sceneGroundTruth(catalog, job.layout, job.view, job.images);
  // The camera part randomises the real sensor's parameters (and adds flying pixels and the
  // losses on glossy and transparent objects) and then the camera's effects on the colour, each
  // from a stream of its own.
  constexpr std::uint64_t kSensorVariationTag = 0xC5E5, kCameraEffectsTag = 0xCAFE;
  RealSensorOptions realOptions;
  if (options.randomization.camera) {
    Rng sensorRng(hashSeeds(job.seed, kSensorVariationTag));
    realOptions = sampleRealSensorOptions(job.layout, sensorRng);
  }
  SensorImages sensor = options.style == SensorStyle::Clean
                            ? applyCleanSensor(job.images)
                            : applyRealSensor(job.images, job.view.intrinsics, hashSeeds(job.seed, 0x5E5), realOptions);
  if (options.randomization.camera) {
    const std::uint64_t cameraSeed = hashSeeds(job.seed, kCameraEffectsTag);
    Rng cameraRng(cameraSeed);
    sensor.colorBgr = applyCameraEffects(sensor.colorBgr, sampleCameraEffects(cameraRng), hashSeeds(cameraSeed, 1));
  }
  RgbdFrame frame;
  frame.colorBgr = sensor.colorBgr;
  frame.depthMm = sensor.depthMm;
  frame.mask = job.images.instanceId;
  frame.coord = job.images.coord;
  frame.meta = gt.meta;
  frame.gt = gt.objects;
  char name[32];
  std::snprintf(name, sizeof(name), "%04d", job.index);
  writeNocsFrame((options.sceneDir / name).string(), frame, DepthEncoding::Uint16Mm);
}

}  // namespace

std::uint64_t sceneSeed(std::uint64_t seed, const std::string& split, int scene) {
  return hashSeeds(seed, splitTag(split), static_cast<std::uint64_t>(scene));
}
std::uint64_t viewSeed(std::uint64_t scene, int view) { return hashSeeds(scene, 0x71E3, static_cast<std::uint64_t>(view)); }

SceneSynthStats synthesizeScenes(const std::vector<ShapeInstance>& instances, const SceneSynthOptions& options,
                                 const SceneFrameRendererFactory& makeRenderer,
                                 const std::function<void(int, int)>& progress) {
  if (!makeRenderer) throw std::invalid_argument("synthesizeScenes: no renderer factory");
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(options.sceneDir, ec);
  if (!fs::is_directory(options.sceneDir)) throw InputError(options.sceneDir.string(), "cannot create the scene folder");
  writeIntrinsicsFile(options.sceneDir / "intrinsics.json", options.camera.intrinsics);

  const SceneCatalog catalog = [&] {
    SceneCatalog c =
        makeSceneCatalog(instances, options.distractorPool, hashSeeds(options.seed, splitTag(options.split), 0xCA7A),
                         options.randomization.clutter ? kClutterPoolSize : 0);
    if (!options.scansDir.empty()) addScannedModels(c, loadScannedModels(options.scansDir, options.split));
    return c;
  }();
  SceneLayoutOptions layoutOptions = options.layout;
  layoutOptions.scanShare = options.scansDir.empty() ? 0.0 : options.scanShare;
  const std::unique_ptr<SceneFrameRenderer> renderer = makeRenderer(catalog, options.camera.intrinsics);
  if (!renderer) throw std::invalid_argument("synthesizeScenes: the renderer factory returned no renderer");

  const int total = options.scenes * std::max(1, options.views);
  int workers = options.workerThreads;
  if (workers <= 0) workers = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);

  // A bounded queue from the calling thread (rendering) to the workers (noise, encoding, writing).
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<FrameJob> queue;
  std::exception_ptr failure;
  bool finished = false;
  int written = 0;
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (;;) {
        FrameJob job;
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return !queue.empty() || finished; });
          if (queue.empty()) return;
          job = std::move(queue.front());
          queue.pop_front();
          changed.notify_all();
        }
        try {
          writeFrame(job, catalog, options);
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mutex);
        ++written;
        changed.notify_all();
      }
    });

  SceneSynthStats stats;
  auto reportProgress = [&](bool all) {
    std::unique_lock<std::mutex> lock(mutex);
    if (all) changed.wait(lock, [&] { return written == stats.frames; });
    const int done = written;
    lock.unlock();
    if (progress) progress(done, total);
  };
  try {
    for (int scene = 0; scene < options.scenes; ++scene) {
      const std::uint64_t sSeed = sceneSeed(options.seed, options.split, scene);
      Rng layoutRng(sSeed), scanRng(hashSeeds(sSeed, kScanStreamTag));
      SceneLayout layout = sampleSceneLayout(catalog, layoutOptions, layoutRng, &scanRng);
      // The randomisation parts (options.randomization) change the layout here, each from its own
      // stream seeded by sSeed, so that with every part off the layout is the plain generator's.
      if (options.randomization.clutter) {  // first: the other parts see the extra distractors
        Rng clutterRng(hashSeeds(sSeed, kClutterStreamTag));
        addSceneClutter(catalog, SceneClutterOptions(), layout, clutterRng);
      }
      if (options.randomization.appearance) randomizeAppearance(layout, catalog, sSeed);
      const double radius = layoutRadiusM(catalog, layout);
      if (options.randomization.room) {  // after clutter: the room stands beyond the cameras' reach
        Rng roomRng(hashSeeds(sSeed, kRoomStreamTag));
        sampleSceneRoom(layout, cameraReachM(radius, options.camera), roomRng);
      }
      const auto renderStart = std::chrono::steady_clock::now();
      renderer->setLayout(layout);
      stats.renderSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - renderStart).count();
      for (int view = 0; view < std::max(1, options.views); ++view) {
        FrameJob job;
        job.index = scene * std::max(1, options.views) + view;
        job.seed = viewSeed(sSeed, view);
        Rng viewRng(job.seed);
        job.view = sampleSceneView(radius, options.camera, viewRng);
        job.layout = layout;
        const auto t0 = std::chrono::steady_clock::now();
        job.images = renderer->render(job.view);
        stats.renderSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        {
          std::unique_lock<std::mutex> lock(mutex);
          changed.wait(lock, [&] { return queue.size() < static_cast<size_t>(2 * workers) || failure; });
          if (failure) break;
          queue.push_back(std::move(job));
          changed.notify_all();
        }
        ++stats.frames;
        reportProgress(false);
      }
      if (failure) break;
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure) failure = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    changed.notify_all();
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  reportProgress(true);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace dtf

// Scene synthesis with a stand-in renderer (no GL): the factory and the renderer are used on the
// calling thread only, every scene's layout is set before its views are rendered, frame NNNN holds
// the images and the ground truth of the NNNN-th rendered view (whatever the worker count), and
// a renderer's failure reaches the caller. tests/render/scene_synthesizer_test.cpp runs it with
// the OpenGL renderer.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <thread>

#include "core/data/scene_ground_truth.h"
#include "core/data/scene_synthesizer.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf {
namespace {
namespace fs = std::filesystem;

constexpr int kBlock = 40;  // each object covers a kBlock x kBlock square of the image

const std::vector<ShapeInstance>& instances() {
  static const std::vector<ShapeInstance> v = [] {
    std::vector<ShapeInstance> out;
    ShapeMeshOptions coarse;
    coarse.resolution = 32;  // the stand-in renderer never looks at the meshes
    for (Category c : {Category::Mug, Category::Bowl}) {
      out.push_back(generateShape(c, 500 + categoryId(c), coarse));
      out.back().name = categoryName(c) + "_0500";
    }
    return out;
  }();
  return v;
}

// What the stand-in saw, for the checks after the call.
struct RenderLog {
  std::thread::id caller = std::this_thread::get_id();
  int factoryCalls = 0, setLayoutCalls = 0;
  bool offThread = false, renderBeforeLayout = false;
  CameraIntrinsics intrinsics;
  std::vector<std::string> catalogInstances;
  std::vector<int> rendersPerLayout;
  // Per rendered view, in order: the objects' ids and the pose each one's gt.json entry must hold.
  std::vector<std::vector<std::pair<int, ObjectPose>>> expected;
  int failAtRender = -1;  // throw on this render call (0-based); -1: never
};

// Paints object with id i as the square [0, kBlock) x [(i - 1) kBlock, i kBlock), at 0.8 m.
class StandInRenderer : public SceneFrameRenderer {
 public:
  StandInRenderer(const SceneCatalog& catalog, const CameraIntrinsics& intrinsics, RenderLog& log)
      : catalog_(catalog), intrinsics_(intrinsics), log_(log) {}

  void setLayout(const SceneLayout& layout) override {
    note();
    layout_ = layout;
    hasLayout_ = true;
    ++log_.setLayoutCalls;
    log_.rendersPerLayout.push_back(0);
  }

  SceneFrameImages render(const SceneView& view) override {
    note();
    if (!hasLayout_) log_.renderBeforeLayout = true;
    if (static_cast<int>(log_.expected.size()) == log_.failAtRender) throw std::runtime_error("stand-in render failed");
    ++log_.rendersPerLayout.back();
    SceneFrameImages f;
    const cv::Size size(intrinsics_.width, intrinsics_.height);
    f.colorBgr = cv::Mat(size, CV_8UC3, cv::Scalar(90, 120, 150));
    f.depthM = cv::Mat(size, CV_32F, cv::Scalar(0.8));
    f.instanceId = cv::Mat(size, CV_8U, cv::Scalar(255));
    f.coord = cv::Mat(size, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
    std::vector<std::pair<int, ObjectPose>> poses;
    for (const SceneObject& o : layout_.objects) {
      const cv::Rect square((o.instanceId - 1) * kBlock, 0, kBlock, kBlock);
      f.instanceId(square).setTo(o.instanceId);
      if (o.distractor) continue;
      f.coord(square).setTo(cv::Scalar::all(0.0));
      poses.emplace_back(o.instanceId, objectPoseInCamera(catalog_, o, view));
    }
    log_.expected.push_back(std::move(poses));
    return f;
  }

 private:
  void note() {
    if (std::this_thread::get_id() != log_.caller) log_.offThread = true;
  }

  const SceneCatalog& catalog_;
  CameraIntrinsics intrinsics_;
  RenderLog& log_;
  SceneLayout layout_;
  bool hasLayout_ = false;
};

SceneFrameRendererFactory standIns(RenderLog& log) {
  return [&log](const SceneCatalog& catalog, const CameraIntrinsics& intrinsics) -> std::unique_ptr<SceneFrameRenderer> {
    if (std::this_thread::get_id() != log.caller) log.offThread = true;
    ++log.factoryCalls;
    log.intrinsics = intrinsics;
    for (const SceneModel& m : catalog.instances) log.catalogInstances.push_back(m.name);
    return std::make_unique<StandInRenderer>(catalog, intrinsics, log);
  };
}

SceneSynthOptions smallOptions(const std::string& name) {
  SceneSynthOptions o;
  o.sceneDir = fs::path(DTF_BINARY_DIR) / "test-output" / name;
  fs::remove_all(o.sceneDir);
  o.scenes = 3;
  o.views = 2;
  o.seed = 3;
  o.distractorPool = 2;
  o.workerThreads = 3;  // frames are written out of order; their names must not be
  o.layout.maxObjects = 4;
  o.camera.intrinsics = CameraIntrinsics::real275();
  return o;
}

TEST(SceneSynthesizerStandIn, RendersOnTheCallingThreadAndWritesEachViewAsItsFrame) {
  RenderLog log;
  const SceneSynthOptions o = smallOptions("synth-stand-in");
  const SceneSynthStats stats = synthesizeScenes(instances(), o, standIns(log));

  EXPECT_EQ(log.factoryCalls, 1);
  EXPECT_FALSE(log.offThread);
  EXPECT_FALSE(log.renderBeforeLayout);
  EXPECT_EQ(log.intrinsics.fx, CameraIntrinsics::real275().fx);
  EXPECT_EQ(log.catalogInstances, (std::vector<std::string>{"mug_0500", "bowl_0500"}));
  EXPECT_EQ(log.setLayoutCalls, 3);
  EXPECT_EQ(log.rendersPerLayout, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(stats.frames, 6);

  const auto prefixes = listNocsFrames(o.sceneDir);
  ASSERT_EQ(prefixes.size(), 6u);
  ASSERT_EQ(log.expected.size(), 6u);
  int posesChecked = 0;
  for (size_t i = 0; i < prefixes.size(); ++i) {
    const RgbdFrame f = readNocsFrame(prefixes[i]);
    EXPECT_EQ(f.intrinsicsSource.kind, IntrinsicsSource::Kind::File);
    EXPECT_EQ(f.intrinsics.fx, CameraIntrinsics::real275().fx);
    EXPECT_EQ(f.depthMm.at<std::uint16_t>(kBlock + 1, 0), 800) << prefixes[i];
    ASSERT_TRUE(f.gt.has_value());
    ASSERT_EQ(f.gt->size(), log.expected[i].size()) << prefixes[i];
    for (size_t k = 0; k < f.gt->size(); ++k) {
      const GtObject& g = (*f.gt)[k];
      const auto& [id, pose] = log.expected[i][k];
      EXPECT_EQ(g.instanceId, id);
      EXPECT_EQ(f.mask.at<std::uint8_t>(0, (id - 1) * kBlock), id) << prefixes[i];
      EXPECT_LT((g.pose.t - pose.t).norm(), 1e-9) << prefixes[i] << " id " << id;
      EXPECT_LT((g.pose.R - pose.R).norm(), 1e-9) << prefixes[i] << " id " << id;
      ++posesChecked;
    }
  }
  EXPECT_GE(posesChecked, 6);  // at least one category object a view (minObjects = 1)
}

TEST(SceneSynthesizerStandIn, ARendererFailureReachesTheCaller) {
  RenderLog log;
  log.failAtRender = 3;
  const SceneSynthOptions o = smallOptions("synth-stand-in-failure");
  EXPECT_THROW(synthesizeScenes(instances(), o, standIns(log)), std::runtime_error);
  EXPECT_EQ(log.expected.size(), 3u);  // nothing rendered after the failure
}

TEST(SceneSynthesizerStandIn, NeedsARenderer) {
  const SceneSynthOptions o = smallOptions("synth-stand-in-none");
  EXPECT_THROW(synthesizeScenes(instances(), o, SceneFrameRendererFactory{}), std::invalid_argument);
  const SceneFrameRendererFactory nothing = [](const SceneCatalog&, const CameraIntrinsics&) {
    return std::unique_ptr<SceneFrameRenderer>();
  };
  EXPECT_THROW(synthesizeScenes(instances(), o, nothing), std::invalid_argument);
}

}  // namespace
}  // namespace dtf

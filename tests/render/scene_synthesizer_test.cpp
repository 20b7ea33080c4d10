// The scene writer end to end with the OpenGL renderer: frames in the NOCS layout that the io
// reader accepts, the same bytes for the same seed, and an empty layout that still gives a valid
// frame.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/data/scene_synthesizer.h"
#include "core/io/nocs_frame_reader.h"
#include "gl_test_context.h"
#include "render/scene_renderer.h"
#include "scene_test_instances.h"

namespace dtf::render {
namespace {
namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(DTF_BINARY_DIR) / "test-output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(SceneSynthesizer, WritesFramesTheReaderAccepts) {
  DTF_REQUIRE_GL();
  for (SensorStyle style : {SensorStyle::Clean, SensorStyle::Real}) {
    SceneSynthOptions o;
    o.sceneDir = freshDir(std::string("synth-read-") + sensorStyleName(style));
    o.scenes = 2;
    o.views = 2;
    o.seed = 5;
    o.style = style;
    const SceneSynthStats stats = synthesizeScenes(test::sceneTestInstances(), o, openGlSceneRenderers());
    EXPECT_EQ(stats.frames, 4);
    const auto prefixes = listNocsFrames(o.sceneDir);
    ASSERT_EQ(prefixes.size(), 4u);
    for (const auto& p : prefixes) {
      const RgbdFrame f = readNocsFrame(p);
      EXPECT_EQ(f.intrinsicsSource.kind, IntrinsicsSource::Kind::File);
      EXPECT_EQ(f.colorBgr.cols, 640);
      ASSERT_TRUE(f.gt.has_value());
      EXPECT_FALSE(f.meta.empty());
      // Some pixels have depth, and the table (background in the mask) is seen.
      EXPECT_GT(cv::countNonZero(f.depthMm), 640 * 480 / 4);
      EXPECT_GT(cv::countNonZero(f.mask == 255), 640 * 480 / 4);
    }
  }
}

TEST(SceneSynthesizer, SameSeedGivesIdenticalBytes) {
  DTF_REQUIRE_GL();
  std::vector<fs::path> dirs;
  for (int run = 0; run < 2; ++run) {
    SceneSynthOptions o;
    o.sceneDir = freshDir("synth-same-" + std::to_string(run));
    o.scenes = 2;
    o.seed = 11;
    o.style = SensorStyle::Real;
    o.workerThreads = run + 1;  // the thread count must not matter
    synthesizeScenes(test::sceneTestInstances(), o, openGlSceneRenderers());
    dirs.push_back(o.sceneDir);
  }
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dirs[0])) {
    const fs::path other = dirs[1] / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(fileBytes(entry.path()), fileBytes(other)) << entry.path().filename();
    ++files;
  }
  EXPECT_EQ(files, 1 + 2 * 6);  // intrinsics.json + 6 files per frame
}

TEST(SceneSynthesizer, EmptyLayoutGivesAValidFrame) {
  DTF_REQUIRE_GL();
  SceneSynthOptions o;
  o.sceneDir = freshDir("synth-empty");
  o.scenes = 1;
  o.layout.minObjects = o.layout.maxObjects = 0;
  o.layout.minDistractors = o.layout.maxDistractors = 0;
  synthesizeScenes(test::sceneTestInstances(), o, openGlSceneRenderers());
  const RgbdFrame f = readNocsFrame((o.sceneDir / "0000").string());
  EXPECT_TRUE(f.meta.empty());
  ASSERT_TRUE(f.gt.has_value());
  EXPECT_TRUE(f.gt->empty());
  EXPECT_EQ(cv::countNonZero(f.mask != 255), 0);
  EXPECT_GT(cv::countNonZero(f.depthMm), 640 * 480 / 4);
}

}  // namespace
}  // namespace dtf::render

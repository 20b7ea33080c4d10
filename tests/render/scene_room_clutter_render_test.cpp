// Rooms and clutter rendered and written: the extra distractors are in the mask with their own
// ids and in meta.txt with class 0, never in gt.json, with ids beyond the plain layout's; room
// surfaces are background (255) with depth; the same seed writes the same bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <set>

#include "core/data/scene_synthesizer.h"
#include "core/io/nocs_frame_reader.h"
#include "gl_test_context.h"
#include "render/scene_renderer.h"
#include "scene_test_instances.h"

namespace dtf::render {
namespace {
namespace fs = std::filesystem;

fs::path synthesize(const std::string& name, bool room, bool clutter, int scenes) {
  SceneSynthOptions o;
  o.sceneDir = fs::path(DTF_BINARY_DIR) / "test-output" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(o.sceneDir);
  o.scenes = scenes;
  o.seed = 13;
  o.randomization.room = room;
  o.randomization.clutter = clutter;
  synthesizeScenes(test::sceneTestInstances(), o, openGlSceneRenderers());
  return o.sceneDir;
}

std::string fileBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(SceneRoomClutterRender, ClutterIsInTheMaskAndMetaButNotInTheGroundTruth) {
  DTF_REQUIRE_GL();
  const fs::path plainDir = synthesize("clutter-plain", false, false, 4);
  const fs::path dir = synthesize("clutter-on", true, true, 4);
  const auto plain = listNocsFrames(plainDir), frames = listNocsFrames(dir);
  ASSERT_EQ(frames.size(), 4u);
  int clutterSeen = 0, beyondPlain = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    const RgbdFrame f = readNocsFrame(frames[k]), p = readNocsFrame(plain[k]);
    ASSERT_TRUE(f.gt.has_value());
    // The extra distractors follow the layout's own objects, with ids beyond the plain count.
    ASSERT_GT(f.meta.size(), p.meta.size());
    std::set<int> gtIds;
    for (const auto& g : *f.gt) gtIds.insert(g.instanceId);
    for (size_t i = 0; i < f.meta.size(); ++i) {
      const MetaEntry& m = f.meta[i];
      EXPECT_EQ(m.instanceId, static_cast<int>(i) + 1);
      if (m.category != Category::Distractor) continue;
      EXPECT_EQ(gtIds.count(m.instanceId), 0u) << frames[k];
      const cv::Mat pixels = f.mask == m.instanceId;
      const int n = cv::countNonZero(pixels);
      if (n == 0) continue;
      ++clutterSeen;
      if (i >= p.meta.size()) ++beyondPlain;
    }
    // Room surfaces are background with depth: nearly every background pixel has depth.
    const cv::Mat background = f.mask == 255, noDepth = f.depthMm == 0;
    cv::Mat holes;
    cv::bitwise_and(background, noDepth, holes);
    EXPECT_LT(cv::countNonZero(holes), 640 * 480 / 3) << frames[k];
  }
  EXPECT_GE(beyondPlain, 4);
  EXPECT_GE(clutterSeen, beyondPlain);
  fs::remove_all(plainDir);
  fs::remove_all(dir);
}

TEST(SceneRoomClutterRender, SameSeedGivesIdenticalBytes) {
  DTF_REQUIRE_GL();
  const fs::path a = synthesize("room-bytes-a", true, true, 2), b = synthesize("room-bytes-b", true, true, 2);
  for (const auto& prefix : listNocsFrames(a)) {
    const std::string name = fs::path(prefix).filename().string();
    for (const char* suffix : {"_color.png", "_depth.png", "_mask.png", "_meta.txt", "_gt.json"})
      EXPECT_EQ(fileBytes(prefix + suffix), fileBytes(b / (name + suffix))) << name << suffix;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace dtf::render

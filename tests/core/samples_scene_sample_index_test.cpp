// The scene sample index stands for loadSceneSamples: the same objects in the same order, and
// load() gives the same points (the same random subset), poses, sizes and symmetry, in any order,
// across generator snapshots; mean sizes and view instances from it equal those from the samples.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.h"
#include "core/samples/pose_samples.h"
#include "core/samples/scene_sample_index.h"
#include "io_test_util.h"

using namespace dtf;
namespace fs = std::filesystem;

namespace {

const fs::path kDemo = fs::path(DTF_SOURCE_DIR) / "assets/demo";

// DIR/scenes/train: the demo frames, with frame 0000's bottle (instance 6) turned into a distractor
// (meta class 0, no ground truth) so that the classifier's distractor samples take part too.
fs::path makeDataSet() {
  const fs::path dir = test::freshTestDir();
  const fs::path scenes = dir / "scenes/train";
  fs::create_directories(scenes);
  for (const auto& e : fs::directory_iterator(kDemo / "clean")) fs::copy_file(e.path(), scenes / e.path().filename());
  fs::create_directories(dir / "instances");
  fs::copy(kDemo / "instances/test", dir / "instances/train");
  std::string meta = test::readAllBytes(scenes / "0000_meta.txt");
  const size_t at = meta.find("6 1 bottle_8000");
  EXPECT_NE(at, std::string::npos);
  meta.replace(at, 15, "6 0 bottle_8000");
  test::writeAllBytes(scenes / "0000_meta.txt", meta);
  nlohmann::json gt = nlohmann::json::parse(test::readAllBytes(scenes / "0000_gt.json"));
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& o : gt["objects"])
    if (o["instance_id"] != 6) kept.push_back(o);
  gt["objects"] = kept;
  test::writeAllBytes(scenes / "0000_gt.json", gt.dump(1));
  return dir;
}

void expectSameSample(const PoseTrainingSample& a, const PoseTrainingSample& b, size_t i) {
  EXPECT_EQ(a.category, b.category) << i;
  EXPECT_EQ(a.instance, b.instance) << i;
  EXPECT_EQ(a.symmetric, b.symmetric) << i;
  EXPECT_EQ(a.pose.R, b.pose.R) << i;
  EXPECT_EQ(a.pose.t, b.pose.t) << i;
  EXPECT_EQ(a.pose.size, b.pose.size) << i;
  ASSERT_EQ(a.points.size(), b.points.size()) << i;
  for (size_t k = 0; k < a.points.size(); ++k) ASSERT_EQ(a.points[k], b.points[k]) << i << " point " << k;
}

}  // namespace

TEST(SceneSampleIndex, LoadsExactlyTheSamplesLoadSceneSamplesHolds) {
  const fs::path dir = makeDataSet();
  for (const bool distractors : {false, true})
    for (const int maxPoints : {64, 1000000}) {  // a random subset of every object, and none
      SCOPED_TRACE(std::string(distractors ? "with" : "without") + " distractors, maxPoints " + std::to_string(maxPoints));
      SceneSampleStats sa, sb;
      const auto samples = loadSceneSamples(dir, "train", 20, maxPoints, &sa, distractors);
      const auto index = SceneSampleIndex::build(dir, "train", 20, maxPoints, &sb, distractors, 3);
      EXPECT_EQ(sa.frames, sb.frames);
      EXPECT_EQ(sa.objects, sb.objects);
      EXPECT_EQ(sa.skippedFewPoints, sb.skippedFewPoints);
      ASSERT_EQ(index.size(), samples.size());
      ASSERT_GT(samples.size(), 10u);
      int distractorSamples = 0;
      for (size_t i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(index.category(i), samples[i].category) << i;
        EXPECT_EQ(index.instance(i), samples[i].instance) << i;
        EXPECT_EQ(index.size(i), samples[i].pose.size) << i;
        EXPECT_GE(index.pointCount(i), static_cast<int>(samples[i].points.size())) << i;
        distractorSamples += samples[i].category == Category::Distractor ? 1 : 0;
      }
      EXPECT_EQ(distractorSamples > 0, distractors);
      // Backwards, with repeats: every sample's subset is replayed from its own snapshot.
      std::vector<size_t> order;
      for (size_t i = samples.size(); i-- > 0;) order.push_back(i);
      order.push_back(1);
      order.push_back(samples.size() - 1);
      const auto loaded = index.load(order);
      ASSERT_EQ(loaded.size(), order.size());
      for (size_t k = 0; k < order.size(); ++k) expectSameSample(loaded[k], samples[order[k]], order[k]);
      EXPECT_EQ(meanCategorySizes(index), meanCategorySizes(samples));
      if (distractors) continue;  // the pose trainer's view instances: objects with a mesh
      const auto va = loadViewInstances(dir, "train", samples);
      const auto vb = loadViewInstances(dir, "train", index);
      ASSERT_EQ(va.size(), vb.size());
      for (size_t k = 0; k < va.size(); ++k) {
        EXPECT_EQ(va[k].name, vb[k].name);
        EXPECT_EQ(va[k].size, vb[k].size);
        EXPECT_EQ(va[k].canonicalMesh.vertices.size(), vb[k].canonicalMesh.vertices.size());
      }
    }
  fs::remove_all(dir);
}

TEST(SceneSampleIndex, AFrameChangedSinceIndexingIsAnErrorNamingIt) {
  const fs::path dir = makeDataSet();
  const auto index = SceneSampleIndex::build(dir, "train", 20, 64);
  size_t inFrame1 = index.size();
  for (size_t i = 0; i < index.size() && inFrame1 == index.size(); ++i)
    if (index.framePrefix(i).find("0001") != std::string::npos) inFrame1 = i;
  ASSERT_LT(inFrame1, index.size());
  // Holes in every other row of frame 0001's depth: the same objects with fewer points.
  const fs::path depthFile = dir / "scenes/train/0001_depth.png";
  cv::Mat depth = cv::imread(depthFile.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(depth.empty());
  for (int y = 0; y < depth.rows; y += 2) depth.row(y).setTo(0);
  ASSERT_TRUE(cv::imwrite(depthFile.string(), depth));
  EXPECT_INPUT_ERROR(index.load({inFrame1}), "0001_mask.png", "when indexed");
  fs::remove(dir / "scenes/train/0001_color.png");
  EXPECT_INPUT_ERROR(index.load({inFrame1}), "0001_color.png");
  fs::remove_all(dir);
}

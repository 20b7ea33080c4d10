// The detector's frames streamed from disk are the frames loaded into memory, and a training run on
// either gives the same losses and weights (same seed: same batches, same colour jitter); a frame
// that cannot be read is an error naming its file when its batch is drawn.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "core/data/random.h"
#include "core/io/meta_file.h"
#include "core/io/nocs_frame_reader.h"
#include "nets/detector/frame_source.h"
#include "nets/detector/losses.h"
#include "nets/detector/trainer.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"

using namespace dtf;
using namespace dtf::nets;

namespace {

const std::filesystem::path kDemoScenes = std::filesystem::path(DTF_SOURCE_DIR) / "assets/demo/clean";

// A code for every model of the demo frames, so that the code targets take part too.
FieldCodeTable demoCodes(int codeSize) {
  FieldCodeTable t;
  t.codeSize = codeSize;
  int k = 0;
  for (const std::string& prefix : listNocsFrames(kDemoScenes))
    for (const MetaEntry& e : readMetaFile(prefix + "_meta.txt")) {
      std::vector<float> v(codeSize);
      for (int i = 0; i < codeSize; ++i) v[i] = 0.1f * ((k + i) % 7) - 0.3f;
      ++k;
      t.codes.emplace(e.model, std::move(v));
    }
  return t;
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(cv::Mat(a != b).reshape(1)) == 0;
}

void expectSameFrame(const DetectorFrame& a, const DetectorFrame& b) {
  EXPECT_EQ(a.prefix, b.prefix);
  EXPECT_EQ(a.fullSize, b.fullSize);
  EXPECT_TRUE(sameMat(a.colorBgr, b.colorBgr));
  EXPECT_TRUE(sameMat(a.depthMm, b.depthMm));
  EXPECT_TRUE(sameMat(a.foreground, b.foreground));
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].categoryIndex, b.instances[i].categoryIndex);
    EXPECT_EQ(a.instances[i].center, b.instances[i].center);
    EXPECT_EQ(a.instances[i].code, b.instances[i].code);
  }
}

DetectorConfig streamTestConfig() {
  DetectorConfig c = toy::tinyDetectorConfig();
  c.steps = 8;
  c.batchSize = 3;
  c.colorJitter = 0.2;  // the jitter draws from the step's generator after the frames are picked
  c.seed = 4;
  return c;
}

}  // namespace

TEST(DetectorFrameSource, StreamedFramesAreTheLoadedOnes) {
  const DetectorConfig c = streamTestConfig();
  const FieldCodeTable codes = demoCodes(c.codeSize);
  const auto loaded = loadDetectorFrames(kDemoScenes, c, &codes);
  StreamedFrameSource streamed(kDemoScenes, c, &codes);
  ASSERT_EQ(streamed.size(), loaded.size());
  ASSERT_GE(loaded.size(), 3u);
  const std::vector<size_t> first = {2, 0, 2}, second = {1, 3, 0};
  auto check = [&](const std::vector<size_t>& indices, const std::vector<std::shared_ptr<const DetectorFrame>>& got) {
    ASSERT_EQ(got.size(), indices.size());
    for (size_t k = 0; k < indices.size(); ++k) expectSameFrame(*got[k], loaded[indices[k]]);
  };
  check(first, streamed.frames(first));  // read at once
  streamed.prefetch(second);
  check(second, streamed.frames(second));  // the prefetched batch
  streamed.prefetch(first);
  check(second, streamed.frames(second));  // another batch than the prefetched one
  InMemoryFrameSource inMemory(loaded);
  check(first, inMemory.frames(first));
  StreamedFrameSource firstTwo(kDemoScenes, c, &codes, 2);
  EXPECT_EQ(firstTwo.size(), 2u);
}

TEST(DetectorFrameSource, StreamedTrainingGivesTheInMemoryLossesAndWeights) {
  configureTorchThreads(1);
  const DetectorConfig c = streamTestConfig();
  const FieldCodeTable codes = demoCodes(c.codeSize);
  const auto loaded = loadDetectorFrames(kDemoScenes, c, &codes);
  torch::manual_seed(3);
  DetectorNet a(c);
  torch::manual_seed(3);
  DetectorNet b(c);
  const DetectorTrainingReport ra = trainDetector(a, loaded, c, DetectorTrainingOptions{});
  StreamedFrameSource streamed(kDemoScenes, c, &codes);
  const DetectorTrainingReport rb = trainDetector(b, streamed, c, DetectorTrainingOptions{});
  ASSERT_EQ(ra.log.size(), rb.log.size());
  ASSERT_EQ(ra.log.size(), static_cast<size_t>(c.steps));
  for (size_t i = 0; i < ra.log.size(); ++i) {
    EXPECT_EQ(ra.log[i].total, rb.log[i].total) << "row " << i;
    EXPECT_EQ(ra.log[i].heatmap, rb.log[i].heatmap) << "row " << i;
    EXPECT_EQ(ra.log[i].code, rb.log[i].code) << "row " << i;
    EXPECT_EQ(ra.log[i].seg, rb.log[i].seg) << "row " << i;
  }
  EXPECT_GT(ra.log.back().code, 0);  // the codes are supervised
  auto pa = a->named_parameters();
  auto pb = b->named_parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& p : pa) EXPECT_TRUE(torch::equal(p.value(), pb[p.key()])) << p.key();
}

TEST(DetectorFrameSource, AnUnreadableFrameIsAnErrorNamingItsFileWhenDrawn) {
  const DetectorConfig c = streamTestConfig();
  const auto dir = std::filesystem::temp_directory_path() / "dtf_detector_frame_source_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(kDemoScenes))
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename());
  std::ofstream(dir / "0001_color.png", std::ios::trunc) << "not a png";
  StreamedFrameSource streamed(dir, c, nullptr);  // listing reads no image
  EXPECT_EQ(streamed.frames({0}).size(), 1u);
  auto expectNamed = [](const std::function<void()>& f) {
    try {
      f();
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("0001_color.png"), std::string::npos) << e.what();
    }
  };
  expectNamed([&] { streamed.frames({0, 1}); });
  streamed.prefetch({1});
  expectNamed([&] { streamed.frames({1}); });  // the background read's error reaches the caller
  EXPECT_EQ(streamed.frames({2}).size(), 1u);   // and the source still works
  std::filesystem::remove_all(dir);
}

TEST(DetectorFrameSource, AutoStreamsWhenThePreparedFramesExceedTheLimit) {
  DetectorConfig c;
  c.inputWidth = 320;
  c.inputHeight = 240;
  EXPECT_EQ(preparedFrameBytes(c), 320u * 240u * 6u);
  const size_t fit = kInMemoryFrameBytesLimit / preparedFrameBytes(c);
  EXPECT_FALSE(streamFrames(FrameHolding::Auto, fit, c));
  EXPECT_TRUE(streamFrames(FrameHolding::Auto, fit + 1, c));
  EXPECT_TRUE(streamFrames(FrameHolding::Auto, 275000, c));  // CAMERA25's training set
  EXPECT_TRUE(streamFrames(FrameHolding::Stream, 1, c));
  EXPECT_FALSE(streamFrames(FrameHolding::Memory, 275000, c));
  EXPECT_EQ(parseFrameHolding("stream"), FrameHolding::Stream);
  EXPECT_THROW(parseFrameHolding("disk"), std::invalid_argument);
}

// The batches are drawn as they always were: step s seeds mt19937(seed * 7919 + s) and picks its
// frames with its draws; frame i of the batch jitters colour with a generator of its own,
// mt19937(hashSeeds(seed, s, i)), so that its draws do not depend on which data-parallel rank
// prepares it. Reading the next batch ahead must not take draws of its own from the generator.
TEST(DetectorFrameSource, TheFirstStepTrainsOnTheStepSeedsDraw) {
  configureTorchThreads(1);
  DetectorConfig c = streamTestConfig();
  c.steps = 2;
  const FieldCodeTable codes = demoCodes(c.codeSize);
  const auto loaded = loadDetectorFrames(kDemoScenes, c, &codes);
  torch::manual_seed(3);
  DetectorNet expectedNet(c);
  expectedNet->train();
  std::mt19937 rng(static_cast<uint32_t>(c.seed) * 7919u);
  std::uniform_int_distribution<size_t> pick(0, loaded.size() - 1);
  std::vector<const DetectorFrame*> batchFrames;
  for (int b = 0; b < c.batchSize; ++b) batchFrames.push_back(&loaded[pick(rng)]);
  std::vector<std::mt19937> frameRngs;
  for (int b = 0; b < c.batchSize; ++b)
    frameRngs.emplace_back(static_cast<uint32_t>(hashSeeds(static_cast<uint64_t>(c.seed), 0, static_cast<uint64_t>(b))));
  const DetectorBatch batch = makeDetectorBatch(batchFrames, c, frameRngs, torch::kCPU);
  const DetectorLosses expected = detectorLosses(expectedNet->forward(batch.color, batch.depth), batch.heatmap,
                                                 batch.codes, batch.codeWeight, batch.segmentation, c);
  torch::manual_seed(3);
  DetectorNet net(c);
  StreamedFrameSource streamed(kDemoScenes, c, &codes);
  const DetectorTrainingReport report = trainDetector(net, streamed, c, DetectorTrainingOptions{});
  ASSERT_EQ(report.log.size(), 2u);
  EXPECT_EQ(report.log[0].total, expected.total.item<double>());
  EXPECT_EQ(report.log[0].seg, expected.seg.item<double>());
}

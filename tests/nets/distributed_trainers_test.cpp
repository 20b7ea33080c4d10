// The trainers' batches split over data-parallel ranks: a rank's shard of a step's batch is made of
// the same rows (tensor-equal) the single process makes for those samples, for the field sampler
// (draws made for the whole batch, then the shard's instances gathered), the pose batch and the
// detector batch (per-sample generators, so a sample's random subsets and colour jitter do not
// depend on the other samples of the shard).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "nets/detector/dataset.h"
#include "nets/distributed/data_parallel.h"
#include "nets/field/batch_sampler.h"
#include "nets/pose/batch.h"
#include "nets/training/torch_runtime.h"
#include "field_test_shapes.h"

namespace dtf::nets {
namespace {

FieldBatch sampleAt(const FieldBatchSampler& sampler, int instances, int points, float surface,
                    std::optional<BatchShard> shard) {
  torch::manual_seed(42);  // the step's seed: every rank draws the same
  return sampler.sample(instances, points, surface, shard);
}

// generators[i] for sample i of a step: what the trainers seed from (seed, step, i).
std::vector<std::mt19937> generatorsOf(int64_t begin, int64_t end) {
  std::vector<std::mt19937> g;
  for (int64_t i = begin; i < end; ++i) g.emplace_back(static_cast<uint32_t>(1000 + i));
  return g;
}

PoseTrainingSample poseSample(int k) {
  PoseTrainingSample s;
  s.category = Category::Mug;
  s.instance = "mug_" + std::to_string(k % 2);
  std::mt19937 rng(static_cast<uint32_t>(k));
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  for (int i = 0; i < 40 + 7 * k; ++i) s.points.emplace_back(u(rng), u(rng), 0.5f + u(rng));
  s.pose.t = Eigen::Vector3d(0.01 * k, 0, 0.5);
  s.pose.size = Eigen::Vector3d(0.1, 0.12, 0.1);
  s.symmetric = k % 3 == 0;
  return s;
}

DetectorFrame detectorFrame(const DetectorConfig& c, int k) {
  DetectorFrame f;
  f.fullSize = cv::Size(c.inputWidth, c.inputHeight);
  f.colorBgr = cv::Mat(f.fullSize, CV_8UC3);
  cv::RNG pixels(static_cast<uint64_t>(5 + k));
  pixels.fill(f.colorBgr, cv::RNG::UNIFORM, cv::Scalar::all(20), cv::Scalar::all(235));
  f.depthMm = cv::Mat(f.fullSize, CV_16UC1, cv::Scalar(700 + 50 * k));
  f.foreground = cv::Mat::zeros(f.fullSize, CV_8UC1);
  return f;
}

}  // namespace

TEST(DistributedTrainers, ShardsOfTheFieldBatchAreTheSingleProcessRows) {
  configureTorchThreads(1);
  const std::vector<FieldShape> shapes = test::analyticShapes();
  FieldBatchSampler sampler(shapes, torch::kCPU);
  const int instances = 5, points = 40;
  const float surface = 0.25f;
  const FieldBatch whole = sampleAt(sampler, instances, points, surface, std::nullopt);
  const int64_t nVolume = whole.volumePerInstance, nSurface = points - nVolume;
  ASSERT_EQ(nVolume, 30);
  for (int world : {2, 3, 5}) {
    int64_t covered = 0;
    for (int rank = 0; rank < world; ++rank) {
      const BatchShard shard = shardOfBatch(instances, rank, world);
      const FieldBatch part = sampleAt(sampler, instances, points, surface, shard);
      const int64_t n = shard.size();
      covered += n;
      SCOPED_TRACE("rank " + std::to_string(rank) + " of " + std::to_string(world));
      ASSERT_EQ(part.points.size(0), n * points);
      EXPECT_TRUE(torch::equal(part.batchInstances, whole.batchInstances.slice(0, shard.begin, shard.end)));
      // Volume rows of the shard's instances, then their surface rows.
      auto rowsOf = [&](const torch::Tensor& t) {
        return torch::cat({t.slice(0, shard.begin * nVolume, shard.end * nVolume),
                           t.slice(0, instances * nVolume + shard.begin * nSurface,
                                   instances * nVolume + shard.end * nSurface)});
      };
      EXPECT_TRUE(torch::equal(part.points, rowsOf(whole.points)));
      EXPECT_TRUE(torch::equal(part.sdf, rowsOf(whole.sdf)));
      EXPECT_TRUE(torch::equal(part.instance, rowsOf(whole.instance)));
    }
    EXPECT_EQ(covered, instances);
  }
}

TEST(DistributedTrainers, FieldShardOutsideTheBatchIsRefused) {
  const std::vector<FieldShape> shapes = test::analyticShapes();
  FieldBatchSampler sampler(shapes, torch::kCPU);
  EXPECT_THROW(sampler.sample(4, 16, 0.2f, BatchShard{2, 5}), std::invalid_argument);
}

TEST(DistributedTrainers, ShardsOfThePoseBatchAreTheSingleProcessRows) {
  configureTorchThreads(1);
  std::vector<PoseTrainingSample> samples;
  for (int k = 0; k < 6; ++k) samples.push_back(poseSample(k));
  std::map<std::string, std::vector<Eigen::Vector3f>> modelPoints;
  for (const auto& s : samples) modelPoints[s.instance] = poseSample(10).points;
  std::vector<const PoseTrainingSample*> all;
  for (const auto& s : samples) all.push_back(&s);
  auto wholeGenerators = generatorsOf(0, 6);
  const PoseBatch whole = makePoseBatch(all, 32, modelPoints, 24, nullptr, wholeGenerators, torch::kCPU);
  for (int world : {2, 4}) {
    for (int rank = 0; rank < world; ++rank) {
      const BatchShard shard = shardOfBatch(6, rank, world);
      SCOPED_TRACE("rank " + std::to_string(rank) + " of " + std::to_string(world));
      std::vector<const PoseTrainingSample*> mine(all.begin() + shard.begin, all.begin() + shard.end);
      auto generators = generatorsOf(shard.begin, shard.end);
      const PoseBatch part = makePoseBatch(mine, 32, modelPoints, 24, nullptr, generators, torch::kCPU);
      for (auto [a, b] : {std::pair{&part.points, &whole.points}, {&part.modelPoints, &whole.modelPoints},
                          {&part.R, &whole.R}, {&part.t, &whole.t}, {&part.size, &whole.size},
                          {&part.category, &whole.category}, {&part.symmetric, &whole.symmetric}})
        EXPECT_TRUE(torch::equal(*a, b->slice(0, shard.begin, shard.end)));
    }
  }
  auto tooFew = generatorsOf(0, 2);
  EXPECT_THROW(makePoseBatch(all, 32, modelPoints, 24, nullptr, tooFew, torch::kCPU), std::invalid_argument);
}

TEST(DistributedTrainers, ShardsOfTheDetectorBatchAreTheSingleProcessRows) {
  DetectorConfig c;
  c.inputWidth = 64;
  c.inputHeight = 48;
  c.colorJitter = 0.15;  // draws per frame: the shard must not shift them
  c.contrastJitter = 0.2;
  std::vector<DetectorFrame> frames;
  for (int k = 0; k < 3; ++k) frames.push_back(detectorFrame(c, k));
  std::vector<const DetectorFrame*> all;
  for (const auto& f : frames) all.push_back(&f);
  auto wholeGenerators = generatorsOf(0, 3);
  const DetectorBatch whole = makeDetectorBatch(all, c, wholeGenerators, torch::kCPU);
  for (int rank = 0; rank < 2; ++rank) {
    const BatchShard shard = shardOfBatch(3, rank, 2);
    std::vector<const DetectorFrame*> mine(all.begin() + shard.begin, all.begin() + shard.end);
    auto generators = generatorsOf(shard.begin, shard.end);
    const DetectorBatch part = makeDetectorBatch(mine, c, generators, torch::kCPU);
    EXPECT_TRUE(torch::equal(part.color, whole.color.slice(0, shard.begin, shard.end))) << "rank " << rank;
    EXPECT_TRUE(torch::equal(part.depth, whole.depth.slice(0, shard.begin, shard.end))) << "rank " << rank;
  }
}

}  // namespace dtf::nets

// The scene samples of loadSceneSamples (core/samples/pose_samples.h) without their points: one
// streaming pass over a split's frames keeps, per object, where it is (frame, instance id), what it
// is (category, instance name, symmetry, metric size) and how many points it has, in about 75 bytes
// (the points take 24 kB an object at 2048 points: CAMERA25's objects would not fit in memory).
// load() reads a batch's frames again and gives exactly the samples loadSceneSamples holds at the
// same positions, points included: the random subset of an object with more than maxPoints points
// comes from the one generator loadSceneSamples runs through the whole split, restored from a
// snapshot taken every few hundred samples and advanced by the draws counted in the pass.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/samples/pose_sample.h"
#include "core/samples/pose_samples.h"
#include "core/samples/viewpoint_sampling.h"

namespace dtf {

class SceneSampleIndex {
 public:
  // The same objects, in the same order, as loadSceneSamples with these arguments (and the same
  // InputError for an unreadable frame or a split without frames). snapshotEvery: samples between
  // two snapshots of the generator (5 kB each); a load replays at most that many subsets.
  static SceneSampleIndex build(const std::filesystem::path& dataDir, const std::string& split, int minPoints,
                                int maxPoints, SceneSampleStats* stats = nullptr, bool withDistractors = false,
                                size_t snapshotEvery = kSnapshotEvery);

  size_t size() const { return records_.size(); }
  bool empty() const { return records_.empty(); }
  Category category(size_t i) const { return records_.at(i).category; }
  const std::string& instance(size_t i) const { return names_.at(records_.at(i).name); }
  bool symmetric(size_t i) const { return records_.at(i).symmetric; }
  Eigen::Vector3d size(size_t i) const;  // the true pose's metric box size
  int pointCount(size_t i) const { return records_.at(i).pointCount; }  // before keeping maxPoints
  const std::string& framePrefix(size_t i) const { return prefixes_.at(records_.at(i).frame); }

  // The samples at `indices`, in that order, points and pose read from their frames (each frame
  // once per call). Throws InputError naming the file when a frame cannot be read or no longer
  // holds the object the index recorded.
  std::vector<PoseTrainingSample> load(const std::vector<size_t>& indices) const;

  static constexpr size_t kSnapshotEvery = 256;

 private:
  struct Record {
    uint32_t frame = 0, name = 0;
    uint64_t drawsBefore = 0;  // generator draws taken before this sample's subset
    double size[3] = {0, 0, 0};
    int32_t pointCount = 0;
    uint8_t instanceId = 0;
    Category category = Category::Bottle;
    bool symmetric = false;
  };
  struct Snapshot {
    std::mt19937 generator;
    uint64_t draws = 0;
  };
  std::vector<std::string> prefixes_, names_;
  std::vector<Record> records_;
  std::vector<Snapshot> snapshots_;  // before samples 0, snapshotEvery_, 2 snapshotEvery_, ...
  size_t snapshotEvery_ = kSnapshotEvery;
  int maxPoints_ = 0;
};

// `auto` of the trainers' --scene-samples: a split of more frames than this is streamed (at about
// five objects a frame and 24 kB an object, 20,000 frames hold 2.4 GB of points).
inline constexpr size_t kInMemorySceneFramesLimit = 20000;

// meanCategorySizes and loadViewInstances (core/samples/pose_samples.h) from the index: the same
// results as from the samples it stands for.
Eigen::Matrix<double, 6, 3> meanCategorySizes(const SceneSampleIndex& index);
std::vector<ViewInstance> loadViewInstances(const std::filesystem::path& dataDir, const std::string& split,
                                            const SceneSampleIndex& index);

}  // namespace dtf

#include "core/samples/scene_sample_index.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "core/common/error.h"
#include "core/geometry/depth_back_projection.h"
#include "core/io/mesh_file.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf {
namespace {

// The generator of loadSceneSamples, counting its draws. std::shuffle draws only through
// operator(), min() and max(), which are the engine's, so a shuffle takes the same numbers through
// this wrapper as from the engine itself.
struct CountingGenerator {
  using result_type = std::mt19937::result_type;
  std::mt19937* engine;
  uint64_t* draws;
  static constexpr result_type min() { return std::mt19937::min(); }
  static constexpr result_type max() { return std::mt19937::max(); }
  result_type operator()() {
    ++*draws;
    return (*engine)();
  }
};

// The subset rule of loadSceneSamples: at most maxPoints, a shuffle by the split's generator.
template <class Generator>
void keepAtMost(std::vector<Eigen::Vector3f>& points, int maxPoints, Generator&& generator) {
  if (static_cast<int>(points.size()) <= maxPoints) return;
  std::shuffle(points.begin(), points.end(), generator);
  points.resize(maxPoints);
  points.shrink_to_fit();
}

}  // namespace

SceneSampleIndex SceneSampleIndex::build(const std::filesystem::path& dataDir, const std::string& split,
                                         int minPoints, int maxPoints, SceneSampleStats* stats, bool withDistractors,
                                         size_t snapshotEvery) {
  const std::filesystem::path dir = dataDir / "scenes" / split;
  SceneSampleIndex index;
  index.prefixes_ = listNocsFrames(dir);
  if (index.prefixes_.empty()) throw InputError(dir.string(), "no frames (NNNN_color.png) in this folder");
  index.maxPoints_ = maxPoints;
  index.snapshotEvery_ = std::max<size_t>(1, snapshotEvery);
  std::map<std::string, uint32_t> nameIds;
  auto nameId = [&](const std::string& name) {
    auto [it, added] = nameIds.emplace(name, static_cast<uint32_t>(index.names_.size()));
    if (added) index.names_.push_back(name);
    return it->second;
  };
  std::mt19937 engine(7);  // loadSceneSamples' seed
  uint64_t draws = 0;
  CountingGenerator generator{&engine, &draws};
  SceneSampleStats st;
  auto add = [&](uint32_t frame, int instanceId, Category category, const std::string& name, const Eigen::Vector3d& size,
                 bool symmetric, std::vector<Eigen::Vector3f>& points) {
    if (index.records_.size() % index.snapshotEvery_ == 0) index.snapshots_.push_back({engine, draws});
    Record r;
    r.frame = frame;
    r.name = nameId(name);
    r.drawsBefore = draws;
    for (int k = 0; k < 3; ++k) r.size[k] = size[k];
    r.pointCount = static_cast<int32_t>(points.size());
    r.instanceId = static_cast<uint8_t>(instanceId);
    r.category = category;
    r.symmetric = symmetric;
    index.records_.push_back(r);
    keepAtMost(points, maxPoints, generator);  // only to advance the generator as loadSceneSamples does
  };
  for (uint32_t f = 0; f < index.prefixes_.size(); ++f) {
    const RgbdFrame frame = readNocsFrame(index.prefixes_[f]);
    ++st.frames;
    if (withDistractors)
      for (const MetaEntry& e : frame.meta) {
        if (e.category != Category::Distractor) continue;
        auto points = backProjectDepth(frame.depthMm, frame.intrinsics, frame.mask == e.instanceId);
        if (static_cast<int>(points.size()) < minPoints) continue;
        add(f, e.instanceId, Category::Distractor, e.model, ObjectPose().size, false, points);
      }
    if (!frame.gt) continue;
    for (const GtObject& obj : *frame.gt) {
      if (obj.instanceId < 0 || obj.category == Category::Distractor) continue;
      ++st.objects;
      auto points = backProjectDepth(frame.depthMm, frame.intrinsics, frame.mask == obj.instanceId);
      if (static_cast<int>(points.size()) < minPoints) {
        ++st.skippedFewPoints;
        continue;
      }
      add(f, obj.instanceId, obj.category, obj.model, obj.pose.size, isAxisSymmetric(obj.category, obj.handleVisible),
          points);
    }
  }
  if (stats) *stats = st;
  return index;
}

Eigen::Vector3d SceneSampleIndex::size(size_t i) const {
  const Record& r = records_.at(i);
  return Eigen::Vector3d(r.size[0], r.size[1], r.size[2]);
}

std::vector<PoseTrainingSample> SceneSampleIndex::load(const std::vector<size_t>& indices) const {
  std::map<uint32_t, RgbdFrame> frames;  // this call's frames, each read once
  std::vector<PoseTrainingSample> out;
  out.reserve(indices.size());
  for (size_t i : indices) {
    const Record& r = records_.at(i);
    auto it = frames.find(r.frame);
    if (it == frames.end()) it = frames.emplace(r.frame, readNocsFrame(prefixes_[r.frame])).first;
    const RgbdFrame& frame = it->second;
    PoseTrainingSample s;
    s.category = r.category;
    s.instance = names_[r.name];
    s.symmetric = r.symmetric;
    if (r.category != Category::Distractor) {
      const GtObject* obj = nullptr;
      if (frame.gt)
        for (const GtObject& o : *frame.gt)
          if (o.instanceId == r.instanceId && o.category != Category::Distractor) obj = &o;
      if (!obj)
        throw InputError(prefixes_[r.frame] + "_gt.json",
                         "no object of instance id " + std::to_string(r.instanceId) + " (the frame changed since it was indexed)");
      s.pose = obj->pose;
    }
    s.points = backProjectDepth(frame.depthMm, frame.intrinsics, frame.mask == r.instanceId);
    if (static_cast<int>(s.points.size()) != r.pointCount)
      throw InputError(prefixes_[r.frame] + "_mask.png", "instance " + std::to_string(r.instanceId) + " has " +
                                                              std::to_string(s.points.size()) + " points, " +
                                                              std::to_string(r.pointCount) +
                                                              " when indexed (the frame changed since)");
    if (r.pointCount > maxPoints_) {
      const Snapshot& snap = snapshots_[i / snapshotEvery_];
      std::mt19937 engine = snap.generator;
      engine.discard(r.drawsBefore - snap.draws);
      keepAtMost(s.points, maxPoints_, engine);
    }
    out.push_back(std::move(s));
  }
  return out;
}

Eigen::Matrix<double, 6, 3> meanCategorySizes(const SceneSampleIndex& index) {
  // The sums of meanCategorySizes(samples), in the same order, so the results are the same bits.
  Eigen::Matrix<double, 6, 3> sum = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 1> count = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d all = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < index.size(); ++i) {
    const int c = categoryIndex(index.category(i));
    if (c < 0) continue;
    sum.row(c) += index.size(i).transpose();
    count(c) += 1;
    all += index.size(i);
  }
  const Eigen::Vector3d fallback =
      index.empty() ? Eigen::Vector3d(0.15, 0.15, 0.15) : Eigen::Vector3d(all / static_cast<double>(index.size()));
  for (int c = 0; c < 6; ++c) sum.row(c) = count(c) > 0 ? Eigen::RowVector3d(sum.row(c) / count(c)) : fallback.transpose();
  return sum;
}

std::vector<ViewInstance> loadViewInstances(const std::filesystem::path& dataDir, const std::string& split,
                                            const SceneSampleIndex& index) {
  std::vector<ViewInstance> out;
  std::set<std::string> seen;
  for (size_t i = 0; i < index.size(); ++i) {
    const std::string& name = index.instance(i);
    if (name.empty() || !seen.insert(name).second) continue;
    ViewInstance v;
    v.category = index.category(i);
    v.name = name;
    v.size = index.size(i);
    v.canonicalMesh = readTriangleMesh(dataDir / "instances" / split / (name + ".ply"));
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace dtf

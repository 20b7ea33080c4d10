#include "core/samples/pose_samples.h"

#include <algorithm>
#include <random>
#include <set>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/geometry/depth_back_projection.h"
#include "core/geometry/surface_sampling.h"
#include "core/io/mesh_file.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf {

std::vector<PoseTrainingSample> loadSceneSamples(const std::filesystem::path& dataDir, const std::string& split,
                                                 int minPoints, int maxPoints, SceneSampleStats* stats,
                                                 bool withDistractors) {
  const std::filesystem::path dir = dataDir / "scenes" / split;
  std::vector<std::string> prefixes = listNocsFrames(dir);
  if (prefixes.empty()) throw InputError(dir.string(), "no frames (NNNN_color.png) in this folder");
  std::vector<PoseTrainingSample> out;
  SceneSampleStats st;
  std::mt19937 rng(7);
  auto keepAtMost = [&](std::vector<Eigen::Vector3f>& points) {
    if (static_cast<int>(points.size()) <= maxPoints) return;
    std::shuffle(points.begin(), points.end(), rng);
    points.resize(maxPoints);
    points.shrink_to_fit();  // the back-projection's capacity is several times maxPoints
  };
  for (const std::string& prefix : prefixes) {
    RgbdFrame frame = readNocsFrame(prefix);
    ++st.frames;
    if (withDistractors)
      for (const MetaEntry& e : frame.meta) {
        if (e.category != Category::Distractor) continue;
        PoseTrainingSample s;
        s.points = backProjectDepth(frame.depthMm, frame.intrinsics, frame.mask == e.instanceId);
        if (static_cast<int>(s.points.size()) < minPoints) continue;
        keepAtMost(s.points);
        s.category = Category::Distractor;
        s.instance = e.model;
        out.push_back(std::move(s));
      }
    if (!frame.gt) continue;
    for (const GtObject& obj : *frame.gt) {
      if (obj.instanceId < 0 || obj.category == Category::Distractor) continue;
      ++st.objects;
      cv::Mat mask = frame.mask == obj.instanceId;
      PoseTrainingSample s;
      s.points = backProjectDepth(frame.depthMm, frame.intrinsics, mask);
      if (static_cast<int>(s.points.size()) < minPoints) {
        ++st.skippedFewPoints;
        continue;
      }
      keepAtMost(s.points);
      s.category = obj.category;
      s.instance = obj.model;
      s.pose = obj.pose;
      s.symmetric = isAxisSymmetric(obj.category, obj.handleVisible);
      out.push_back(std::move(s));
    }
  }
  if (stats) *stats = st;
  return out;
}

std::vector<ViewInstance> loadViewInstances(const std::filesystem::path& dataDir, const std::string& split,
                                            const std::vector<PoseTrainingSample>& samples) {
  std::vector<ViewInstance> out;
  std::set<std::string> seen;
  for (const PoseTrainingSample& s : samples) {
    if (s.instance.empty() || !seen.insert(s.instance).second) continue;
    ViewInstance v;
    v.category = s.category;
    v.name = s.instance;
    v.size = s.pose.size;
    v.canonicalMesh = readTriangleMesh(dataDir / "instances" / split / (s.instance + ".ply"));
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<ViewInstance> loadViewInstancesFromIndex(const std::filesystem::path& dataDir, const std::string& split,
                                                     int maxPerCategory) {
  std::vector<ViewInstance> out;
  std::map<Category, int> perCategory;
  for (const InstanceRecord& r : readInstanceIndex(dataDir)) {
    if (splitName(r.split) != split) continue;
    if (maxPerCategory > 0 && perCategory[r.category]++ >= maxPerCategory) continue;
    ViewInstance v;
    v.category = r.category;
    v.name = r.name;
    v.size = r.metricSize;
    v.canonicalMesh = readTriangleMesh(r.meshFile);
    out.push_back(std::move(v));
  }
  return out;
}

std::map<std::string, std::vector<Eigen::Vector3f>> sampleModelPoints(const std::vector<ViewInstance>& instances,
                                                                       int count, uint32_t seed) {
  std::map<std::string, std::vector<Eigen::Vector3f>> out;
  for (const ViewInstance& v : instances) out[v.name] = sampleSurfaceUniform(v.canonicalMesh, count, seed);
  return out;
}

Eigen::Matrix<double, 6, 3> meanCategorySizes(const std::vector<PoseTrainingSample>& samples) {
  Eigen::Matrix<double, 6, 3> sum = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 1> count = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d all = Eigen::Vector3d::Zero();
  for (const PoseTrainingSample& s : samples) {
    int c = categoryIndex(s.category);
    if (c < 0) continue;
    sum.row(c) += s.pose.size.transpose();
    count(c) += 1;
    all += s.pose.size;
  }
  const Eigen::Vector3d fallback = samples.empty() ? Eigen::Vector3d(0.15, 0.15, 0.15) : Eigen::Vector3d(all / samples.size());
  for (int c = 0; c < 6; ++c) sum.row(c) = count(c) > 0 ? Eigen::RowVector3d(sum.row(c) / count(c)) : fallback.transpose();
  return sum;
}

}  // namespace dtf

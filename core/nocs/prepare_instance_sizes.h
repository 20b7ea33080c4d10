// The metric sizes of a prepared CAMERA25 set's instances. The ShapeNet models of obj_models are
// diagonal 1 and carry no metric size; the frames do (each object's ground-truth size), so the
// preparation records, per model, the size in the first frame (published order) that shows it and
// writes it into the set's instances/index.json once the frames are done.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace dtf {

// Per model name, the ground-truth size (metres) of the model in its lowest-numbered frame.
// Thread-safe; the result does not depend on the order in which frames are offered.
class FirstFrameSizes {
 public:
  void offer(const std::string& model, int frameIndex, const Eigen::Vector3d& size);
  std::map<std::string, Eigen::Vector3d> sizes() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::pair<int, Eigen::Vector3d>> first_;
};

// Sets "metric_size" and "metric_scale" (|size|) of the entries of DIR/instances/index.json named
// in `sizes`; the file is rewritten (atomically) only when a value changes. Returns how many
// entries changed. Throws InputError naming the file when it is missing or malformed.
int updateInstanceMetricSizes(const std::filesystem::path& dir, const std::map<std::string, Eigen::Vector3d>& sizes);

}  // namespace dtf

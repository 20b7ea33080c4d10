#include "core/nocs/prepare_instance_sizes.h"

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"

namespace dtf {

void FirstFrameSizes::offer(const std::string& model, int frameIndex, const Eigen::Vector3d& size) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = first_.find(model);
  if (it == first_.end())
    first_.emplace(model, std::make_pair(frameIndex, size));
  else if (frameIndex < it->second.first)
    it->second = {frameIndex, size};
}

std::map<std::string, Eigen::Vector3d> FirstFrameSizes::sizes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, Eigen::Vector3d> out;
  for (const auto& [model, first] : first_) out.emplace(model, first.second);
  return out;
}

int updateInstanceMetricSizes(const std::filesystem::path& dir, const std::map<std::string, Eigen::Vector3d>& sizes) {
  const std::filesystem::path file = dir / "instances" / "index.json";
  nlohmann::json index = readJsonFile(file);
  if (!index.is_object() || !index.contains("instances") || !index["instances"].is_array())
    throw InputError(file.string(), "no \"instances\" list");
  int changed = 0;
  for (auto& entry : index["instances"]) {
    if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string()) continue;
    const auto it = sizes.find(entry["name"].get<std::string>());
    if (it == sizes.end()) continue;
    const nlohmann::json size = {it->second.x(), it->second.y(), it->second.z()};
    const nlohmann::json scale = it->second.norm();
    if (entry.value("metric_size", nlohmann::json()) == size && entry.value("metric_scale", nlohmann::json()) == scale)
      continue;
    entry["metric_size"] = size;
    entry["metric_scale"] = scale;
    ++changed;
  }
  // The layout writeInstanceSet and writeMeshInstance use, so that an unchanged set reads the same.
  if (changed > 0) writeBytesAtomically(file, index.dump(1) + "\n");
  return changed;
}

}  // namespace dtf

// The 12 edges of the axis-aligned box [-size/2, size/2] as 24 line endpoints (GpuLines order).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace dtf::render {

std::vector<Eigen::Vector3f> boxEdges(const Eigen::Vector3f& size);

}  // namespace dtf::render

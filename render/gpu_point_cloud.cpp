#include "render/gpu_point_cloud.h"

#include <stdexcept>

namespace dtf::render {

void GpuPointCloud::update(const PointCloud& cloud) {
  if (!cloud.colors.empty() && cloud.colors.size() != cloud.points.size())
    throw std::invalid_argument("GpuPointCloud: colour count differs from point count");
  cloud_ = cloud;
  dirty_ = true;
}

void GpuPointCloud::bindForDraw() {
  if (dirty_) {
    vertexArray_.setVec3(kPosition, cloud_.points);
    vertexArray_.setVec3(kColor, cloud_.colors, Eigen::Vector3f::Constant(0.7f));
    dirty_ = false;
  }
  vertexArray_.bind();
}

void GpuLines::update(std::vector<Eigen::Vector3f> endpoints, std::vector<Eigen::Vector3f> colors) {
  if (endpoints.size() % 2 != 0) throw std::invalid_argument("GpuLines: odd number of endpoints");
  if (!colors.empty() && colors.size() != endpoints.size())
    throw std::invalid_argument("GpuLines: colour count differs from endpoint count");
  endpoints_ = std::move(endpoints);
  colors_ = std::move(colors);
  dirty_ = true;
}

void GpuLines::bindForDraw() {
  if (dirty_) {
    vertexArray_.setVec3(kPosition, endpoints_);
    vertexArray_.setVec3(kColor, colors_, Eigen::Vector3f::Constant(0.7f));
    dirty_ = false;
  }
  vertexArray_.bind();
}

}  // namespace dtf::render

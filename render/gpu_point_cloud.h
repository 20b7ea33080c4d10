// A PointCloud on the GPU (positions and optional colours), uploaded lazily like GpuMesh.
#pragma once
#include "core/geometry/triangle_mesh.h"
#include "render/vertex_array.h"

namespace dtf::render {

class GpuPointCloud {
 public:
  GpuPointCloud() = default;
  explicit GpuPointCloud(const PointCloud& cloud) { update(cloud); }

  void update(const PointCloud& cloud);
  int size() const { return static_cast<int>(cloud_.points.size()); }
  bool hasColors() const { return !cloud_.colors.empty(); }
  void bindForDraw();

 private:
  PointCloud cloud_;
  bool dirty_ = false;
  VertexArray vertexArray_;
};

// Line segments (two endpoints each) with one colour per endpoint, uploaded lazily.
class GpuLines {
 public:
  GpuLines() = default;
  // endpoints: 2 per segment; colors: one per endpoint or empty (the draw's colour).
  GpuLines(std::vector<Eigen::Vector3f> endpoints, std::vector<Eigen::Vector3f> colors = {}) {
    update(std::move(endpoints), std::move(colors));
  }

  void update(std::vector<Eigen::Vector3f> endpoints, std::vector<Eigen::Vector3f> colors = {});
  int segmentCount() const { return static_cast<int>(endpoints_.size() / 2); }
  bool hasColors() const { return !colors_.empty(); }
  void bindForDraw();

 private:
  std::vector<Eigen::Vector3f> endpoints_, colors_;
  bool dirty_ = false;
  VertexArray vertexArray_;
};

}  // namespace dtf::render

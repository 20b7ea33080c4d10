// A TriangleMesh on the GPU, uploaded lazily: update() copies the parts named by its flags and
// marks them dirty; the next draw uploads only those (an edit of positions alone re-uploads
// positions, and normals when they are derived). Optionally a per-vertex 3-vector "attribute"
// (e.g. NOCS coordinates) that OffscreenRenderer writes unlit into its attribute target.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "render/vertex_array.h"

namespace dtf::render {

class GpuMesh {
 public:
  enum Part : unsigned { kPositions = 1, kNormals = 2, kColors = 4, kTriangles = 8, kAll = 15 };

  GpuMesh() = default;
  explicit GpuMesh(const TriangleMesh& mesh) { update(mesh); }

  // Copies the named parts of `mesh`. Missing normals are derived (area-weighted per vertex) from
  // positions and triangles; missing colours draw in the style's colour.
  void update(const TriangleMesh& mesh, unsigned parts = kAll);
  // One 3-vector per vertex, or empty for none (the attribute target then gets zeros).
  void setAttributes(std::vector<Eigen::Vector3f> perVertex);

  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  bool hasColors() const { return !colors_.empty(); }
  // Uploads what is dirty and binds the vertex array; needs the owning context current.
  void bindForDraw();

 private:
  std::vector<Eigen::Vector3f> positions_, normals_, colors_, attributes_;
  std::vector<Eigen::Vector3i> triangles_;
  bool derivedNormals_ = false;
  unsigned dirty_ = 0;
  bool attributesDirty_ = false;
  VertexArray vertexArray_;
};

}  // namespace dtf::render

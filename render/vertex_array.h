// A vertex array object with one buffer per vec3 attribute (so each can be re-uploaded alone)
// and an optional index buffer. GL objects are created at the first upload, so owners can be
// built before a context exists; they must be destroyed while their context is current.
#pragma once
#include <Eigen/Core>
#include <array>
#include <vector>

namespace dtf::render {

// Attribute locations shared by every shader in shaders/.
enum VertexAttribute : int { kPosition = 0, kNormal = 1, kColor = 2, kExtra = 3, kAttributeCount = 4 };

class VertexArray {
 public:
  VertexArray() = default;
  ~VertexArray();
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;

  // Uploads per-vertex data; an empty vector disables the array and uses `constant` instead.
  void setVec3(VertexAttribute location, const std::vector<Eigen::Vector3f>& data,
               const Eigen::Vector3f& constant = Eigen::Vector3f::Zero());
  void setTriangles(const std::vector<Eigen::Vector3i>& triangles);
  // Binds the VAO and sets the constant values of the disabled attributes (constants are not VAO
  // state in GL).
  void bind();

 private:
  void create();
  unsigned vao_ = 0, indices_ = 0;
  std::array<unsigned, kAttributeCount> buffers_{};
  std::array<bool, kAttributeCount> enabled_{};
  std::array<Eigen::Vector3f, kAttributeCount> constants_{};
};

}  // namespace dtf::render

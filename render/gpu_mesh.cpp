#include "render/gpu_mesh.h"

#include <Eigen/Geometry>
#include <stdexcept>

#include "render/gl_api.h"

namespace dtf::render {
namespace {

// Sum of the (unnormalised, hence area-weighted) face normals around each vertex.
std::vector<Eigen::Vector3f> areaWeightedNormals(const std::vector<Eigen::Vector3f>& v,
                                                 const std::vector<Eigen::Vector3i>& triangles) {
  std::vector<Eigen::Vector3f> n(v.size(), Eigen::Vector3f::Zero());
  for (const auto& t : triangles) {
    Eigen::Vector3f face = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    for (int k = 0; k < 3; ++k) n[t[k]] += face;
  }
  for (auto& x : n) x = x.norm() > 0 ? x.normalized() : Eigen::Vector3f(0, 0, -1);
  return n;
}

}  // namespace

void GpuMesh::update(const TriangleMesh& mesh, unsigned parts) {
  if (parts & kPositions) positions_ = mesh.vertices;
  if (parts & kTriangles) triangles_ = mesh.triangles;
  if (parts & kColors) colors_ = mesh.colors;
  if (parts & kNormals) {
    normals_ = mesh.normals;
    derivedNormals_ = normals_.empty();
  }
  if (derivedNormals_ && (parts & (kPositions | kTriangles))) parts |= kNormals;
  for (const auto& t : triangles_)
    if (t.minCoeff() < 0 || t.maxCoeff() >= static_cast<int>(positions_.size()))
      throw std::invalid_argument("GpuMesh: triangle index out of range");
  dirty_ |= parts;
}

void GpuMesh::setAttributes(std::vector<Eigen::Vector3f> perVertex) {
  attributes_ = std::move(perVertex);
  attributesDirty_ = true;
}

void GpuMesh::bindForDraw() {
  auto checkSize = [&](const std::vector<Eigen::Vector3f>& a, const char* what) {
    if (!a.empty() && a.size() != positions_.size())
      throw std::invalid_argument(std::string("GpuMesh: ") + what + " count differs from vertex count");
  };
  if (dirty_ & kPositions) vertexArray_.setVec3(kPosition, positions_);
  if (dirty_ & kNormals) {
    if (derivedNormals_) normals_ = areaWeightedNormals(positions_, triangles_);
    checkSize(normals_, "normal");
    vertexArray_.setVec3(kNormal, normals_, Eigen::Vector3f(0, 0, -1));
  }
  if (dirty_ & kColors) {
    checkSize(colors_, "colour");
    vertexArray_.setVec3(kColor, colors_, Eigen::Vector3f::Constant(0.7f));
  }
  if (dirty_ & kTriangles) vertexArray_.setTriangles(triangles_);
  if (attributesDirty_) {
    checkSize(attributes_, "attribute");
    vertexArray_.setVec3(kExtra, attributes_);
    attributesDirty_ = false;
  }
  dirty_ = 0;
  vertexArray_.bind();
}

}  // namespace dtf::render

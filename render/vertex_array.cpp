#include "render/vertex_array.h"

#include "render/gl_api.h"

namespace dtf::render {

VertexArray::~VertexArray() {
  if (!vao_) return;
  gl::DeleteBuffers(kAttributeCount, buffers_.data());
  gl::DeleteBuffers(1, &indices_);
  gl::DeleteVertexArrays(1, &vao_);
}

void VertexArray::create() {
  if (vao_) return;
  gl::GenVertexArrays(1, &vao_);
  gl::GenBuffers(kAttributeCount, buffers_.data());
  gl::GenBuffers(1, &indices_);
}

void VertexArray::setVec3(VertexAttribute location, const std::vector<Eigen::Vector3f>& data,
                          const Eigen::Vector3f& constant) {
  create();
  gl::BindVertexArray(vao_);
  constants_[location] = constant;
  enabled_[location] = !data.empty();
  if (data.empty()) {
    gl::DisableVertexAttribArray(location);
  } else {
    gl::BindBuffer(GL_ARRAY_BUFFER, buffers_[location]);
    gl::BufferData(GL_ARRAY_BUFFER, data.size() * sizeof(Eigen::Vector3f), data.data(), GL_DYNAMIC_DRAW);
    gl::VertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    gl::EnableVertexAttribArray(location);
  }
  gl::BindVertexArray(0);
}

void VertexArray::setTriangles(const std::vector<Eigen::Vector3i>& triangles) {
  create();
  gl::BindVertexArray(vao_);
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);  // element binding is VAO state
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER, triangles.size() * sizeof(Eigen::Vector3i), triangles.data(),
                 GL_DYNAMIC_DRAW);
  gl::BindVertexArray(0);
}

void VertexArray::bind() {
  create();
  gl::BindVertexArray(vao_);
  for (int i = 0; i < kAttributeCount; ++i)
    if (!enabled_[i]) gl::VertexAttrib3f(i, constants_[i].x(), constants_[i].y(), constants_[i].z());
}

}  // namespace dtf::render

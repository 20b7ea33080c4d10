#include "core/io/gltf_mesh_file.h"

#include <tiny_gltf.h>  // shared library: TINYGLTF_IMPLEMENTATION lives in libtinygltf

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <functional>
#include <string>

#include "core/common/error.h"

namespace dtf {
namespace {

Eigen::Matrix4d nodeTransform(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(4 * c + r)];  // column-major
    return m;
  }
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) a.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) a.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) a.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return a.matrix();
}

// Element `i` of an accessor as raw bytes, checked against its buffer.
const unsigned char* element(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t i, size_t size,
                             const std::string& where) {
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size()))
    throw InputError(where, "an accessor has no buffer view (sparse accessors are not supported)");
  const tinygltf::BufferView& v = model.bufferViews[static_cast<size_t>(a.bufferView)];
  if (v.buffer < 0 || v.buffer >= static_cast<int>(model.buffers.size())) throw InputError(where, "a buffer view has no buffer");
  const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(v.buffer)].data;
  const size_t stride = v.byteStride > 0 ? v.byteStride : size;
  const size_t offset = v.byteOffset + a.byteOffset + i * stride;
  if (offset + size > data.size() || (i * stride + size > v.byteLength))
    throw InputError(where, "an accessor reads past the end of its buffer");
  return data.data() + offset;
}

void appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& p, const Eigen::Matrix4d& transform,
                     TriangleMesh& out, const std::string& where) {
  if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES) return;  // points, lines, strips: no triangles to take
  const auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end()) return;
  if (position->second < 0 || position->second >= static_cast<int>(model.accessors.size()))
    throw InputError(where, "a primitive's POSITION accessor is out of range");
  const tinygltf::Accessor& pa = model.accessors[static_cast<size_t>(position->second)];
  if (pa.type != TINYGLTF_TYPE_VEC3 || pa.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError(where, "positions must be float VEC3");
  const int base = static_cast<int>(out.vertices.size());
  for (size_t i = 0; i < pa.count; ++i) {
    float xyz[3];
    std::memcpy(xyz, element(model, pa, i, sizeof xyz, where), sizeof xyz);
    const Eigen::Vector4d q = transform * Eigen::Vector4d(xyz[0], xyz[1], xyz[2], 1.0);
    out.vertices.push_back(q.head<3>().cast<float>());
  }
  std::vector<int> indices;
  if (p.indices < 0) {
    for (size_t i = 0; i < pa.count; ++i) indices.push_back(static_cast<int>(i));
  } else {
    if (p.indices >= static_cast<int>(model.accessors.size())) throw InputError(where, "a primitive's index accessor is out of range");
    const tinygltf::Accessor& ia = model.accessors[static_cast<size_t>(p.indices)];
    for (size_t i = 0; i < ia.count; ++i) {
      switch (ia.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: indices.push_back(*element(model, ia, i, 1, where)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t k;
          std::memcpy(&k, element(model, ia, i, 2, where), 2);
          indices.push_back(k);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          uint32_t k;
          std::memcpy(&k, element(model, ia, i, 4, where), 4);
          indices.push_back(static_cast<int>(k));
          break;
        }
        default: throw InputError(where, "indices must be unsigned byte, short or int");
      }
    }
  }
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Eigen::Vector3i tri(indices[t], indices[t + 1], indices[t + 2]);
    if (tri.minCoeff() < 0 || tri.maxCoeff() >= static_cast<int>(pa.count))
      throw InputError(where, "a triangle index is out of range (" + std::to_string(tri.maxCoeff()) + " of " +
                                  std::to_string(pa.count) + " vertices)");
    // A mirroring transform turns the winding; keep the triangles counter-clockwise from outside.
    out.triangles.push_back(transform.topLeftCorner<3, 3>().determinant() < 0 ? Eigen::Vector3i(tri[0], tri[2], tri[1]) + Eigen::Vector3i::Constant(base)
                                                                               : tri + Eigen::Vector3i::Constant(base));
  }
}

}  // namespace

TriangleMesh readGltfTriangleMesh(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(where, "no such file");
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &error, &warning, where)
                                : loader.LoadASCIIFromFile(&model, &error, &warning, where);
  if (!ok) throw InputError(where, "not a readable glTF file: " + (error.empty() ? std::string("unknown error") : error));
  TriangleMesh out;
  const std::function<void(int, const Eigen::Matrix4d&, int)> visit = [&](int index, const Eigen::Matrix4d& parent, int depth) {
    if (index < 0 || index >= static_cast<int>(model.nodes.size())) throw InputError(where, "a node index is out of range");
    if (depth > 64) throw InputError(where, "the node hierarchy is deeper than 64 (a cycle?)");
    const tinygltf::Node& n = model.nodes[static_cast<size_t>(index)];
    const Eigen::Matrix4d m = parent * nodeTransform(n);
    if (n.mesh >= 0) {
      if (n.mesh >= static_cast<int>(model.meshes.size())) throw InputError(where, "a node's mesh index is out of range");
      for (const tinygltf::Primitive& p : model.meshes[static_cast<size_t>(n.mesh)].primitives) appendPrimitive(model, p, m, out, where);
    }
    for (int child : n.children) visit(child, m, depth + 1);
  };
  const int scene = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (scene >= 0 && scene < static_cast<int>(model.scenes.size())) {
    for (int root : model.scenes[static_cast<size_t>(scene)].nodes) visit(root, Eigen::Matrix4d::Identity(), 0);
  } else {
    for (const tinygltf::Mesh& mesh : model.meshes)
      for (const tinygltf::Primitive& p : mesh.primitives) appendPrimitive(model, p, Eigen::Matrix4d::Identity(), out, where);
  }
  if (out.triangles.empty()) throw InputError(where, "the file holds no triangles");
  return out;
}

}  // namespace dtf

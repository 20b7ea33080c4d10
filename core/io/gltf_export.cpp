#include "core/io/gltf_export.h"

#include <tiny_gltf.h>  // shared library: TINYGLTF_IMPLEMENTATION lives in libtinygltf

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace dtf {

namespace {

// Builds one tinygltf::Model with a single buffer; every accessor gets its own buffer view.
class ModelBuilder {
 public:
  explicit ModelBuilder(std::string where) : where_(std::move(where)) {
    model_.asset.version = "2.0";
    model_.asset.generator = "dtf (DTF-Net tool)";
    model_.buffers.resize(1);
    model_.scenes.resize(1);
    model_.defaultScene = 0;
  }

  void addNode(const GltfNode& node, const Eigen::Matrix4d& sceneToGltf) {
    tinygltf::Node n;
    n.name = node.name;
    const Eigen::Matrix4d m = sceneToGltf * node.transform;
    if (!m.allFinite()) throw InputError(where_ + " node '" + node.name + "'", "transform is not finite");
    if (!m.isIdentity(0.0))  // column-major, as glTF stores matrices
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) n.matrix.push_back(m(r, c));
    const std::string at = where_ + " node '" + node.name + "'";
    if (auto* mesh = std::get_if<TriangleMesh>(&node.geometry)) n.mesh = addMesh(*mesh, node.name, at);
    else if (auto* cloud = std::get_if<PointCloud>(&node.geometry)) n.mesh = addPoints(cloud->points, cloud->colors, node.name, at);
    else if (auto* lines = std::get_if<GltfLines>(&node.geometry)) n.mesh = addLines(*lines, node.name, at);
    model_.scenes[0].nodes.push_back(static_cast<int>(model_.nodes.size()));
    model_.nodes.push_back(std::move(n));
  }

  tinygltf::Model& model() { return model_; }

 private:
  int addMesh(const TriangleMesh& m, const std::string& name, const std::string& at) {
    if (m.vertices.empty()) return -1;
    if (m.triangles.empty()) return addPoints(m.vertices, m.colors, name, at);
    requireCount(m.normals.size(), m.vertices.size(), "normals", at);
    requireCount(m.colors.size(), m.vertices.size(), "colours", at);
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.attributes["POSITION"] = positions(m.vertices, at);
    if (!m.normals.empty()) {
      // The validator requires unit normals; a zero normal (degenerate marching-cubes corner) has
      // no direction, so it gets +z rather than a NaN.
      std::vector<Eigen::Vector3f> unit;
      for (const auto& nn : m.normals) unit.push_back(nn.norm() > 1e-12f ? nn.normalized() : Eigen::Vector3f::UnitZ());
      p.attributes["NORMAL"] = vec3(unit, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    if (!m.colors.empty()) p.attributes["COLOR_0"] = colors(m.colors);
    std::vector<uint32_t> idx;
    for (size_t f = 0; f < m.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) idx.push_back(checkedIndex(m.triangles[f][k], m.vertices.size(), "triangle", f, at));
    p.indices = indices(idx);
    p.material = material(false);
    return addMeshWith(p, name);
  }

  int addPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& cols,
                const std::string& name, const std::string& at) {
    if (points.empty()) return -1;
    requireCount(cols.size(), points.size(), "colours", at);
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_POINTS;
    p.attributes["POSITION"] = positions(points, at);
    if (!cols.empty()) p.attributes["COLOR_0"] = colors(cols);
    p.material = material(true);
    return addMeshWith(p, name);
  }

  int addLines(const GltfLines& l, const std::string& name, const std::string& at) {
    if (l.points.empty() || l.segments.empty()) return -1;
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_LINE;
    p.attributes["POSITION"] = positions(l.points, at);
    p.attributes["COLOR_0"] = colors(std::vector<Eigen::Vector3f>(l.points.size(), l.color));
    std::vector<uint32_t> idx;
    for (size_t s = 0; s < l.segments.size(); ++s)
      for (int k = 0; k < 2; ++k) idx.push_back(checkedIndex(l.segments[s][k], l.points.size(), "segment", s, at));
    p.indices = indices(idx);
    p.material = material(true);
    return addMeshWith(p, name);
  }

  int addMeshWith(const tinygltf::Primitive& p, const std::string& name) {
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(p);
    model_.meshes.push_back(std::move(mesh));
    return static_cast<int>(model_.meshes.size()) - 1;
  }

  static void requireCount(size_t n, size_t vertices, const char* what, const std::string& at) {
    if (n != 0 && n != vertices)
      throw InputError(at, std::to_string(n) + " " + what + " for " + std::to_string(vertices) + " vertices");
  }

  static uint32_t checkedIndex(int i, size_t n, const char* what, size_t which, const std::string& at) {
    if (i < 0 || static_cast<size_t>(i) >= n)
      throw InputError(at, std::string(what) + " " + std::to_string(which) + " has vertex index " + std::to_string(i) +
                               " outside 0.." + std::to_string(n - 1));
    return static_cast<uint32_t>(i);
  }

  // Appends raw bytes (4-byte aligned, which every accessor here needs) as a new buffer view.
  int bufferView(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buf = model_.buffers[0].data;
    buf.resize((buf.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    buf.insert(buf.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int accessor(int view, int componentType, size_t count, int type) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.count = count;
    a.type = type;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int vec3(const std::vector<Eigen::Vector3f>& v, int target) {
    static_assert(sizeof(Eigen::Vector3f) == 12, "Vector3f must be packed");
    return accessor(bufferView(v.data(), v.size() * 12, target), TINYGLTF_COMPONENT_TYPE_FLOAT, v.size(), TINYGLTF_TYPE_VEC3);
  }

  // glTF requires min/max on POSITION; they must equal the stored floats exactly.
  int positions(const std::vector<Eigen::Vector3f>& v, const std::string& at) {
    Eigen::Vector3f lo = v[0], hi = v[0];
    for (const auto& p : v) {
      if (!p.allFinite()) throw InputError(at, "has a non-finite vertex position");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    int a = vec3(v, TINYGLTF_TARGET_ARRAY_BUFFER);
    model_.accessors[a].minValues = {lo.x(), lo.y(), lo.z()};
    model_.accessors[a].maxValues = {hi.x(), hi.y(), hi.z()};
    return a;
  }

  int colors(const std::vector<Eigen::Vector3f>& c) {
    std::vector<Eigen::Vector3f> clamped;
    for (const auto& x : c) clamped.push_back(x.allFinite() ? Eigen::Vector3f(x.cwiseMax(0.0f).cwiseMin(1.0f)) : Eigen::Vector3f::Ones());
    return vec3(clamped, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  int indices(const std::vector<uint32_t>& idx) {
    int view = bufferView(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, idx.size(), TINYGLTF_TYPE_SCALAR);
  }

  // Material 0: lit (meshes); material 1: unlit (points, lines). Created on first use.
  int material(bool unlit) {
    int& slot = unlit ? unlitMaterial_ : litMaterial_;
    if (slot >= 0) return slot;
    tinygltf::Material m;
    m.name = unlit ? "vertex_colour_unlit" : "vertex_colour";
    m.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.pbrMetallicRoughness.roughnessFactor = 1.0;
    m.doubleSided = !unlit;  // open reconstructed surfaces are seen from both sides
    if (unlit) {
      m.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
      if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), "KHR_materials_unlit") ==
          model_.extensionsUsed.end())
        model_.extensionsUsed.push_back("KHR_materials_unlit");
    }
    model_.materials.push_back(m);
    slot = static_cast<int>(model_.materials.size()) - 1;
    return slot;
  }

  std::string where_;
  tinygltf::Model model_;
  int litMaterial_ = -1, unlitMaterial_ = -1;
};

}  // namespace

std::string gltfBytes(const GltfScene& scene, bool binary, const std::string& where) {
  ModelBuilder builder(where);
  const Eigen::Matrix4d toGltf = sceneToGltf(scene.frame);
  for (const GltfNode& node : scene.nodes) builder.addNode(node, toGltf);
  tinygltf::Model& model = builder.model();
  if (model.buffers[0].data.empty()) model.buffers.clear();  // a buffer must not be empty
  std::ostringstream out(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw InputError(where, "tinygltf failed to serialise the scene");
  return out.str();
}

void exportGltf(const std::filesystem::path& file, const GltfScene& scene) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".glb" && ext != ".gltf") throw InputError(file.string(), "glTF export needs a .glb or .gltf name, not '" + ext + "'");
  // The bytes are built in memory (the stream writer embeds the buffer), then renamed into place.
  writeBytesAtomically(file, gltfBytes(scene, ext == ".glb", file.string()));
}

}  // namespace dtf

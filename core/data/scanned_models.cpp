#include "core/data/scanned_models.h"

#include <algorithm>
#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "core/geometry/vertex_normals.h"
#include "core/io/mesh_file.h"

namespace dtf {
namespace fs = std::filesystem;
namespace {

Eigen::Vector3f texel(const cv::Mat& t, int x, int y) {
  x = ((x % t.cols) + t.cols) % t.cols;
  y = ((y % t.rows) + t.rows) % t.rows;
  if (t.channels() == 1) return Eigen::Vector3f::Constant(t.at<unsigned char>(y, x) / 255.0f);
  const unsigned char* p = t.ptr<unsigned char>(y) + x * t.channels();
  return {p[2] / 255.0f, p[1] / 255.0f, p[0] / 255.0f};  // stored BGR(A)
}

// Bilinear, repeating; (u, v) with v up, so v = 1 is the image's first row.
Eigen::Vector3f sampleTexture(const cv::Mat& t, const Eigen::Vector2f& uv) {
  const double x = double(uv.x()) * t.cols - 0.5, y = (1.0 - double(uv.y())) * t.rows - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const float ax = static_cast<float>(x - fx), ay = static_cast<float>(y - fy);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  return (1 - ay) * ((1 - ax) * texel(t, x0, y0) + ax * texel(t, x0 + 1, y0)) +
         ay * ((1 - ax) * texel(t, x0, y0 + 1) + ax * texel(t, x0 + 1, y0 + 1));
}

bool usableTexture(const cv::Mat& t) { return !t.empty() && t.depth() == CV_8U && (t.channels() == 1 || t.channels() >= 3); }

void boxOf(const TriangleMesh& mesh, Eigen::Vector3f& lo, Eigen::Vector3f& hi) {
  lo = Eigen::Vector3f::Constant(1e30f);
  hi = -lo;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.vertices[t[k]]);
      hi = hi.cwiseMax(mesh.vertices[t[k]]);
    }
}

}  // namespace

std::vector<ScanIndexEntry> readScanIndex(const fs::path& dir) {
  const fs::path file = dir / "index.json";
  const nlohmann::json j = readJsonFile(file);
  if (!j.contains("scans") || !j["scans"].is_array()) throw InputError(file.string(), "needs a \"scans\" array");
  std::vector<ScanIndexEntry> out;
  int k = 0;
  for (const auto& e : j["scans"]) {
    const std::string where = file.string() + " scan " + std::to_string(k++);
    try {
      ScanIndexEntry s;
      s.name = e.at("name").get<std::string>();
      const std::string category = e.at("category").get<std::string>();
      const auto c = categoryFromName(category);
      if (!c) throw InputError(where, "unknown category '" + category + "'");
      s.category = *c;
      s.file = e.at("file").get<std::string>();
      s.split = e.at("split").get<std::string>();
      if (s.split != "train" && s.split != "val") throw InputError(where, "split is '" + s.split + "'; use train or val");
      s.diagonalM = e.at("diagonal_m").get<double>();
      const auto& x = e.at("extents_m");
      if (!x.is_array() || x.size() != 3) throw InputError(where, "\"extents_m\" must be 3 numbers");
      s.extentsM = {x[0].get<double>(), x[1].get<double>(), x[2].get<double>()};
      if (!(s.diagonalM > 0) || !(s.extentsM.minCoeff() >= 0))
        throw InputError(where, "\"diagonal_m\" must be > 0 and \"extents_m\" >= 0");
      s.source = e.value("source", std::string());
      s.faces = e.value("faces", 0);
      s.textured = e.value("textured", false);
      out.push_back(std::move(s));
    } catch (const nlohmann::json::exception& ex) {
      throw InputError(where, ex.what());
    }
  }
  return out;
}

void writeScanIndex(const fs::path& dir, const std::vector<ScanIndexEntry>& entries) {
  nlohmann::json scans = nlohmann::json::array();
  for (const auto& s : entries)
    scans.push_back({{"name", s.name},
                     {"category", categoryName(s.category)},
                     {"file", s.file},
                     {"split", s.split},
                     {"diagonal_m", s.diagonalM},
                     {"extents_m", {s.extentsM.x(), s.extentsM.y(), s.extentsM.z()}},
                     {"source", s.source},
                     {"faces", s.faces},
                     {"textured", s.textured}});
  const nlohmann::json j = {{"scans", scans}};
  writeBytesAtomically(dir / "index.json", j.dump(2) + "\n");
}

std::vector<Eigen::Vector3f> bakeVertexColors(const TexturedObj& obj) {
  const size_t n = obj.mesh.vertices.size();
  std::vector<Eigen::Vector3f> sum(n, Eigen::Vector3f::Zero());
  std::vector<int> count(n, 0);
  for (size_t f = 0; f < obj.mesh.triangles.size(); ++f) {
    const int m = f < obj.triangleMaterials.size() ? obj.triangleMaterials[f] : -1;
    const ObjMaterial* material = m >= 0 && m < static_cast<int>(obj.materials.size()) ? &obj.materials[m] : nullptr;
    const Eigen::Vector3i uv = f < obj.triangleTexcoords.size() ? obj.triangleTexcoords[f] : Eigen::Vector3i(-1, -1, -1);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3f c = material ? material->diffuse : Eigen::Vector3f::Constant(0.8f);
      if (material && usableTexture(material->texture) && uv[k] >= 0 && uv[k] < static_cast<int>(obj.texcoords.size()))
        c = sampleTexture(material->texture, obj.texcoords[uv[k]]);
      const int v = obj.mesh.triangles[f][k];
      sum[v] += c;
      ++count[v];
    }
  }
  std::vector<Eigen::Vector3f> out(n);
  for (size_t v = 0; v < n; ++v) {
    if (count[v] > 0)
      out[v] = sum[v] / static_cast<float>(count[v]);
    else
      out[v] = v < obj.mesh.colors.size() ? obj.mesh.colors[v] : Eigen::Vector3f::Constant(0.5f);
  }
  return out;
}

std::function<int(const Eigen::Vector3f&)> scannedMugPart(const TriangleMesh& mesh) {
  Eigen::Vector3f lo, hi;
  boxOf(mesh, lo, hi);
  const float radius = 0.5f * (hi.z() - lo.z());
  const float axisX = lo.x() + radius, axisZ = 0.5f * (lo.z() + hi.z());
  return [=](const Eigen::Vector3f& p) {
    const float dx = p.x() - axisX, dz = p.z() - axisZ;
    return dx > 0 && dx * dx + dz * dz > 1.21f * radius * radius ? 1 : 0;
  };
}

SceneModel sceneModelFromScan(const ScanIndexEntry& entry, const TriangleMesh& metricMesh) {
  if (metricMesh.colors.size() != metricMesh.vertices.size())
    throw InputError(entry.file, "the scan mesh has no colour per vertex");
  Eigen::Vector3f lo, hi;
  boxOf(metricMesh, lo, hi);
  const float diagonal = (hi - lo).norm();
  if (!(diagonal > 0)) throw InputError(entry.file, "the scan mesh has no extent");
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  SceneModel m;
  m.name = entry.name;
  m.category = entry.category;
  m.mesh.triangles = metricMesh.triangles;
  m.mesh.vertices.reserve(metricMesh.vertices.size());
  for (const auto& v : metricMesh.vertices) m.mesh.vertices.push_back((v - centre) / diagonal);
  m.mesh.normals = computeVertexNormals(m.mesh);
  // A scan whose texture is missing has one flat Kd colour: the procedural appearance (random
  // colours and patterns) varies it more usefully than that grey.
  if (entry.textured) m.vertexAlbedo = metricMesh.colors;
  m.scaleM = diagonal;
  m.sizeM = (hi - lo).cast<double>();
  m.params = {{"scan", entry.source.empty() ? fs::path(entry.file).filename().string() : entry.source}};
  m.scanned = entry.category != Category::Distractor;
  if (entry.category == Category::Mug) {
    m.part = scannedMugPart(m.mesh);
    m.handlePart = 1;
  }
  measureSceneModel(m);
  return m;
}

std::string scanSplitOf(const std::string& dataSplit) { return dataSplit == "test" ? "val" : "train"; }

ScannedModels loadScannedModels(const fs::path& dir, const std::string& split) {
  const std::string wanted = scanSplitOf(split);
  ScannedModels out;
  for (const ScanIndexEntry& e : readScanIndex(dir)) {
    const bool distractor = e.category == Category::Distractor;
    if (!distractor && e.split != wanted) continue;
    ScanIndexEntry named = e;
    named.file = (dir / e.file).string();  // so that errors name the file itself
    const TriangleMesh mesh = readTriangleMesh(named.file);
    SceneModel m = sceneModelFromScan(named, mesh);
    (distractor ? out.distractors : out.instances).push_back(std::move(m));
  }
  return out;
}

}  // namespace dtf

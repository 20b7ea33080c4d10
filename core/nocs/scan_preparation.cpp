#include "core/nocs/scan_preparation.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/error.h"
#include "core/geometry/mesh_orientation.h"
#include "core/geometry/vertex_normals.h"
#include "core/io/mesh_decimation.h"
#include "core/io/obj_textured_mesh.h"

namespace dtf {

PreparedScan prepareScan(const ScannedModelRef& model, int targetFaces) {
  if (!(model.unitsPerMetre > 0) || !std::isfinite(model.unitsPerMetre))
    throw InputError(model.name, "units per metre must be a positive number");
  const Eigen::Matrix3d R = scanRotation(model) / model.unitsPerMetre;
  TexturedObj obj = readTexturedObj(model.objFile);
  PreparedScan out;
  out.warnings = std::move(obj.warnings);
  out.sourceFaces = static_cast<int>(obj.mesh.triangles.size());
  for (size_t f = 0; f < obj.mesh.triangles.size() && !out.textured; ++f) {
    const int m = f < obj.triangleMaterials.size() ? obj.triangleMaterials[f] : -1;
    out.textured = m >= 0 && !obj.materials[m].texture.empty() && obj.triangleTexcoords[f].minCoeff() >= 0;
  }
  obj.mesh.colors = bakeVertexColors(obj);
  TriangleMesh mesh = compactMesh(obj.mesh);
  for (auto& v : mesh.vertices) v = (R * v.cast<double>()).cast<float>();
  mesh = decimateMesh(mesh, targetFaces, model.objFile.string());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (mesh.triangles.empty() || !((hi - lo).norm() > 0))
    throw InputError(model.objFile.string(), "nothing is left of the mesh after decimation");
  const Eigen::Vector3f centre = 0.5f * (lo + hi);
  for (auto& v : mesh.vertices) v -= centre;
  orientFacetsOutward(mesh);
  mesh.normals = computeVertexNormals(mesh);
  out.extentsM = (hi - lo).cast<double>();
  out.mesh = std::move(mesh);
  return out;
}

int writeScanInstances(const std::filesystem::path& dir, Split split, const std::filesystem::path& scansDir,
                       const std::string& sceneSplit, const MeshInstanceOptions& options) {
  int written = 0;
  for (const ScanIndexEntry& e : readScanIndex(scansDir)) {
    if (e.category == Category::Distractor || e.split != scanSplitOf(sceneSplit)) continue;
    // The PLY is in the canonical frame already (y up, handle +x): only centring and scaling
    // remain, as sceneModelFromScan does them.
    ScannedModelRef ref;
    ref.name = e.name;
    ref.category = e.category;
    ref.objFile = scansDir / e.file;
    ref.up = MeshAxis::PlusY;
    if (e.category == Category::Mug) ref.front = MeshAxis::PlusX;
    writeMeshInstance(dir, split, prepareScannedMeshInstance(ref, options));
    ++written;
  }
  return written;
}

}  // namespace dtf

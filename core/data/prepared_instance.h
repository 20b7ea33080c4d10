// One object instance made from a mesh file rather than from procedural parameters (a NOCS
// obj_models model, a scanned object): its mesh in the canonical NOCS frame and its SDF samples,
// ready to be written into a data set's instances/ folder by writeMeshInstance
// (core/data/instance_set.h). core/nocs/nocs_models.h makes them.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/data/sdf_samples.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct PreparedInstance {
  std::string name;
  Category category = Category::Bottle;
  TriangleMesh canonicalMesh;        // NOCS canonical frame: tight box centred, diagonal 1 (+ the category turn)
  SdfSamples samples;                // robust sign (open meshes), core/data/sdf_samples.h format
  Eigen::Vector3d canonicalExtents = Eigen::Vector3d::Zero();  // tight box of canonicalMesh
  Eigen::Vector3d metricSize = Eigen::Vector3d::Zero();        // metres (see nocs_models.h per source)
  double metricScale = 1;            // |metricSize| (box diagonal in metres)
  std::vector<std::string> warnings; // missing textures, etc. (file named)
};

}  // namespace dtf

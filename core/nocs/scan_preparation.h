// Turning real textured scans into the folder `dtf synth --scans` reads (core/data/
// scanned_models.h): each scan read (core/io/obj_textured_mesh.h), its texture baked into vertex
// colours, turned to y up (and a mug's handle to +x, as prepareScannedMeshInstance does), scaled
// to metres, decimated to a face budget with its colours kept, centred on its tight box and its
// facets turned outward.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/data/instance_set.h"
#include "core/data/scanned_models.h"
#include "core/geometry/triangle_mesh.h"
#include "core/nocs/nocs_models.h"

namespace dtf {

struct PreparedScan {
  TriangleMesh mesh;          // metres, canonical frame, colours per vertex, normals
  Eigen::Vector3d extentsM = Eigen::Vector3d::Zero();
  int sourceFaces = 0;        // triangles of the scan as read
  bool textured = false;      // some triangle's colour came from a texture
  std::vector<std::string> warnings;  // the reader's (missing textures: Kd used instead)
};

// model.category may be Category::Distractor (then only up counts: front must be empty or is
// used as given). Throws InputError naming the file (unreadable, no faces) or the model (front
// parallel to up, units not positive).
PreparedScan prepareScan(const ScannedModelRef& model, int targetFaces);

// The category scans that `dtf synth --scans scansDir --split sceneSplit` places (loadScannedModels'
// choice) as instances of the data set: DIR/instances/<split>/<name>.{ply,sdf} in index.json
// (source "mesh"), the mesh exactly the scene model's canonical one, so that pose training,
// evaluation's Chamfer distance, the detector's reference codes and the viewer find them by the
// name gt.json gives. Returns how many were written. Throws InputError naming the file.
int writeScanInstances(const std::filesystem::path& dir, Split split, const std::filesystem::path& scansDir,
                       const std::string& sceneSplit, const MeshInstanceOptions& options);

}  // namespace dtf

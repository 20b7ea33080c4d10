// Quick pictures of field meshes without OpenGL (for the screenshots of `dtf field pictures` on
// machines without a GL driver): a software z-buffer rasteriser with headlight Lambert shading,
// canonical frame seen from a fixed three-quarter view above.
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// size x size BGR image of the mesh (canonical frame, diagonal ~1), white background; `color` is
// the base colour (BGR, 0..1). An empty mesh gives a blank image.
cv::Mat snapshotMesh(const TriangleMesh& mesh, int size, const Eigen::Vector3f& colorBgr);

}  // namespace dtf

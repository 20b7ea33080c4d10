// The shape view's camera. The shape stands in its canonical (NOCS) frame, +y up, and each
// category's front faces +z (the camera's lens, the laptop's screen, core/data/*_shape.cpp);
// the mug's handle points to +x. The view starts at a front three-quarter view from above:
// in front (+z), to the right (+x, which puts the mug's handle in profile on the right) and up.
#pragma once
#include <Eigen/Core>

#include "core/common/category.h"
#include "render/orbit_camera.h"

namespace dtf::viewer {

// Canonical frame -> the 3D view's world (the OpenCV frame, +y down): a half turn about x.
Eigen::Matrix4f canonicalToWorld();

// The starting view of a shape of `category` (reset view, R, returns to it).
render::OrbitCamera shapeCameraFor(Category category);

}  // namespace dtf::viewer

// The OpenGL projection matrix of a pinhole camera in the OpenCV frame (+x right, +y down,
// +z forward), such that the window position of a camera point p is exactly OpenCV's pixel
// (u, v) = (fx x/z + cx, fy y/z + cy) with pixel centres at integer coordinates, image row 0 at
// the top. Clip w = z; depth maps [near, far] to NDC [-1, 1].
#pragma once
#include <Eigen/Core>

#include "core/geometry/camera_intrinsics.h"

namespace dtf::render {

// GL's window x of pixel u's centre is u + 0.5, and GL's row 0 is the bottom, so
//   x_ndc = 2 (u + 0.5) / W - 1,  y_ndc = 1 - 2 (v + 0.5) / H.
// W, H are camera.width, camera.height: a viewport of another size rescales the same image.
Eigen::Matrix4f pinholeProjection(const CameraIntrinsics& camera, float nearMetres, float farMetres);

}  // namespace dtf::render

namespace dtf::render {

// A centred pinhole camera of the given image size and vertical field of view (square pixels),
// for views that have no real camera (the viewer's 3D view).
CameraIntrinsics intrinsicsForFov(int width, int height, double verticalFovDegrees);

}  // namespace dtf::render

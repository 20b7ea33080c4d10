// What core/io/gltf_export.h writes: a list of nodes, each with a 4x4 transform and at most one
// piece of geometry (a triangle mesh, a point cloud, or line segments such as a pose's box edges).
//
// Frames. Node geometry is in the node's own frame; `transform` maps it into the scene frame,
// which is either
//   GltfFrame::ObjectCanonical  the NOCS canonical frame (+y up): written as is, since glTF is
//                               also +y up, right-handed, metres;
//   GltfFrame::OpenCvCamera     the OpenCV camera frame (+x right, +y down, +z forward): every
//                               node's transform is premultiplied by diag(1, -1, -1) (180 degrees
//                               about x), so the camera looks down glTF's -z with +y up, as glTF
//                               cameras do. A point at camera (0, 0, 1) is at glTF (0, 0, -1).
#pragma once
#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// Line segments: segments index into points; one colour (0..1) for all of them.
struct GltfLines {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector2i> segments;
  Eigen::Vector3f color = Eigen::Vector3f::Ones();
};

struct GltfNode {
  std::string name;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // node frame -> scene frame
  std::variant<std::monostate, TriangleMesh, PointCloud, GltfLines> geometry;
};

enum class GltfFrame { ObjectCanonical, OpenCvCamera };

struct GltfScene {
  GltfFrame frame = GltfFrame::ObjectCanonical;
  std::vector<GltfNode> nodes;
};

// The 12 edges of the box with full extents `size` centred at the origin (corners +-size/2), in
// the box's own frame: with a pose's similarity as the node transform and size / scale as extents
// it draws that pose's box.
GltfLines boxEdgeLines(const Eigen::Vector3d& size, const Eigen::Vector3f& color);

// The transform from the scene frame to glTF: identity or diag(1, -1, -1, 1).
Eigen::Matrix4d sceneToGltf(GltfFrame frame);

}  // namespace dtf

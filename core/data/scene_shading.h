// Lighting baked into per-vertex colours: one directional light plus a sky-like ambient (a little
// brighter on upward faces) and a Blinn-Phong highlight for the view. Done on the CPU per view so
// that the renderer draws unlit vertex colours and the scene alone decides how it is lit.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/data/scene_layout.h"

namespace dtf {

// The albedo pattern of an object at each vertex of its model's canonical mesh.
std::vector<Eigen::Vector3f> objectAlbedo(const SceneModel& model, const ObjectAppearance& appearance);

// Lit colours (0..1) of vertices with world positions p and unit world normals n.
//   specular: highlight weight (0 for matte), eyeWorld: the camera centre.
Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eyeWorld, float specular);

// shadePoint for every vertex of an object's canonical mesh placed by (R, position, scale).
std::vector<Eigen::Vector3f> shadeObject(const SceneModel& model, const SceneObject& object,
                                         const std::vector<Eigen::Vector3f>& albedo, const SceneLight& light,
                                         const Eigen::Vector3d& eyeWorld);

}  // namespace dtf

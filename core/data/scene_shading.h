// Lighting baked into per-vertex colours: one directional light plus a sky-like ambient (a little
// brighter on upward faces) and a Blinn-Phong highlight for the view; with the randomised light,
// coloured lights, extra lights, the main light's cast shadows (scene_shadows.h) and material-
// dependent highlights. Done on the CPU per view so that the renderer draws unlit vertex colours
// and the scene alone decides how it is lit.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/data/scene_layout.h"

namespace dtf {

// The albedo pattern of an object at each vertex of its model's canonical mesh.
std::vector<Eigen::Vector3f> objectAlbedo(const SceneModel& model, const ObjectAppearance& appearance);

// How a surface reflects: the highlight's weight and sharpness (Blinn-Phong exponent), whether
// it takes the albedo's colour (metal) and how far it is stretched along the brushing direction.
struct ShadingMaterial {
  float specular = 0.2f;
  float shininess = 40.0f;
  bool metallic = false;
  float anisotropy = 0.0f;  // 0..1
};
ShadingMaterial shadingMaterial(const ObjectAppearance& appearance);

// Lit colours (0..1) of vertices with world positions p and unit world normals n.
//   specular: highlight weight (0 for matte), eyeWorld: the camera centre.
Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eyeWorld, float specular);
// The same with a material, the share of the main light that reaches p (0 in its cast shadow,
// 1 lit) and the brushing direction `along` (world, unit) of an anisotropic highlight. The
// ambient, the main light and the extra lights add up, each in its colour.
Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eyeWorld, const ShadingMaterial& material,
                           float lit = 1.0f, const Eigen::Vector3d& along = Eigen::Vector3d::UnitY());

// shadePoint for every vertex of an object's canonical mesh placed by (R, position, scale), with
// the object's material; `lit` (one per vertex, or null: all lit) is the main light's share.
std::vector<Eigen::Vector3f> shadeObject(const SceneModel& model, const SceneObject& object,
                                         const std::vector<Eigen::Vector3f>& albedo, const SceneLight& light,
                                         const Eigen::Vector3d& eyeWorld, const std::vector<float>* lit = nullptr);

// Relative RGB of a black body at `kelvin` (1000-40000 K; Tanner Helland's fit to the CIE
// colour matching functions), scaled so that the largest channel is 1: 6500 K is nearly white,
// 2700 K (a tungsten bulb) orange.
Eigen::Vector3f colorTemperatureRgb(double kelvin);

}  // namespace dtf

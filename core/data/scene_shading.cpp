#include "core/data/scene_shading.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dtf {

std::vector<Eigen::Vector3f> objectAlbedo(const SceneModel& model, const ObjectAppearance& appearance) {
  std::vector<Eigen::Vector3f> albedo(model.mesh.vertices.size());
  for (size_t i = 0; i < albedo.size(); ++i) albedo[i] = albedoAt(appearance, model.mesh.vertices[i]);
  return albedo;
}

Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eye, float specular) {
  const Eigen::Vector3d& l = light.towardsLight;
  const double diffuse = std::max(0.0, n.dot(l));
  const double ambient = light.ambient * (0.8 + 0.2 * n.y());
  const Eigen::Vector3d toEye = (eye - p).normalized();
  const Eigen::Vector3d halfway = (l + toEye).normalized();
  const double highlight = diffuse > 0 ? specular * std::pow(std::max(0.0, n.dot(halfway)), 40.0) : 0.0;
  const Eigen::Vector3f c = albedo * static_cast<float>(ambient + light.diffuse * diffuse) +
                            Eigen::Vector3f::Constant(static_cast<float>(0.6 * highlight));
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

std::vector<Eigen::Vector3f> shadeObject(const SceneModel& model, const SceneObject& object,
                                         const std::vector<Eigen::Vector3f>& albedo, const SceneLight& light,
                                         const Eigen::Vector3d& eye) {
  const Eigen::Matrix3d R = objectToWorldRotation(object);
  std::vector<Eigen::Vector3f> colors(model.mesh.vertices.size());
  for (size_t i = 0; i < colors.size(); ++i) {
    const Eigen::Vector3d p = R * (model.scaleM * model.mesh.vertices[i].cast<double>()) + object.positionM;
    Eigen::Vector3d n = R * model.mesh.normals[i].cast<double>();
    const double len = n.norm();
    n = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitY();
    colors[i] = shadePoint(albedo[i], p, n, light, eye, object.appearance.specular);
  }
  return colors;
}

}  // namespace dtf

#include "core/data/scene_shading.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dtf {

std::vector<Eigen::Vector3f> objectAlbedo(const SceneModel& model, const ObjectAppearance& appearance) {
  std::vector<Eigen::Vector3f> albedo(model.mesh.vertices.size());
  if (!model.vertexAlbedo.empty() && model.vertexAlbedo.size() == albedo.size()) {
    // A scan's own colours replace the pattern.
    for (size_t i = 0; i < albedo.size(); ++i) albedo[i] = model.vertexAlbedo[i].cwiseProduct(appearance.tint);
    return albedo;
  }
  const bool handle = appearance.handleColored && model.part && model.handlePart >= 0;
  for (size_t i = 0; i < albedo.size(); ++i) {
    const Eigen::Vector3f& v = model.mesh.vertices[i];
    if (handle && model.part(v) == model.handlePart)
      albedo[i] = appearance.thirdColor * (0.9f + 0.2f * valueNoise3(24.0f * v, appearance.noiseSeed ^ 0x5bd1e995ull));
    else
      albedo[i] = albedoAt(appearance, v);
  }
  return albedo;
}

ShadingMaterial shadingMaterial(const ObjectAppearance& a) { return {a.specular, a.shininess, a.metallic, a.anisotropy}; }

namespace {

// Blinn-Phong, or with anisotropy the Ashikhmin-Shirley exponent: as sharp as `shininess` across
// the brushing direction, wider along it.
double highlightTerm(const Eigen::Vector3d& n, const Eigen::Vector3d& l, const Eigen::Vector3d& toEye,
                     const ShadingMaterial& m, const Eigen::Vector3d& along) {
  const Eigen::Vector3d halfway = (l + toEye).normalized();
  const double nh = std::max(0.0, n.dot(halfway));
  if (m.anisotropy <= 0.0f) return std::pow(nh, static_cast<double>(m.shininess));
  Eigen::Vector3d t = along - n * n.dot(along);
  const double tl = t.norm(), sin2 = 1.0 - nh * nh;
  if (tl < 1e-3 || sin2 < 1e-12) return std::pow(nh, static_cast<double>(m.shininess));
  t /= tl;
  const Eigen::Vector3d b = n.cross(t);
  const double ht = halfway.dot(t), hb = halfway.dot(b);
  const double eAlong = m.shininess * (1.0 - 0.9 * m.anisotropy), eAcross = m.shininess;
  return std::pow(nh, (eAlong * ht * ht + eAcross * hb * hb) / sin2);
}

}  // namespace

Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eye, float specular) {
  ShadingMaterial m;
  m.specular = specular;
  return shadePoint(albedo, p, n, light, eye, m);
}

Eigen::Vector3f shadePoint(const Eigen::Vector3f& albedo, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                           const SceneLight& light, const Eigen::Vector3d& eye, const ShadingMaterial& material,
                           float lit, const Eigen::Vector3d& along) {
  // Written so that a default SceneLight and material (white, no extra light, lit 1, exponent
  // 40) give bit for bit the plain generator's colours: every extra factor is an exact 1.
  const Eigen::Vector3d& l = light.towardsLight;
  const double diffuse = std::max(0.0, n.dot(l));
  const double ambient = light.ambient * (0.8 + 0.2 * n.y());
  const Eigen::Vector3d toEye = (eye - p).normalized();
  const double highlight = diffuse > 0 ? material.specular * highlightTerm(n, l, toEye, material, along) : 0.0;
  Eigen::Vector3d irradiance =
      ambient * light.ambientColor.cast<double>() + (lit * light.diffuse * diffuse) * light.color.cast<double>();
  Eigen::Vector3d shine = (0.6 * highlight * lit) * light.color.cast<double>();
  for (const DirectionalLight& e : light.extraLights) {
    const double d = std::max(0.0, n.dot(e.towardsLight));
    if (d <= 0) continue;
    irradiance += (e.intensity * d) * e.color.cast<double>();
    shine += (0.6 * material.specular * highlightTerm(n, e.towardsLight, toEye, material, along) * e.intensity) *
             e.color.cast<double>();
  }
  Eigen::Vector3f c = albedo.cwiseProduct(irradiance.cast<float>());
  if (material.metallic)
    c += shine.cast<float>().cwiseProduct(albedo / std::max(0.05f, albedo.maxCoeff()));
  else
    c += shine.cast<float>();
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

std::vector<Eigen::Vector3f> shadeObject(const SceneModel& model, const SceneObject& object,
                                         const std::vector<Eigen::Vector3f>& albedo, const SceneLight& light,
                                         const Eigen::Vector3d& eye, const std::vector<float>* lit) {
  const Eigen::Matrix3d R = objectToWorldRotation(object);
  const Eigen::Vector3d up = R.col(1);
  const ShadingMaterial material = shadingMaterial(object.appearance);
  std::vector<Eigen::Vector3f> colors(model.mesh.vertices.size());
  for (size_t i = 0; i < colors.size(); ++i) {
    const Eigen::Vector3d p = R * (model.scaleM * model.mesh.vertices[i].cast<double>()) + object.positionM;
    Eigen::Vector3d n = R * model.mesh.normals[i].cast<double>();
    const double len = n.norm();
    n = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitY();
    colors[i] = shadePoint(albedo[i], p, n, light, eye, material, lit ? (*lit)[i] : 1.0f, up);
  }
  return colors;
}

Eigen::Vector3f colorTemperatureRgb(double kelvin) {
  const double t = std::clamp(kelvin, 1000.0, 40000.0) / 100.0;
  double r, g, b;
  if (t <= 66.0) {
    r = 255.0;
    g = 99.4708025861 * std::log(t) - 161.1195681661;
    b = t <= 19.0 ? 0.0 : 138.5177312231 * std::log(t - 10.0) - 305.0447927307;
  } else {
    r = 329.698727446 * std::pow(t - 60.0, -0.1332047592);
    g = 288.1221695283 * std::pow(t - 60.0, -0.0755148492);
    b = 255.0;
  }
  Eigen::Vector3f c(static_cast<float>(std::clamp(r, 0.0, 255.0)), static_cast<float>(std::clamp(g, 0.0, 255.0)),
                    static_cast<float>(std::clamp(b, 0.0, 255.0)));
  return c / c.maxCoeff();
}

}  // namespace dtf

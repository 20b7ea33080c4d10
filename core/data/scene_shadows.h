// Hard cast shadows of a scene's objects for its main light (SceneLight::towardsLight): a point is
// in shadow when the ray from it toward the light hits a placed object. One BVH over every
// object's triangles in world coordinates is built per layout; the light is directional, so the
// shadows do not depend on the view and are computed once per scene, per vertex (the meshes are
// refined to kSceneMaxEdge, the table gridded in 1.5 cm cells).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/data/scene_layout.h"
#include "core/geometry/triangle_bvh.h"

namespace dtf {

class SceneShadowCaster {
 public:
  // The catalog and layout must outlive the caster.
  SceneShadowCaster(const SceneCatalog& catalog, const SceneLayout& layout);
  SceneShadowCaster(const SceneShadowCaster&) = delete;
  SceneShadowCaster& operator=(const SceneShadowCaster&) = delete;

  // Whether the ray from p (world) toward the main light (or along `direction`, unit, when
  // given) hits an object other than layout object `skipObject` (-1: none is skipped).
  bool occluded(const Eigen::Vector3d& p, int skipObject = -1, const Eigen::Vector3f* direction = nullptr) const;
  // The main light's share (1 lit, 0 shadowed) at each vertex of layout object k, from the other
  // objects; vertices facing away from the light get 1 (they have no direct light to lose).
  std::vector<float> objectLit(int k) const;
  // The same for a mesh given in world coordinates (the table), shadowed by every object. With
  // spacingM > 0 (the mesh's vertex spacing) each vertex averages four rays from the corners of
  // a square of that half-size in its tangent plane, so the shadow's edge is not a staircase of
  // the grid; with SceneLight::lightRadiusRad > 0 the four rays also aim at four points of the
  // light's disc (a penumbra).
  std::vector<float> worldMeshLit(const TriangleMesh& mesh, float spacingM = 0.0f) const;

 private:
  const SceneCatalog& catalog_;
  const SceneLayout& layout_;
  Eigen::Vector3f towardsLight_, discU_, discV_;  // the light, two directions across it
  float lightSpread_ = 0.0f;                       // tan(light radius) / sqrt(2)
  TriangleMesh soup_;       // every object's triangles, world coordinates
  std::vector<int> owner_;  // layout object of each soup triangle
  std::unique_ptr<TriangleBvh> bvh_;
};

// The main light's share at every vertex of every layout object and of the table mesh (world
// coordinates); both empty (everything lit) when the layout's light has castShadows off.
struct SceneShadowMaps {
  std::vector<std::vector<float>> objects;  // one per layout object, one value per model vertex
  std::vector<float> table;
};
// tableSpacingM: the table grid's cell size (worldMeshLit's spacingM).
SceneShadowMaps castSceneShadows(const SceneCatalog& catalog, const SceneLayout& layout, const TriangleMesh& table,
                                 float tableSpacingM = 0.0f);

}  // namespace dtf

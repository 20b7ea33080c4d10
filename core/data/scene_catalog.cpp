#include "core/data/scene_catalog.h"

#include "core/data/random.h"
#include "core/data/scene_distractor.h"
#include "core/data/scene_mesh_refine.h"

namespace dtf {

SceneModel sceneModelFromShape(const ShapeInstance& shape) {
  SceneModel m;
  m.name = shape.name;
  m.category = shape.category;
  m.mesh = refineMeshEdges(shape.mesh, kSceneMaxEdge);
  m.mesh.colors.clear();
  m.scaleM = shape.metricScale;
  m.sizeM = shape.metricSize;
  m.params = nlohmann::json::object();
  for (const auto& [name, value] : shape.params) m.params[name] = value;
  m.part = shape.part;
  for (int i = 0; i < static_cast<int>(shape.partNames.size()); ++i)
    if (shape.partNames[i] == "handle") m.handlePart = i;
  if (m.handlePart < 0) m.part = nullptr;
  measureSceneModel(m);
  return m;
}

namespace {

SceneModel distractorModel(const DistractorShape& d) {
  SceneModel m;
  m.name = d.name;
  m.category = Category::Distractor;
  m.mesh = refineMeshEdges(d.mesh, kSceneMaxEdge);
  // The clutter kinds' print (flat per cell, refined with the mesh) becomes their albedo.
  if (m.mesh.colors.size() == m.mesh.vertices.size()) m.vertexAlbedo = std::move(m.mesh.colors);
  m.mesh.colors.clear();
  m.scaleM = d.scaleM;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& v : d.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  m.sizeM = ((hi - lo) * static_cast<float>(d.scaleM)).cast<double>();
  m.params = {{"kind", distractorKindName(d.kind)}};
  measureSceneModel(m);
  return m;
}

// The clutter pool's stream, apart from the plain distractors'.
constexpr std::uint64_t kClutterPoolTag = 0xC1077E4;

}  // namespace

SceneCatalog makeSceneCatalog(const std::vector<ShapeInstance>& instances, int distractorCount, std::uint64_t seed,
                              int clutterCount) {
  SceneCatalog catalog;
  catalog.instances.reserve(instances.size());
  for (const auto& shape : instances) catalog.instances.push_back(sceneModelFromShape(shape));
  Rng rng(hashSeeds(seed, 0xD157AC7));
  for (int i = 0; i < distractorCount; ++i) catalog.distractors.push_back(distractorModel(sampleDistractor(rng, i)));
  Rng clutterRng(hashSeeds(seed, kClutterPoolTag));
  for (int i = 0; i < clutterCount; ++i)
    catalog.distractors.push_back(distractorModel(sampleClutterDistractor(clutterRng, i)));
  return catalog;
}

void addScannedModels(SceneCatalog& catalog, ScannedModels scans) {
  for (auto& m : scans.instances) catalog.instances.push_back(std::move(m));
  for (auto& m : scans.distractors) catalog.distractors.push_back(std::move(m));
}

}  // namespace dtf

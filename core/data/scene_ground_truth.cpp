#include "core/data/scene_ground_truth.h"

#include <cmath>

namespace dtf {

ObjectPose objectPoseInCamera(const SceneCatalog& catalog, const SceneObject& object, const SceneView& view) {
  ObjectPose pose;
  pose.R = view.worldToCameraR * objectToWorldRotation(object);
  pose.t = view.worldToCameraR * object.positionM + view.worldToCameraT;
  pose.size = sceneModel(catalog, object).sizeM;
  return pose;
}

SceneGroundTruth sceneGroundTruth(const SceneCatalog& catalog, const SceneLayout& layout, const SceneView& view,
                                  const SceneFrameImages& images, const SceneGroundTruthOptions& options) {
  SceneGroundTruth gt;
  std::vector<int> pixels(256, 0), handlePixels(256, 0);
  std::vector<const SceneModel*> byId(256, nullptr);
  for (const auto& o : layout.objects) byId[o.instanceId] = &sceneModel(catalog, o);
  for (int v = 0; v < images.instanceId.rows; ++v)
    for (int u = 0; u < images.instanceId.cols; ++u) {
      const int id = images.instanceId.at<std::uint8_t>(v, u);
      if (id == 255) continue;
      ++pixels[id];
      const SceneModel* m = byId[id];
      if (m && m->part && m->handlePart >= 0) {
        const cv::Vec3f c = images.coord.at<cv::Vec3f>(v, u);
        if (std::isfinite(c[0]) && m->part(Eigen::Vector3f(c[0], c[1], c[2])) == m->handlePart) ++handlePixels[id];
      }
    }
  for (const auto& o : layout.objects) {
    const SceneModel& m = sceneModel(catalog, o);
    gt.meta.push_back({o.instanceId, m.category, m.name, ""});
    if (o.distractor || pixels[o.instanceId] < options.minVisiblePixels) continue;
    GtObject g;
    g.category = m.category;
    g.pose = objectPoseInCamera(catalog, o, view);
    g.handleVisible = m.category == Category::Mug ? handlePixels[o.instanceId] >= options.minHandlePixels : true;
    g.instanceId = o.instanceId;
    g.model = m.name;
    g.params = m.params;
    gt.objects.push_back(std::move(g));
  }
  return gt;
}

}  // namespace dtf

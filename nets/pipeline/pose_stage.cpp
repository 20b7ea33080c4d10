#include "nets/pipeline/pose_stage.h"


#include "core/common/error.h"
#include "core/io/gltf_export.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "nets/pipeline/box_overlay.h"

namespace dtf::nets {

nlohmann::json poseObjectJson(const PipelineObject& o) {
  nlohmann::json R = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R.push_back(o.pose.R(r, c));
  nlohmann::json j{{"category", categoryName(o.category)},
                   {"score", o.score},
                   {"R", R},
                   {"t", {o.pose.t.x(), o.pose.t.y(), o.pose.t.z()}},
                   {"size", {o.pose.size.x(), o.pose.size.y(), o.pose.size.z()}}};
  // The category check replaced the detector's category: keep what the detector said.
  if (o.detectedCategory != o.category) j["detected_category"] = categoryName(o.detectedCategory);
  // The score is the detector's weighted by the point classifier: keep the detector's too.
  if (o.score != o.detectorScore) j["detector_score"] = o.detectorScore;
  if (o.pointProbabilities) {
    nlohmann::json p = nlohmann::json::object();
    for (size_t k = 0; k < kCategories.size(); ++k) p[categoryName(kCategories[k])] = (*o.pointProbabilities)[k];
    p["distractor"] = (*o.pointProbabilities)[kDistractorClass];
    j["point_probabilities"] = p;
  }
  return j;
}

PoseStage::PoseStage(PoseNetwork& pose, FieldModel& field, PipelineOptions options, std::filesystem::path meshesDir,
                     std::filesystem::path boxesPng)
    : pose_(pose), field_(field), options_(std::move(options)), meshesDir_(std::move(meshesDir)), boxesPng_(std::move(boxesPng)) {
  if (!meshesDir_.empty()) options_.meshes = true;
}

void PoseStage::run(const RgbdFrame& frame, const std::vector<Detection>& detections, nlohmann::json& objects,
                    const std::string& resultPath) {
  PipelineResult res = estimateObjects(pose_, field_, frame, detections, options_);
  timing_ = res.timing;
  const std::string stem = std::filesystem::path(resultPath).stem().string();
  if (!meshesDir_.empty()) std::filesystem::create_directories(meshesDir_);
  for (const PipelineDrop& d : res.dropped) objects[d.detection]["dropped"] = d.reason;
  for (const PipelineObject& o : res.objects) {
    nlohmann::json& j = objects[o.detection];
    // Named: items() of a temporary would iterate a destroyed object (a crash seen in `dtf detect`).
    const nlohmann::json pose = poseObjectJson(o);
    for (auto it = pose.begin(); it != pose.end(); ++it) j[it.key()] = it.value();
    j["code"] = o.deformCode;
    j["pose_points"] = o.points;
    j["refine_iterations"] = options_.refineIterations;
    j["pose_subsets"] = options_.poseSubsets;
    if (!meshesDir_.empty()) {
      GltfScene scene;
      scene.frame = GltfFrame::OpenCvCamera;
      const Eigen::Matrix4d placed = similarityTransform(o.pose);
      if (!o.mesh.empty()) scene.nodes.push_back({categoryName(o.category) + " mesh", placed, o.mesh});
      scene.nodes.push_back({categoryName(o.category) + " box", placed,
                             boxEdgeLines(o.pose.size / o.pose.scale(), Eigen::Vector3f(1, 0, 0))});
      const std::string file = stem + "_object_" + std::to_string(o.detection) + ".glb";
      exportGltf(meshesDir_ / file, scene);
      j["mesh"] = (meshesDir_ / file).string();
      j["mesh_triangles"] = o.mesh.triangles.size();
    }
  }
  if (!boxesPng_.empty()) {
    std::vector<GtObject> truth;
    const std::filesystem::path gt = frame.prefix + "_gt.json";
    if (frame.gt) truth = *frame.gt;
    else if (std::filesystem::exists(gt)) truth = readGtFile(gt);
    writePngAtomically(boxesPng_, drawPoseBoxes(frame.colorBgr, frame.intrinsics, res.objects, truth));
  }
}

}  // namespace dtf::nets

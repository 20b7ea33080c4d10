// The pose stage of `dtf detect`: after the detector, each object gets "R" (9 numbers, row-major,
// object to camera), "t" (metres), "size" (full box extents, metres) in the `dtf metrics` object
// format, "code" (v after refinement), "pose_points" (the depth points it used), and with a
// meshes folder "mesh" (a .glb per object: its field mesh and box placed at its pose in the
// OpenCV camera frame). An object without enough depth gets "dropped": the reason, and no pose.
#pragma once
#include <filesystem>
#include <string>

#include "nets/pipeline/estimator.h"
#include "nets/pipeline/stage.h"

namespace dtf::nets {

class PoseStage : public DetectionStage {
 public:
  // boxesPng: also draw predicted (red) and, when PREFIX_gt.json exists, true (green) boxes there.
  PoseStage(PoseNetwork& pose, FieldModel& field, PipelineOptions options, std::filesystem::path meshesDir = {},
            std::filesystem::path boxesPng = {});
  std::string name() const override { return "pose"; }
  void run(const RgbdFrame& frame, const std::vector<Detection>& detections, nlohmann::json& objects,
           const std::string& resultPath) override;
  const PipelineTiming& lastTiming() const { return timing_; }

 private:
  PoseNetwork& pose_;
  FieldModel& field_;
  PipelineOptions options_;
  std::filesystem::path meshesDir_, boxesPng_;
  PipelineTiming timing_;
};

// The JSON of one estimated object's pose (R row-major, t, size, score, category).
nlohmann::json poseObjectJson(const PipelineObject& object);

}  // namespace dtf::nets

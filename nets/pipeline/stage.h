// What runs after the detector on the same frame: `dtf detect` (and the full-pipeline evaluation)
// hand every stage the frame, the detections and the objects' JSON, and a stage adds its fields
// to each object (the pose stage: "pose", "size", "mesh"). The detector itself knows no stage.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"
#include "nets/detector/model.h"

namespace dtf::nets {

class DetectionStage {
 public:
  virtual ~DetectionStage() = default;
  virtual std::string name() const = 0;
  // objects[i] is the JSON object of detections[i]; resultPath is the RESULT.json being written
  // (a stage may write files beside it, named after it).
  virtual void run(const RgbdFrame& frame, const std::vector<Detection>& detections, nlohmann::json& objects,
                   const std::string& resultPath) = 0;
};

}  // namespace dtf::nets

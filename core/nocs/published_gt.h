// The published ground truth of CAMERA25 val and REAL275 test (the NOCS `gts/` pickles), as the
// JSON file scripts/nocs_gts_to_json.py writes from them (docs/DATA.md):
//   {"format": "dtf-nocs-gts", "version": 1,
//    "frames": {"real/test/scene_1/0000": [{"class_id": 6, "bbox": [y1, x1, y2, x2],
//                                           "sRT": [16 numbers, row-major], "scales": [x, y, z],
//                                           "handle_visible": true}, ...], ...}}
// Camera frame: the NOCS code back-projects with x and y negated, fits, and then premultiplies the
// fit by diag(-1, -1, 1) ("from camera world to computer vision frame", z_180_RT in its align()),
// so the published gt_RTs are already in OpenCV's frame, ours (docs/PROTOCOL.md section 2): they
// are taken as they are, in metres, scale = box diagonal, and `scales` are the canonical extents.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"

namespace dtf {

struct PublishedGtObject {
  Category category = Category::Bottle;  // gt_class_ids (1..6)
  Eigen::Vector4i bbox = Eigen::Vector4i::Zero();  // gt_bboxes: y1, x1, y2, x2 (pixels; y2, x2 exclusive as in the NOCS code)
  Eigen::Matrix4d sRT = Eigen::Matrix4d::Identity();  // gt_RTs: canonical (diagonal 1) -> camera, metres
  Eigen::Vector3d scales = Eigen::Vector3d::Ones();   // gt_scales: canonical box extents
  bool handleVisible = true;                          // gt_handle_visibility (mugs; 1 for the others)

  // R, t and metric size (= s * scales) in ObjectPose's terms.
  ObjectPose pose() const { return poseFromSimilarity(sRT, scales); }
};

class PublishedGtTable {
 public:
  PublishedGtTable() = default;
  PublishedGtTable(std::filesystem::path file, std::map<std::string, std::vector<PublishedGtObject>> frames)
      : file_(std::move(file)), frames_(std::move(frames)) {}

  // The objects of frame `frameId` ("real/test/scene_1/0000", NocsFrameRef::id); nullptr when the
  // table does not hold the frame.
  const std::vector<PublishedGtObject>* find(const std::string& frameId) const;
  size_t frameCount() const { return frames_.size(); }
  const std::filesystem::path& file() const { return file_; }
  const std::map<std::string, std::vector<PublishedGtObject>>& frames() const { return frames_; }

 private:
  std::filesystem::path file_;
  std::map<std::string, std::vector<PublishedGtObject>> frames_;
};

// Throws InputError naming the file (and the frame and object) for unreadable JSON, another format
// or version, a class id outside 1..6, a bbox/sRT/scales of the wrong length, a non-finite number,
// or an sRT whose 3x3 part is not a positive multiple of a rotation.
PublishedGtTable readPublishedGtTable(const std::filesystem::path& file);

}  // namespace dtf

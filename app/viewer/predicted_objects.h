// What Detect gives the viewer: each object's category, score, pose, size, deformation code and
// mesh, and, where the frame has ground truth, how it compares (the box it matches, 3D IoU,
// rotation and translation error). CPU only, so selection and matching are testable headless.
#pragma once
#include <vector>

#include "app/viewer/frame_scene.h"
#include "core/geometry/object_pose.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf::viewer {

struct PredictedObject {
  Category category = Category::Bottle;
  Category detectedCategory = Category::Bottle;  // the detector's, before the pipeline's checks renamed it
  float score = 0;          // the detector's, times the point classifier's probability of the category
  float detectorScore = 0;  // the heatmap peak's alone
  // The point classifier's probability of the category and of "a distractor" (-1: it did not run).
  float pointProbability = -1, distractorProbability = -1;
  ObjectPose pose;
  std::vector<float> deformCode;  // v (the editor starts from it)
  TriangleMesh mesh;              // canonical (diagonal 1), placed with similarityTransform(pose)
  bool meshPending = false;       // the viewer meshes it after the boxes are on screen
  int points = 0;                 // observed depth points under the mask
  // The ground-truth object of the same category with the highest 3D IoU (-1: none overlaps).
  int groundTruth = -1;
  double iou = 0, rotationErrorDeg = 0, translationErrorCm = 0;
};

// Greedy one-to-one matching, highest score first, by exact 3D IoU (with the symmetric y sweep
// for symmetric categories) among the same category, as the benchmark matches.
void matchToGroundTruth(std::vector<PredictedObject>& predictions, const std::vector<SceneObject>& groundTruth);

}  // namespace dtf::viewer

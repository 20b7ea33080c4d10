// One opened frame as the viewer shows it: the RGB-D frame, its back-projected coloured point
// cloud, and its ground-truth objects with their canonical meshes (the data set's instance meshes
// from DIR/instances/<split>/<model>.ply when the frame sits in a `dtf synth` layout). CPU only,
// so it can be built and tested without a GL context.
#pragma once
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/io/nocs_frame_reader.h"
#include "core/io/rgbd_frame.h"

namespace dtf::viewer {

struct SceneObject {
  Category category = Category::Bottle;
  ObjectPose pose;
  int instanceId = -1;
  std::string model;
  TriangleMesh mesh;  // canonical (diagonal 1); empty when no instance mesh was found
};

struct FrameScene {
  RgbdFrame frame;
  PointCloud cloud;                    // camera frame, metres, colours 0..1
  std::vector<SceneObject> groundTruth;
  float depthMinM = 0, depthMaxM = 0;  // 1st..99th percentile of the valid depth readings
};

// How the viewer reads a frame unless told otherwise: annotations when they are there, a bare
// capture (colour, depth, camera) otherwise.
FrameReadOptions viewerReadOptions();

// Reads the frame (core/io) as `read` says, back-projects every `pointStride`-th pixel of each row
// and column. A frame without gt.json has no ground-truth objects. Throws InputError naming the
// file on bad input (see readNocsFrame).
FrameScene loadFrameScene(const std::string& prefix, const FrameReadOptions& read, int pointStride = 1);
inline FrameScene loadFrameScene(const std::string& prefix, int pointStride = 1) {
  return loadFrameScene(prefix, viewerReadOptions(), pointStride);
}

// DIR/instances/<split>/<model>.ply for a frame at DIR/scenes/<split>/NNNN, any split; empty
// when there is none.
std::string findInstanceMesh(const std::string& prefix, const std::string& model);

}  // namespace dtf::viewer

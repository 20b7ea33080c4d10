// Small trees in the published NOCS layouts (the real downloads are not reachable here), written
// from frames of `dtf synth` (the shipped assets/demo/clean frames or any other data set), so that
// the ground truth of every object is known exactly:
//   CAMERA: ROOT/camera/<split>/<folder>/NNNN_{color,coord,mask,depth}.png + NNNN_meta.txt (4 fields,
//           with the category's ShapeNet synset) and ROOT/camera_full_depths/<split>/<folder>/
//           NNNN_composed.png (16-bit mm); the frame's own _depth.png is all holes, as CAMERA's
//           object-only depth is not what a reader must use.
//   REAL:   ROOT/real/<split>/<scene>/NNNN_{color,coord,depth,mask}.png + NNNN_meta.txt (3 fields).
// Masks are written as 3-channel PNGs with the ids in channel 2 (OpenCV order) and zeros in the
// other two, so a reader that takes another channel finds no objects.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"
#include "core/nocs/nocs_frames.h"

namespace dtf::test {

// The ShapeNet synset CAMERA25's meta.txt gives each category ("02876657" for bottle, ...), and a
// made-up one for distractors.
const std::string& nocsSynset(Category c);

// The prefixes of the shipped demo frames written by `dtf synth` (assets/demo/clean/000N, CAMERA25
// intrinsics, with gt.json).
std::vector<std::string> demoFramePrefixes();

// Re-expresses the frame at `sourcePrefix` (NOCS layout of `dtf synth`, read with readNocsFrame)
// as published CAMERA frame ROOT/camera/<split>/<folder>/<frame>; returns its reference as
// listNocsSplitFrames gives it. Colour and coord files are copied byte for byte.
NocsFrameRef writeCameraStyleFrame(const std::string& sourcePrefix, const std::filesystem::path& root,
                                   const std::string& split, const std::string& folder, const std::string& frame);

// The same as a REAL frame ROOT/real/<split>/<scene>/<frame>.
NocsFrameRef writeRealStyleFrame(const std::string& sourcePrefix, const std::filesystem::path& root,
                                 const std::string& split, const std::string& scene, const std::string& frame);

// Canonical extents (size / |size|) of every model in the gt.json of the given frames, as the
// instance models' boxes would give them.
CanonicalExtentsLookup extentsFromGt(const std::vector<std::string>& sourcePrefixes);

}  // namespace dtf::test

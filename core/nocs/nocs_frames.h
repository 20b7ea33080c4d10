// One published NOCS frame (CAMERA25 or REAL275, the layout of the NOCS README) listed and read
// into the project's RgbdFrame, with its ground truth: the published poses (gts) where the table
// has the frame, otherwise derived as the literature does (Umeyama + RANSAC from coord and depth,
// sizes from the instance model's extents).
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"
#include "core/nocs/nocs_splits.h"
#include "core/nocs/published_gt.h"

namespace dtf {

struct NocsFrameRef {
  std::string id;                   // "camera/val/00000/0000", "real/test/scene_1/0000": unique, sorts in frame order
  std::filesystem::path prefix;     // ROOT/camera/val/00000/0000 (colour, coord, mask, meta beside it)
  std::filesystem::path depthFile;  // CAMERA: ROOT/camera_full_depths/val/00000/0000_composed.png; REAL: prefix_depth.png
  NocsSource source = NocsSource::Camera;
};

// Every frame of the split, sorted by id; listing only (no image read: one directory_iterator per
// folder, so 275,000 CAMERA frames list in seconds). Throws InputError when the split's folder is
// missing.
std::vector<NocsFrameRef> listNocsSplitFrames(const std::filesystem::path& root, const NocsSplit& split);

// What the frame reader needs to know of the instance models: the canonical (diagonal-1) extents
// of a model by its meta.txt name (REAL: model_name; CAMERA: model_id), nullopt when unknown.
using CanonicalExtentsLookup = std::function<std::optional<Eigen::Vector3d>(const std::string& model)>;

// An object needs this many pixels with a coord value and a depth reading for a derived pose: the
// generator's minimum of visible pixels for a gt entry (SceneGroundTruthOptions::minVisiblePixels),
// so that a `dtf synth` frame re-expressed in a published layout keeps every object it had.
constexpr int kMinDerivedPosePixels = 32;

struct NocsFrameResult {
  RgbdFrame frame;                    // colour, depth (mm, the composed depth for CAMERA), mask (1 channel), coord, meta, gt filled
  // Per object: "instance 3 (mug, model mug_brown): 12 of 40 pixels have ..., no pose" etc. (the
  // caller prefixes the frame's id). An object of the six categories gets either a gt entry or a
  // warning, never neither; distractors (class 0) get neither.
  std::vector<std::string> warnings;
};

// Reads one published frame and derives its ground truth (published gts when `published` has the
// frame, else Umeyama + RANSAC from coord and depth with sizes from the model extents). Poses are
// in the published canonical frame (the coord map's; the project's too while categoryTurn of
// nocs_models.h is the identity). Throws InputError naming the file for a
// broken frame (the caller skips it): a missing or unreadable colour/depth/mask/coord/meta file
// (CAMERA: the composed depth), images of different sizes or not 640x480, a mask id with no line
// in meta.txt. A meta id without mask pixels is allowed, as in the published CAMERA25 frames whose
// meta.txt lists fully occluded objects: an object of the six categories gets a warning then.
NocsFrameResult readPublishedNocsFrame(const NocsFrameRef& ref, const CanonicalExtentsLookup& extents,
                                       const PublishedGtTable* published);

}  // namespace dtf

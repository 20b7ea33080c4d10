// The four published NOCS splits (CAMERA25 train/val, REAL275 train/test): where each lies under
// the root a user unpacks the downloads into (the NOCS README layout) and where `dtf prepare nocs`
// puts it in the project's own data set layout (OUT/<outSet>/scenes/<outSplit>/...).
#pragma once
#include <string>
#include <vector>

#include "core/data/instance_set.h"

namespace dtf {

enum class NocsSource { Camera, Real };

// "camera" or "real".
const std::string& nocsSourceName(NocsSource source);

// One published split and where the project puts it (project data set = OUT/<source>/...):
struct NocsSplit {
  std::string name;          // "camera_train", "camera_val", "real_train", "real_test"
  NocsSource source;
  std::string frameFolder;   // relative to the root: "camera/train", "camera/val", "real/train", "real/test"
  std::string modelFolder;   // "obj_models/train", "obj_models/val", "obj_models/real_train", "obj_models/real_test"
  std::string outSet;        // "camera" or "real": OUT/<outSet> is a project data set
  Split outSplit;            // Split::Train for *_train, Split::Test for camera_val and real_test (unseen instances)
  // CAMERA only: the composed depths' folder ("camera_full_depths/train", ".../val"); empty for REAL,
  // whose depth lies beside the other files of the frame.
  std::string depthFolder;
  // The published frame count (NOCS README), for progress estimates and the docs; a fixture has fewer.
  int publishedFrames = 0;
};

// The four, in that order.
const std::vector<NocsSplit>& nocsSplits();
// Their names, in that order.
std::vector<std::string> nocsSplitNames();

// Throws InputError("--splits", ...) listing the names when `name` is none of them.
const NocsSplit& nocsSplitByName(const std::string& name);

}  // namespace dtf

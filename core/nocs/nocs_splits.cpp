#include "core/nocs/nocs_splits.h"

#include "core/common/error.h"

namespace dtf {

const std::string& nocsSourceName(NocsSource source) {
  static const std::string camera = "camera", real = "real";
  return source == NocsSource::Camera ? camera : real;
}

const std::vector<NocsSplit>& nocsSplits() {
  // camera_val and real_test hold instances that the training splits do not: the project's test
  // split (unseen instances), as the NOCS paper evaluates on them.
  static const std::vector<NocsSplit> splits = {
      {"camera_train", NocsSource::Camera, "camera/train", "obj_models/train", "camera", Split::Train,
       "camera_full_depths/train", 275000},
      {"camera_val", NocsSource::Camera, "camera/val", "obj_models/val", "camera", Split::Test,
       "camera_full_depths/val", 25000},
      {"real_train", NocsSource::Real, "real/train", "obj_models/real_train", "real", Split::Train, "", 4300},
      {"real_test", NocsSource::Real, "real/test", "obj_models/real_test", "real", Split::Test, "", 2750},
  };
  return splits;
}

std::vector<std::string> nocsSplitNames() {
  std::vector<std::string> names;
  for (const NocsSplit& s : nocsSplits()) names.push_back(s.name);
  return names;
}

const NocsSplit& nocsSplitByName(const std::string& name) {
  std::string names;
  for (const NocsSplit& s : nocsSplits()) {
    if (s.name == name) return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError("--splits", "unknown split \"" + name + "\" (the published splits are " + names + ")");
}

}  // namespace dtf

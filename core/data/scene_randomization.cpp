#include "core/data/scene_randomization.h"

#include <sstream>

#include "core/common/error.h"

namespace dtf {

SceneRandomization parseSceneRandomization(const std::string& list, const std::string& where) {
  SceneRandomization r;
  std::stringstream in(list);
  std::string part;
  bool any = false;
  while (std::getline(in, part, ',')) {
    any = true;
    if (part == "appearance") r.appearance = true;
    else if (part == "room") r.room = true;
    else if (part == "clutter") r.clutter = true;
    else if (part == "camera") r.camera = true;
    else if (part == "all") r.appearance = r.room = r.clutter = r.camera = true;
    else if (part == "none") {}
    else
      throw InputError(where, "unknown randomisation part '" + part +
                                  "' (appearance, room, clutter, camera, all or none, comma separated)");
  }
  if (!any) throw InputError(where, "empty list (appearance, room, clutter, camera, all or none)");
  return r;
}

std::string sceneRandomizationName(const SceneRandomization& r) {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!out.empty()) out += ",";
    out += name;
  };
  add(r.appearance, "appearance");
  add(r.room, "room");
  add(r.clutter, "clutter");
  add(r.camera, "camera");
  return out.empty() ? "none" : out;
}

}  // namespace dtf

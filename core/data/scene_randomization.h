// Which parts of the sim-to-real randomisation a data set is generated with. Each part is off by
// default, so `dtf synth` without --randomize writes exactly the frames it always wrote (the
// procedural test and validation splits stay the same frames); each part draws its random numbers
// from its own stream (hashSeeds of the scene or view seed and the part's tag), so switching one
// on does not move any other draw.
//   appearance  printed labels with text-like marks and logos, glazes, brushed metal, glossy
//               plastic; several coloured lights (colour temperature), hard cast shadows,
//               stronger highlights
//   room        walls, cupboards, counters and floors of many kinds behind and under the table,
//               table tops other than wood
//   clutter     flat boards and papers (marker-board patterns), books, keyboards, the scanned
//               clutter of the --scans folder, objects touching and occluding each other
//   camera      exposure, white balance, defocus and motion blur, sensor noise, JPEG,
//               vignetting (on top of the sensor style)
#pragma once
#include <string>

namespace dtf {

struct SceneRandomization {
  bool appearance = false;
  bool room = false;
  bool clutter = false;
  bool camera = false;

  bool any() const { return appearance || room || clutter || camera; }
};

// "appearance,room,clutter,camera", "all" or "none" (any order, comma separated); throws
// InputError naming `where` for an unknown part.
SceneRandomization parseSceneRandomization(const std::string& list, const std::string& where);
// The canonical spelling: "none", or the parts that are on, comma separated, in the order above.
std::string sceneRandomizationName(const SceneRandomization& randomization);

}  // namespace dtf

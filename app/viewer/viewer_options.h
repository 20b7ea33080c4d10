// What the command line asks of dtf-viewer (main.cpp parses it with CLI11).
#pragma once
#include <string>
#include <vector>

namespace dtf::viewer {

struct ViewerOptions {
  bool headless = false;        // offscreen context, no window (also chosen when no display exists)
  std::string screenshotPath;   // written after the last frame
  int width = 1280, height = 800;
  int frames = 0;               // quit after this many frames; 0: when the window closes
  std::string framePrefix;      // a NOCS-layout frame prefix, a folder of frames or a data set root
  bool noDemo = false;          // start empty instead of opening the bundled demo
  int select = -1;              // ground-truth object to select after opening
  std::vector<std::string> panels;  // panels to show ("scene", "frame", "image", "objects", "help", "editor", "interp", "export"); empty: defaults
  std::string imageMode;        // "color" or "depth"
  bool detect = false;          // run Detect on the opened frame before the first frame is drawn
  int refine = 0;               // refinement iterations for Detect
  std::string interp;           // "A,B[,T]": start an interpolation (interpolation.h's endpoint names)
  std::string edit;             // "object:K" or a category: open the code editor on it
  std::string view;             // "scene" or "shape"
  bool offsets = false;         // the interpolation shows offset glyphs
  float sliceZ = -1.f;          // >= -0.55: the interpolation shows the SDF slice at this z
  bool bench = false;           // print frame, re-mesh and Detect timings (median) and quit
  std::string assets;           // models from this assets folder (detector/, pose/, field/); empty: found like the demo
  std::string detector;         // this detector model folder instead of the assets' detector/ (e.g. assets/detector_v5)
  std::string pose;             // this pose model folder instead of the assets' pose/ (e.g. assets/pose_v3)
};

// "1280x800" -> width, height; throws std::invalid_argument otherwise.
void parseSize(const std::string& text, int* width, int* height);

}  // namespace dtf::viewer

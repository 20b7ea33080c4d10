// What the command line asks of dtf-viewer (addViewerOptions registers it with CLI11; main.cpp parses).
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/io/capture_files.h"
#include "nets/pipeline/settings.h"

namespace dtf::viewer {

struct ViewerOptions {
  bool headless = false;        // offscreen context, no window (also chosen when no display exists)
  std::string screenshotPath;   // written after the last frame
  int width = 1280, height = 800;
  int frames = 0;               // quit after this many frames; 0: when the window closes
  std::string framePrefix;      // a NOCS-layout frame prefix, a folder of frames or a data set root
  // --color FILE --depth FILE (one frame, instead of framePrefix), --intrinsics, --depth-scale.
  CaptureSpec capture;
  bool noDemo = false;          // start empty instead of opening the bundled demo
  int select = -1;              // ground-truth object to select after opening
  std::vector<std::string> panels;  // panels to show ("scene", "frame", "image", "objects", "help", "editor", "interp", "export", "browser"); empty: defaults
  std::string browse;           // open the file browser on this folder (a frame or a file: its folder, it selected)
  std::string imageMode;        // "color" or "depth"
  bool detect = false;          // run Detect on the opened frame before the first frame is drawn
  std::string interp;           // "A,B[,T]": start an interpolation (interpolation.h's endpoint names)
  std::string edit;             // "object:K" or a category: open the code editor on it
  // Scripted shape edits (edit_script.h), one history entry each, after --edit / --interp; then
  // `undo` of them undone: slider drags and ctrl-Z for headless pictures and tests.
  std::vector<std::string> editSteps;
  int undo = 0;
  std::string view;             // "scene" or "shape"
  std::string mesh;             // a user's mesh file to open in the shape view (user_mesh.h)
  std::string meshCategory;     // with mesh: its category ("": from the file name, else mug)
  std::string meshUp = "y";     // with mesh: "y" or "z", the file's up axis
  bool offsets = false;         // the interpolation shows offset glyphs
  float sliceZ = -1.f;          // >= -0.55: the interpolation shows the SDF slice at this z
  bool bench = false;           // print frame, re-mesh and Detect timings (median) and quit
  // Camera, UI scale and screenshots (camera_json.h, screenshot.h): a camera as a JSON file or
  // inline JSON; the UI scale (0: the monitor's content scale); how the screenshot is taken.
  std::string camera;
  float uiScale = 0.f;
  std::string screenshotScope = "full";
  bool transparent = false;
  int supersample = 1;
  // For tests that drive the window: the state as JSON after every frame that changed it
  // (state_report.h), and a sleep each frame that stands for a slow machine.
  std::string stateOut;
  int frameSleepMs = 0;
  std::string assets;           // models from this assets folder (detector/, pose/, field/); empty: found like the demo
  // What Detect runs with, as in `dtf detect` (app/options/pipeline_flags.h): refineIterations is
  // the refine slider's start. A model folder given here replaces the assets' one (e.g.
  // assets/detector_v5); empty ones are the assets'.
  nets::PipelineSettings pipeline;
  std::string size = "1280x800";  // --size as given; parseSize turns it into width, height
};

// The viewer's command line into `options`.
void addViewerOptions(CLI::App& app, ViewerOptions& options);

// "1280x800" -> width, height; throws std::invalid_argument otherwise.
void parseSize(const std::string& text, int* width, int* height);

// Reads --camera (a file or inline JSON) to check it; throws std::invalid_argument naming the
// file or "--camera" and what is wrong, so that main exits 2 before a window opens.
void checkCameraOption(const ViewerOptions& options);

}  // namespace dtf::viewer

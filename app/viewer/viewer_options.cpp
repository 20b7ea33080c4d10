#include "app/viewer/viewer_options.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "app/options/capture_flags.h"
#include "app/viewer/camera_json.h"
#include "app/options/pipeline_flags.h"

namespace dtf::viewer {

void addViewerOptions(CLI::App& app, ViewerOptions& options) {
  app.add_flag("--headless", options.headless, "Render offscreen (EGL, OSMesa fallback); no window");
  app.add_option("--screenshot", options.screenshotPath, "Write the last frame to this PNG");
  options.size = std::to_string(options.width) + "x" + std::to_string(options.height);
  app.add_option("--size", options.size, "Window or picture size, WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--frames", options.frames,
                 "Quit after N rendered frames with status 0 (0: run until closed; headless: 3, enough to lay the panels out)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--frame,input", options.framePrefix,
                 "A NOCS-layout frame prefix (DIR/scenes/test/0000), a folder of frames or a data set root; "
                 "default: the bundled demo");
  options::addCaptureFlags(&app, options.capture);
  app.add_flag("--no-demo", options.noDemo, "Start empty instead of opening the bundled demo");
  app.add_option("--select", options.select,
                 "Select object K after opening: with --detect the K-th detection in score order, else ground-truth "
                 "object K (none when not given)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--panel", options.panels,
                 "Show only these panels: scene, frame, image, objects, help, editor, interp, export, browser, history")
      ->check(CLI::IsMember({"scene", "frame", "image", "objects", "help", "editor", "interp", "export", "browser", "history"}));
  app.add_option("--browse", options.browse, "Open the file browser (File > Open...) on this folder (a frame or file: on its folder, with it selected)");
  app.add_flag("--detect", options.detect, "Run Detect (the full pipeline) on the opened frame first");
  app.add_option("--interp", options.interp,
                 "A,B[,T]: interpolate between two codes (a category, a training instance such as mug_0003, "
                 "object:K after --detect, or mesh: the fit of --mesh) at T (default 0.5)");
  app.add_flag("--offsets", options.offsets, "With --interp: draw the offset glyphs p -> p + o");
  app.add_option("--slice", options.sliceZ, "With --interp: draw the SDF on the plane z = Z (canonical frame)")
      ->check(CLI::Range(-0.55f, 0.55f));
  app.add_option("--edit", options.edit, "Open the code editor on object:K (after --detect) or a category's template");
  app.add_option("--edit-steps", options.editSteps,
                 "After --edit / --interp: edits as the panels make them, one undo entry each, comma-separated: "
                 "pcK=V (PCA slider K, from 1), vI=V (raw value I), template=CATEGORY, reset, t=V, speed=V")
      ->delimiter(',');
  app.add_option("--undo", options.undo, "Then undo this many of them (the History panel shows the rest to redo)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--mesh", options.mesh,
                 "Open a mesh of your own (.obj .ply .glb .gltf) in the shape view and fit the field's code to it "
                 "(headless: the fit finishes before the first frame)");
  app.add_option("--mesh-category", options.meshCategory,
                 "With --mesh: the category whose template the fit deforms (default: the one the file name "
                 "names, else mug)")
      ->check(CLI::IsMember({"bottle", "bowl", "camera", "can", "laptop", "mug"}));
  app.add_option("--mesh-up", options.meshUp, "With --mesh: the file's up axis, y or z")
      ->check(CLI::IsMember({"y", "z"}))
      ->capture_default_str();
  app.add_option("--view", options.view, "3D view: scene or shape")->check(CLI::IsMember({"scene", "shape"}));
  app.add_flag("--bench", options.bench, "Print the viewer's timings (frame, slider re-mesh, Detect) and quit");
  app.add_option("--state-out", options.stateOut,
                 "Write the viewer's state (open frame, selection, detections, code, cameras) as JSON to this file "
                 "after every frame that changed it (for tests that drive the window)");
  app.add_option("--frame-sleep-ms", options.frameSleepMs,
                 "Sleep this long after every frame, as on a slow machine (input must still hold)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  app.add_option("--camera", options.camera,
                 "Start at this camera: a JSON file or inline JSON as ctrl-C copies it, e.g. "
                 "'{\"view\":\"scene\",\"target\":[0,0,1],\"distance\":2.4,\"yaw_deg\":40,\"pitch_deg\":25}' "
                 "(view: scene or shape; --view still picks the view shown)");
  app.add_option("--ui-scale", options.uiScale,
                 "Scale of the panels and their font (0: the monitor's content scale, 1 on a 96 dpi screen)")
      ->check(CLI::Validator(
          [](std::string& s) {
            const float v = std::strtof(s.c_str(), nullptr);
            return v == 0.f || (v >= 0.5f && v <= 4.f) ? std::string() : "expected 0 (the monitor's) or 0.5 .. 4";
          },
          "0 or 0.5..4"))
      ->capture_default_str();
  app.add_option("--screenshot-scope", options.screenshotScope,
                 "Screenshots of the whole window (full) or of the 3D view without the panels (view)")
      ->check(CLI::IsMember({"full", "view"}))
      ->capture_default_str();
  app.add_flag("--transparent", options.transparent,
               "Screenshots on a transparent background (RGBA PNG, alpha 0 where nothing is drawn)");
  app.add_option("--supersample", options.supersample,
                 "Screenshots draw the 3D view at N times the size and average it down (1: off)")
      ->check(CLI::IsMember({1, 2, 4}))
      ->capture_default_str();
  app.add_option("--assets", options.assets,
                 "Take the models from this folder (detector/, pose/, field/model, field/field.dtfw, classifier/); "
                 "default: the assets folder found beside the program or the working folder");
  // Detect's models and options, named as in `dtf detect`. The folders stay empty unless given:
  // then they come from --assets (ViewerApp).
  options::addModelFolderFlags(&app, options.pipeline, "--assets");
  app.get_option("--detector")->description(app.get_option("--detector")->get_description() +
                                            "; e.g. assets/detector_v5, the slower, more accurate one");
  app.get_option("--pose")->description(app.get_option("--pose")->get_description() +
                                        "; e.g. assets/pose_v3, the paper's heads on [f, g, v]");
  options::addPipelineFlags(&app, options.pipeline);
  // The refine slider's range instead of the shared "non-negative".
  CLI::Option* refine = app.get_option("--refine");
  refine->get_validator(0)->active(false);
  refine->description("Refinement iterations for Detect (the refine slider's start)")->check(CLI::Range(0, 10));
  app.add_option("--image", options.imageMode, "Image panel mode")->check(CLI::IsMember({"color", "depth"}));
}

void parseSize(const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 16384 || h > 16384)
    throw std::invalid_argument("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 1280x800 (16..16384 each)");
  *width = w;
  *height = h;
}

void checkCameraOption(const ViewerOptions& options) {
  if (options.camera.empty()) return;
  try {
    readCameraArgument(options.camera);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace dtf::viewer

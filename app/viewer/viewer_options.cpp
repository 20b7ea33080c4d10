#include "app/viewer/viewer_options.h"

#include <cstdio>
#include <stdexcept>

#include "app/options/capture_flags.h"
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
                 "Show only these panels: scene, frame, image, objects, help, editor, interp, export")
      ->check(CLI::IsMember({"scene", "frame", "image", "objects", "help", "editor", "interp", "export"}));
  app.add_flag("--detect", options.detect, "Run Detect (the full pipeline) on the opened frame first");
  app.add_option("--interp", options.interp,
                 "A,B[,T]: interpolate between two codes (a category, a training instance such as mug_0003, "
                 "or object:K after --detect) at T (default 0.5)");
  app.add_flag("--offsets", options.offsets, "With --interp: draw the offset glyphs p -> p + o");
  app.add_option("--slice", options.sliceZ, "With --interp: draw the SDF on the plane z = Z (canonical frame)")
      ->check(CLI::Range(-0.55f, 0.55f));
  app.add_option("--edit", options.edit, "Open the code editor on object:K (after --detect) or a category's template");
  app.add_option("--view", options.view, "3D view: scene or shape")->check(CLI::IsMember({"scene", "shape"}));
  app.add_flag("--bench", options.bench, "Print the viewer's timings (frame, slider re-mesh, Detect) and quit");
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

}  // namespace dtf::viewer

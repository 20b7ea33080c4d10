// `dtf-viewer`: the interactive viewer. With --headless (or without a display)
// it renders offscreen and can write a screenshot.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/viewer/viewer_app.h"
#include "core/common/error.h"

int main(int argc, char** argv) {
  dtf::viewer::ViewerOptions options;
  std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  CLI::App app{"dtf-viewer: RGB-D frames, detections, boxes and deformable template fields"};
  app.add_flag("--headless", options.headless, "Render offscreen (EGL, OSMesa fallback); no window");
  app.add_option("--screenshot", options.screenshotPath, "Write the last frame to this PNG");
  app.add_option("--size", size, "Window or picture size, WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--frames", options.frames,
                 "Quit after N rendered frames with status 0 (0: run until closed; headless: 3, enough to lay the panels out)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--frame,input", options.framePrefix,
                 "A NOCS-layout frame prefix (DIR/scenes/test/0000), a folder of frames or a data set root; "
                 "default: the bundled demo");
  app.add_flag("--no-demo", options.noDemo, "Start empty instead of opening the bundled demo");
  app.add_option("--select", options.select,
                 "Select object K after opening: with --detect the K-th detection in score order, else ground-truth "
                 "object K (none when not given)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--panel", options.panels,
                 "Show only these panels: scene, frame, image, objects, help, editor, interp, export")
      ->check(CLI::IsMember({"scene", "frame", "image", "objects", "help", "editor", "interp", "export"}));
  app.add_flag("--detect", options.detect, "Run Detect (the full pipeline) on the opened frame first");
  app.add_option("--refine", options.refine, "Refinement iterations for Detect")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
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
                 "Take the models from this folder (detector/, pose/, field/model, field/field.dtfw); default: "
                 "the assets folder found beside the program or the working folder");
  app.add_option("--detector", options.detector,
                 "Take the detector from this model folder instead (e.g. assets/detector_v5, the slower, more "
                 "accurate one)");
  app.add_option("--pose", options.pose,
                 "Take the pose regression from this model folder instead (e.g. assets/pose_v3, the paper's heads on "
                 "[f, g, v])");
  app.add_option("--image", options.imageMode, "Image panel mode")->check(CLI::IsMember({"color", "depth"}));
  try {
    app.parse(argc, argv);
    dtf::viewer::parseSize(size, &options.width, &options.height);
    // Headless draws into memory only: without a picture to write (or timings to print) the run
    // would show nothing and say nothing.
    if (options.headless && options.screenshotPath.empty() && !options.bench)
      throw std::invalid_argument("--headless renders offscreen and shows nothing: add --screenshot FILE.png (or --bench)");
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::invalid_argument& e) {
    std::cerr << "dtf-viewer: error: " << e.what() << "\n";
    return 2;
  }
  try {
    return dtf::viewer::ViewerApp(options, /*persistSettings=*/!options.headless).run();
  } catch (const std::exception& e) {
    std::cerr << "dtf-viewer: error: " << e.what() << "\n";
    return 1;
  }
}

// `dtf-viewer`: the interactive viewer. With --headless (or without a display)
// it renders offscreen and can write a screenshot.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/viewer/viewer_app.h"
#include "core/common/error.h"

int main(int argc, char** argv) {
  dtf::viewer::ViewerOptions options;
  CLI::App app{"dtf-viewer: RGB-D frames, detections, boxes and deformable template fields"};
  dtf::viewer::addViewerOptions(app, options);
  try {
    app.parse(argc, argv);
    dtf::viewer::parseSize(options.size, &options.width, &options.height);
    dtf::viewer::checkCameraOption(options);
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

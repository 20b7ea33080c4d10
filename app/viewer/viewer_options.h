// What the command line asks of dtf-viewer (main.cpp parses it with CLI11).
#pragma once
#include <string>

namespace dtf::viewer {

struct ViewerOptions {
  bool headless = false;        // offscreen context, no window (also chosen when no display exists)
  std::string screenshotPath;   // written after the last frame
  int width = 1280, height = 800;
  int frames = 0;               // quit after this many frames; 0: when the window closes
  std::string framePrefix;      // a NOCS-layout frame, e.g. scenes/test/0000 (loaded once core/io lands)
};

// "1280x800" -> width, height; throws std::invalid_argument otherwise.
void parseSize(const std::string& text, int* width, int* height);

}  // namespace dtf::viewer

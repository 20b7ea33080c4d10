// The flags that name a frame's files, camera and depth units (core/io/capture_files.h), registered
// here once for `dtf detect`, `dtf bench` and dtf-viewer, so that they have one name, one check
// and one help everywhere.
#pragma once
#include <CLI/CLI.hpp>

#include "core/io/capture_files.h"

namespace dtf::options {

// --intrinsics and --depth-scale: they apply to every frame a command reads.
inline void addCameraFlags(CLI::App* cmd, CaptureSpec& c) {
  cmd->add_option("--intrinsics", c.intrinsics,
                  "fx,fy,cx,cy in pixels: the camera, instead of the nearest intrinsics.json (width and height are the "
                  "colour image's)");
  cmd->add_option("--depth-scale", c.depthScale,
                  "depth image units per metre: 1000 for millimetre PNGs (NOCS, RealSense), 5000 for TUM-style files")
      ->capture_default_str();
}

// --color and --depth (one frame's two files, instead of a prefix), then the camera flags.
inline void addCaptureFlags(CLI::App* cmd, CaptureSpec& c) {
  cmd->add_option("--color", c.color, "the colour image (PNG or JPEG), with --depth instead of a frame prefix");
  cmd->add_option("--depth", c.depth, "the depth image (16-bit PNG), with --color instead of a frame prefix");
  addCameraFlags(cmd, c);
}

}  // namespace dtf::options

// One RGB-D frame in the NOCS layout, as read from (and written to) DIR/NNNN_*.
#pragma once
#include <optional>
#include <string>
#include <vector>
#include <opencv2/core.hpp>

#include "core/geometry/camera_intrinsics.h"
#include "core/io/gt_object.h"
#include "core/io/intrinsics_file.h"
#include "core/io/meta_file.h"

namespace dtf {

struct RgbdFrame {
  std::string prefix;              // "DIR/NNNN": every file is prefix + "_color.png" etc.
  // The colour and depth images read: prefix + "_color.png" (or .jpg) and "_depth.png", or the
  // files named on the command line (--color, --depth). Empty for a frame not read from files.
  std::string colorFile, depthFile;
  cv::Mat colorBgr;                // CV_8UC3
  cv::Mat depthMm;                 // CV_16UC1, millimetres, 0 = no reading
  cv::Mat mask;                    // CV_8UC1 instance ids, 255 = background; empty when not read
  cv::Mat coord;                   // CV_32FC3 NOCS coordinates in [-0.5, 0.5], NaN off the objects; may be empty
  std::vector<MetaEntry> meta;     // NNNN_meta.txt
  std::optional<std::vector<GtObject>> gt;  // NNNN_gt.json when present
  CameraIntrinsics intrinsics;
  IntrinsicsSource intrinsicsSource;
  // Instance ids of `meta` with no pixel in the mask (fully occluded or out of view): allowed, as
  // in the NOCS data, but a tool may want to say so.
  std::vector<int> instancesWithoutPixels;
  // Channels of the colour file as stored (1 = greyscale, copied to the 3 channels): legal, but
  // the detector was trained on colour, so a tool says so.
  int colorFileChannels = 3;
  // Depth pixels that held 65535, the 16-bit maximum: sensors write it for "no reading" (or out of
  // range), never as a real distance of 65.5 m, so the reader stores 0 there like any hole.
  int saturatedDepthPixels = 0;

  const MetaEntry* metaFor(int instanceId) const {
    for (const MetaEntry& e : meta)
      if (e.instanceId == instanceId) return &e;
    return nullptr;
  }
};

}  // namespace dtf

// Writing a frame in the NOCS layout, with the same encodings the reader decodes
// (core/io/depth_encoding.h, core/io/coord_map.h): the data generator's output path.
#pragma once
#include <string>

#include "core/io/depth_encoding.h"
#include "core/io/rgbd_frame.h"

namespace dtf {

// Writes prefix + "_color.png", "_depth.png" (in `depthEncoding`), "_mask.png", "_meta.txt", and
// "_coord.png" / "_gt.json" when frame.coord is non-empty / frame.gt is set; each file atomically.
// The intrinsics are per folder: see writeIntrinsicsFile. frame.prefix is ignored.
// Throws InputError (naming the file) when the images have wrong types or different sizes, or the
// output folder is missing or not writable.
void writeNocsFrame(const std::string& prefix, const RgbdFrame& frame,
                    DepthEncoding depthEncoding = DepthEncoding::Uint16Mm);

}  // namespace dtf

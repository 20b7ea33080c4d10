// Writing one frame of a prepared NOCS set (`dtf prepare nocs`) in the project's layout: the same
// files and encodings as writeNocsFrame (core/io/nocs_frame_writer.h), except that the colour image
// may be copied byte for byte from the published file instead of being decoded and encoded again
// (PNG encoding is most of a frame's writing time, and a copy cannot change a pixel).
// NNNN_gt.json is always written, and written last: its presence marks a finished frame, which a
// resumed run skips.
#pragma once
#include <filesystem>

#include "core/io/rgbd_frame.h"

namespace dtf {

// How the colour image of a prepared frame is written.
enum class PreparedColor {
  Copy,     // the source file's bytes, when it is a PNG (else encoded as with Encode)
  Encode,   // frame.colorBgr encoded as PNG
};

// Writes prefix + "_color.png", "_depth.png" (16-bit millimetres), "_mask.png", "_coord.png" (when
// frame.coord is non-empty), "_meta.txt" and "_gt.json" (an empty object list when frame.gt is
// unset), each atomically, gt.json last. `colorSource` is the published colour file the frame was
// read from. Throws InputError naming the file for images of the wrong type or size, or an output
// that cannot be written. Returns whether the colour file is a byte copy of `colorSource`.
bool writePreparedFrame(const std::filesystem::path& prefix, const RgbdFrame& frame,
                        const std::filesystem::path& colorSource, PreparedColor color);

// Whether `prefix`'s frame was finished by an earlier run (its gt.json, written last, exists).
bool preparedFrameExists(const std::filesystem::path& prefix);

}  // namespace dtf

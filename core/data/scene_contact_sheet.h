// A contact sheet of generated frames for looking at the data: one row per frame with its colour,
// depth (colour-mapped, turbo, 0 = no reading in black), instance mask (one colour per id,
// background black) and NOCS map (as stored), each scaled to a tile and labelled. A bare capture
// (colour and depth only) gets black mask and coord tiles, so real captures can sit beside
// generated frames.
#pragma once
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace dtf {

struct ContactSheetRow {
  std::string prefix;  // "DIR/NNNN" of a frame in the NOCS layout, or of a bare capture
  std::string label;   // shown at the left of the row's first tile, e.g. "clean 0002"
};

// tileWidth: pixels per tile (height follows the frame's aspect). Throws InputError for a frame
// the reader rejects.
cv::Mat frameContactSheet(const std::vector<ContactSheetRow>& rows, int tileWidth = 320);

// Depth in millimetres to a turbo colour map over [minMm, maxMm]; 0 stays black.
cv::Mat colorizeDepthMm(const cv::Mat& depthMm, int minMm, int maxMm);
// Instance ids (255 background) to distinct colours; background black.
cv::Mat colorizeMask(const cv::Mat& mask);

}  // namespace dtf

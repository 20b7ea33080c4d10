#include "core/io/nocs_frame_writer.h"

#include "core/common/error.h"
#include "core/io/coord_map.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "core/io/meta_file.h"

namespace dtf {

namespace {
void requireImage(const cv::Mat& m, int type, const cv::Size& size, const std::string& file, const char* what) {
  if (m.type() != type) throw InputError(file, std::string("cannot write: ") + what + " has the wrong pixel type");
  if (m.size() != size) throw InputError(file, std::string("cannot write: ") + what + " differs in size from the colour image");
}
}  // namespace

void writeNocsFrame(const std::string& prefix, const RgbdFrame& frame, DepthEncoding depthEncoding) {
  const cv::Size size = frame.colorBgr.size();
  requireImage(frame.colorBgr, CV_8UC3, size, prefix + "_color.png", "colorBgr (CV_8UC3)");
  requireImage(frame.depthMm, CV_16UC1, size, prefix + "_depth.png", "depthMm (CV_16UC1)");
  requireImage(frame.mask, CV_8UC1, size, prefix + "_mask.png", "mask (CV_8UC1)");
  if (!frame.coord.empty()) requireImage(frame.coord, CV_32FC3, size, prefix + "_coord.png", "coord (CV_32FC3)");

  writePngAtomically(prefix + "_color.png", frame.colorBgr);
  writePngAtomically(prefix + "_depth.png", encodeDepthMm(frame.depthMm, depthEncoding));
  writePngAtomically(prefix + "_mask.png", frame.mask);
  if (!frame.coord.empty()) writePngAtomically(prefix + "_coord.png", encodeCoordMap(frame.coord));
  writeMetaFile(prefix + "_meta.txt", frame.meta);
  if (frame.gt) writeGtFile(prefix + "_gt.json", *frame.gt);
}

}  // namespace dtf

#include "core/nocs/prepare_frame_writer.h"

#include <system_error>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/io/coord_map.h"
#include "core/io/depth_encoding.h"
#include "core/io/gt_file.h"
#include "core/io/image_file.h"
#include "core/io/meta_file.h"

namespace dtf {
namespace {

void requireImage(const cv::Mat& m, int type, const cv::Size& size, const std::string& file, const char* what) {
  if (m.type() != type) throw InputError(file, std::string("cannot write: ") + what + " has the wrong pixel type");
  if (m.size() != size) throw InputError(file, std::string("cannot write: ") + what + " differs in size from the colour image");
}

// True for a PNG whose header says 8-bit RGB without alpha of the frame's size: exactly what the
// frame reader decodes to the CV_8UC3 image it returned, so a copy of it reads back the same.
bool isPlainRgbPng(const std::string& bytes, const cv::Size& size) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (bytes.size() < 33 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0) return false;
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  const unsigned width = be32(16), height = be32(20);
  const int bitDepth = static_cast<unsigned char>(bytes[24]), colourType = static_cast<unsigned char>(bytes[25]);
  return static_cast<int>(width) == size.width && static_cast<int>(height) == size.height && bitDepth == 8 &&
         colourType == 2;
}

}  // namespace

bool writePreparedFrame(const std::filesystem::path& prefixPath, const RgbdFrame& frame,
                        const std::filesystem::path& colorSource, PreparedColor color) {
  const std::string prefix = prefixPath.string();
  const cv::Size size = frame.colorBgr.size();
  requireImage(frame.colorBgr, CV_8UC3, size, prefix + "_color.png", "colorBgr (CV_8UC3)");
  requireImage(frame.depthMm, CV_16UC1, size, prefix + "_depth.png", "depthMm (CV_16UC1)");
  requireImage(frame.mask, CV_8UC1, size, prefix + "_mask.png", "mask (CV_8UC1)");
  if (!frame.coord.empty()) requireImage(frame.coord, CV_32FC3, size, prefix + "_coord.png", "coord (CV_32FC3)");

  bool copied = false;
  if (color == PreparedColor::Copy) {
    const std::string bytes = readWholeFile(colorSource);
    if (isPlainRgbPng(bytes, size)) {
      writeBytesAtomically(prefix + "_color.png", bytes);
      copied = true;
    }
  }
  if (!copied) writePngAtomically(prefix + "_color.png", frame.colorBgr);
  writePngAtomically(prefix + "_depth.png", encodeDepthMm(frame.depthMm, DepthEncoding::Uint16Mm));
  writePngAtomically(prefix + "_mask.png", frame.mask);
  if (!frame.coord.empty()) writePngAtomically(prefix + "_coord.png", encodeCoordMap(frame.coord));
  writeMetaFile(prefix + "_meta.txt", frame.meta);
  writeGtFile(prefix + "_gt.json", frame.gt ? *frame.gt : std::vector<GtObject>{});
  return copied;
}

bool preparedFrameExists(const std::filesystem::path& prefix) {
  std::error_code ec;
  return std::filesystem::is_regular_file(prefix.string() + "_gt.json", ec);
}

}  // namespace dtf

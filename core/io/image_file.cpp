#include "core/io/image_file.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf {

namespace fs = std::filesystem;

namespace {
bool hasPngSignature(const std::vector<unsigned char>& bytes) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::equal(kSignature, kSignature + 8, bytes.begin());
}
bool hasJpegSignature(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
}
}  // namespace

cv::Mat readImageFile(const fs::path& file, ImageFormat* format) {
  // Before opening: a FIFO would block the read and /dev/urandom would never end.
  requireRegularFile(file, "image");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot be opened for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw InputError(file.string(), "empty file (0 bytes)");
  if (format)
    *format = hasPngSignature(bytes) ? ImageFormat::Png : hasJpegSignature(bytes) ? ImageFormat::Jpeg : ImageFormat::Other;
  // Decoding from memory (not cv::imread) so that the failure can be told apart from a missing file.
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(file.string(), std::string("cannot be decoded: ") + e.what());
  }
  if (image.empty()) {
    if (hasPngSignature(bytes))
      throw InputError(file.string(), "truncated or corrupt PNG (" + std::to_string(bytes.size()) + " bytes)");
    throw InputError(file.string(), "not an image (unknown format)");
  }
  return image;
}

void writePngAtomically(const fs::path& file, const cv::Mat& image) {
  if (image.empty()) throw InputError(file.string(), "refusing to write an empty image");
  std::vector<unsigned char> bytes;
  // The temporary file's name does not end in .png, so the image is encoded in memory first.
  if (!cv::imencode(".png", image, bytes)) throw InputError(file.string(), "PNG encoding failed");
  writeBytesAtomically(file, std::string(bytes.begin(), bytes.end()));
}

}  // namespace dtf

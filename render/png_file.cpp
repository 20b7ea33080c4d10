#include "render/png_file.h"

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace dtf::render {

void writePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes))
    throw InputError(path.string(), "cannot encode the image as PNG");
  writeBytesAtomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace dtf::render

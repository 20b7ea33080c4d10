// Reading and writing the PNG images of a frame with errors that say which file is wrong and why
// (missing, empty, truncated, not an image), instead of OpenCV's silent empty cv::Mat.
#pragma once
#include <filesystem>
#include <opencv2/core.hpp>

namespace dtf {

// The container the bytes hold, from their signature (not the file name).
enum class ImageFormat { Png, Jpeg, Other };

// Decodes `file` as stored (cv::IMREAD_UNCHANGED: bit depth and channel count kept). Throws
// InputError naming the file when it is missing, a folder, a FIFO or device (or a link to one),
// empty, truncated or not an image. `format`, when given, receives the bytes' container.
cv::Mat readImageFile(const std::filesystem::path& file, ImageFormat* format = nullptr);

// Encodes `image` as PNG (8- or 16-bit, 1, 3 or 4 channels) and writes it atomically.
void writePngAtomically(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace dtf

// Writes an 8- or 16-bit image as PNG through writeFileAtomically, so an interrupted run never
// leaves a torn picture. Throws InputError naming the path when encoding or writing fails.
#pragma once
#include <filesystem>
#include <opencv2/core.hpp>

namespace dtf::render {

void writePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace dtf::render

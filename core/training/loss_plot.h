// The loss curve PNG beside a trained model: one line per training stage, loss on a log scale
// against the step counted across stages, drawn with OpenCV (no plotting library in Debian fits).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace dtf {

struct LossSeries {
  std::string name;
  std::vector<double> x, y;  // y > 0 (log scale); non-positive values are skipped
};

// Atomic write of a width x height PNG. Throws InputError when the file cannot be written.
void writeLossCurvePng(const std::filesystem::path& file, const std::vector<LossSeries>& series,
                       const std::string& title, int width = 800, int height = 500);

}  // namespace dtf

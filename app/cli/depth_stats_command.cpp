// `dtf depth-stats FRAME_OR_DIR... [--out FILE.json] [--depth-scale UNITS] [--max-depth M]`: how the depth of
// some frames behaves (holes, holes at steps, small hole blobs, flying pixels, depth range,
// plane-fit noise: core/eval/depth_statistics.h), per frame and pooled, so that generated frames
// can be compared with a real sensor's captures. Reads any frame (annotations are not needed):
// a prefix DIR/NNNN, one of its files, or a folder of frames.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/command.h"
#include "app/cli/shared_options.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/eval/depth_statistics.h"
#include "core/io/frame_prefix.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::cli {
namespace {

struct DepthStatsOptions {
  std::vector<std::string> inputs;
  std::string out;
  double depthScale = 1000;
  double maxDepthM = 0;  // 0: no limit
};

nlohmann::json statisticsJson(const DepthStatistics& s) {
  return {{"pixels", s.pixels},
          {"hole_fraction", s.holeFraction},
          {"near_step_hole_fraction", s.nearStepHoleFraction},
          {"small_blob_hole_fraction", s.smallBlobHoleFraction},
          {"flying_pixel_fraction", s.flyingFraction},
          {"depth_p5_m", s.p5M},
          {"depth_p50_m", s.p50M},
          {"depth_p95_m", s.p95M},
          {"plane_noise_mm", s.planeNoiseMm},
          {"plane_patches", s.planePatches}};
}

std::string row(const std::string& name, const DepthStatistics& s) {
  char line[256];
  std::snprintf(line, sizeof(line), "%-28s %6.3f %6.3f %6.3f %7.4f  %5.2f %5.2f %5.2f  %6.2f %6zu\n", name.c_str(),
                s.holeFraction, s.nearStepHoleFraction, s.smallBlobHoleFraction, s.flyingFraction, s.p5M, s.p50M, s.p95M,
                s.planeNoiseMm, s.planePatches);
  return line;
}

void runDepthStats(const DepthStatsOptions& o) {
  if (!(o.depthScale > 0)) throw InputError("--depth-scale", "must be a positive number");
  if (!(o.maxDepthM >= 0)) throw InputError("--max-depth", "must be 0 (no limit) or a positive number of metres");
  requireOutputFolder(o.out, "--out");
  std::vector<std::string> prefixes;
  for (const std::string& input : o.inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) {
      const std::vector<std::string> frames = listNocsFrames(input);
      if (frames.empty()) throw InputError(input, "no frames (NNNN_color.png) in this folder");
      prefixes.insert(prefixes.end(), frames.begin(), frames.end());
    } else {
      prefixes.push_back(framePrefixOf(input));
    }
  }
  FrameReadOptions read;
  read.annotations = FrameAnnotations::None;
  read.depthUnitsPerMetre = o.depthScale;
  std::cout << "frame                          holes  @step  small   flying    p5   p50   p95   noise patches\n"
               "                                                             (m)   (m)   (m)   (mm)\n";
  DepthCounts total;
  nlohmann::json frames = nlohmann::json::array();
  for (const std::string& prefix : prefixes) {
    const RgbdFrame frame = readNocsFrame(prefix, read);
    cv::Mat depth = frame.depthMm;
    if (o.maxDepthM > 0) {
      depth = depth.clone();
      depth.setTo(0, depth > o.maxDepthM * 1000.0);
    }
    const DepthCounts counts = countDepth(depth, frame.intrinsics);
    total.add(counts);
    const DepthStatistics s = summarizeDepth(counts);
    std::cout << row(std::filesystem::path(prefix).filename().string(), s);
    nlohmann::json j = statisticsJson(s);
    j["frame"] = prefix;
    frames.push_back(j);
  }
  const DepthStatistics all = summarizeDepth(total);
  std::cout << row("all (" + std::to_string(prefixes.size()) + " frames)", all);
  if (!o.out.empty()) {
    const nlohmann::json doc = {{"frames", frames}, {"all", statisticsJson(all)}};
    writeBytesAtomically(o.out, doc.dump(2) + "\n");
    std::cout << "wrote " << o.out << "\n";
  }
}

void registerDepthStats(CLI::App& app) {
  auto options = std::make_shared<DepthStatsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "depth-stats", "statistics of the depth of frames (holes, steps, flying pixels, range, noise), to compare sensors");
  cmd->add_option("frames", options->inputs, "frame prefixes DIR/NNNN, frame files, or folders of frames")->required();
  cmd->add_option("--out", options->out, "write the statistics JSON here (atomically)");
  cmd->add_option("--depth-scale", options->depthScale, "depth image units per metre (1000: millimetres)")
      ->capture_default_str();
  cmd->add_option("--max-depth", options->maxDepthM,
                  "count readings beyond this many metres as holes (0: none), to compare with captures cropped to a "
                  "workspace")
      ->capture_default_str();
  cmd->callback([options] { runDepthStats(*options); });
}

}  // namespace
}  // namespace dtf::cli

DTF_REGISTER_COMMAND(dtf::cli::registerDepthStats)

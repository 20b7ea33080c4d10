// Options shared by `dtf detect`, `dtf eval` and `dtf bench` that change how the pipeline reads
// a frame (not which models it loads): one definition of each flag, its check and its help.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/nets/detector_model.h"

namespace dtf::cli {

// --pose-subsets K (PipelineOptions::poseSubsets); helpPrefix e.g. "stage pipeline: ".
inline void addPoseSubsetsOption(CLI::App* cmd, int& subsets, const std::string& helpPrefix = "") {
  cmd->add_option("--pose-subsets", subsets,
                  helpPrefix + "random point subsets the pose regression reads per object, its estimates combined "
                               "(1: one pass, faster and noisier)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
}

// --weak-score-threshold F, which overrides the detector config's weakScoreThreshold when given.
inline void addWeakScoreOption(CLI::App* cmd, std::optional<double>& threshold) {
  cmd->add_option("--weak-score-threshold", threshold,
                  "peaks from this score up to the detector's threshold count where no stronger peak of their category "
                  "shares their foreground (default: the detector config's weakScoreThreshold; 0 = none)")
      ->check(CLI::Range(0.0, 1.0));
}

inline void applyWeakScore(nets::DetectorModel& model, const std::optional<double>& threshold) {
  if (threshold) model.config.weakScoreThreshold = *threshold;
}

// --detector-mirror auto|on|off (DetectorModel::mirrorAverage): also read the mirrored frame and
// average the two passes' heatmaps and masks. auto: on with refinement, whose cost dwarfs the
// second pass's (about 15 ms a frame here), off without, where it would cost a fifth of the frame.
inline void addDetectorMirrorOption(CLI::App* cmd, std::string& mode) {
  cmd->add_option("--detector-mirror", mode,
                  "auto (on with --refine), on or off: the detector also reads the frame mirrored and averages the "
                  "two heatmaps and masks (more objects found, a second detector pass)")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
}

inline void applyDetectorMirror(nets::DetectorModel& model, const std::string& mode, int refineIterations) {
  model.mirrorAverage = mode == "on" || (mode == "auto" && refineIterations > 0);
}

// --mug-heading auto|on|off (HeadingCheckOptions::localEnabled, mugHeadingEnabled): the local
// heading search on mugs.
inline void addMugHeadingOption(CLI::App* cmd, std::string& mode, const std::string& helpPrefix = "") {
  cmd->add_option("--mug-heading", mode,
                  helpPrefix + "auto (on with --refine), on or off: turn each mug to the heading within about 20 degrees "
                               "of the pose stage's at which its shape fits the points best")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
}

}  // namespace dtf::cli

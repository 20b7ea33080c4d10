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

}  // namespace dtf::cli

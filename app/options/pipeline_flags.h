// The pipeline's flags (nets::PipelineSettings), registered here once for `dtf detect`,
// `dtf eval pipeline`, `dtf bench` and dtf-viewer, so that an option has one name, one check and
// one help everywhere. Each flag's default is the settings' value when it is registered, so a
// command with another default (bench refines by default) sets it first.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "app/options/flags.h"
#include "nets/pipeline/settings.h"

namespace dtf::options {

// An auto|on|off flag into a nets::Switch.
inline CLI::Option* addSwitchOption(CLI::App* cmd, const std::string& flag, nets::Switch& value, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          flag, [&value](const std::string& text) { value = *nets::parseSwitch(text); }, help)
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->default_str(nets::switchName(value));
}

// An on|off flag into a bool.
inline CLI::Option* addOnOffOption(CLI::App* cmd, const std::string& flag, bool& value, const std::string& help) {
  return cmd->add_option_function<std::string>(flag, [&value](const std::string& text) { value = text == "on"; }, help)
      ->check(CLI::IsMember({"on", "off"}))
      ->default_str(value ? "on" : "off");
}

// --detector, --pose, --field, --classifier into the settings' folders. Empty ones default to
// the shipped models, unless `assetsFlag` names the program's flag for a folder of models (the
// viewer's --assets): then they stay empty, for the program to take from that folder.
inline void addModelFolderFlags(CLI::App* cmd, nets::PipelineSettings& s, const std::string& assetsFlag = "") {
  const std::string fieldHelp = "shapes, refinement and meshes: ";
  if (assetsFlag.empty()) {
    addDetectorOption(cmd, s.detector);
    addPoseOption(cmd, s.pose);
    addFieldOption(cmd, s.field, fieldHelp);
    addClassifierOption(cmd, s.classifier);
    return;
  }
  const std::string fromAssets = " (default: the one in " + assetsFlag + " when given, else the shipped one)";
  cmd->add_option("--detector", s.detector, "detector model folder" + fromAssets);
  cmd->add_option("--pose", s.pose, "pose model folder" + fromAssets);
  cmd->add_option("--field", s.field, fieldHelp + "field model folder (manifest.json, field.pt)" + fromAssets);
  cmd->add_option("--classifier", s.classifier, "point classifier folder" + fromAssets);
}

// The detector's decoding: --weak-score-threshold and --detector-mirror.
inline void addDetectorDecodingFlags(CLI::App* cmd, nets::PipelineSettings& s) {
  cmd->add_option("--weak-score-threshold", s.weakScoreThreshold,
                  "peaks from this score up to the detector's threshold count where no stronger peak of their category "
                  "shares their foreground (default: the detector config's weakScoreThreshold; 0 = none)")
      ->check(CLI::Range(0.0, 1.0));
  addSwitchOption(cmd, "--detector-mirror", s.detectorMirror,
                  "auto (on with --refine), on or off: the detector also reads the frame mirrored and averages the two "
                  "heatmaps and masks (more objects found, a second detector pass)");
}

// Every option of the pipeline after the model folders: refinement, pose subsets, the detector's
// decoding, the point classifier, the category check and the heading checks with their parameters.
inline void addPipelineFlags(CLI::App* cmd, nets::PipelineSettings& s) {
  cmd->add_option("--refine", s.refineIterations, "IR refinement iterations (0 = the pose regression alone)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--pose-subsets", s.poseSubsets,
                  "random point subsets the pose regression reads per object, its estimates combined (1: one pass, "
                  "faster and noisier)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  addOnOffOption(cmd, "--refine-scale", s.refineScale,
                 "on or off: each IR alignment also rescales the object (off: the pose regression's size stays)");
  cmd->add_option("--refine-steps", s.refineSteps, "gradient steps of each IR alignment")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--refine-points", s.refinePoints, "observed points each IR alignment fits (random subset)")
      ->check(CLI::Range(16, 100000))
      ->capture_default_str();
  addDetectorDecodingFlags(cmd, s);
  addOnOffOption(cmd, "--point-classifier", s.pointClassifier,
                 "on or off: the point classifier's opinion on each detection's category from its masked depth, before "
                 "the pose (objects it renames keep the detector's in \"detected_category\")");
  cmd->add_option("--point-classifier-probability", s.pointClassifierProbability,
                  "rename a detection when the point classifier gives another category at least this")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  addOnOffOption(cmd, "--point-classifier-scores", s.pointClassifierScores,
                 "on or off: multiply each object's score by the point classifier's probability of its category");
  addSwitchOption(cmd, "--category-check", s.categoryCheck,
                  "auto (on with --refine when the point classifier is off), on or off: a second opinion on each "
                  "detection's category from the fit of the plausible categories' shapes to its points (objects it "
                  "renames keep the detector's in \"detected_category\")");
  cmd->add_option("--category-switch-ratio", s.categorySwitchRatio,
                  "category check: switch when another category's fit residual is below this times the detector's")
      ->capture_default_str();
  cmd->add_option("--category-min-score", s.categoryMinScore,
                  "category check: try only categories with at least this heatmap probability at the peak")
      ->capture_default_str();
  addSwitchOption(cmd, "--heading-check", s.headingCheck,
                  "auto (on with --refine), on or off: turn each camera and laptop to the heading at which its shape "
                  "fits the points best, before refinement");
  cmd->add_option("--heading-switch-ratio", s.headingSearch.switchRatio,
                  "heading check: take another heading when its fit residual is below this times the pose stage's")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--heading-coarse", s.headingSearch.coarseHeadings, "heading check: headings tried all round")
      ->check(CLI::Range(1, 360))
      ->capture_default_str();
  cmd->add_option("--heading-fine-rounds", s.headingSearch.fineRounds,
                  "heading check: rounds of halved turns around the best two headings")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  cmd->add_option("--heading-points", s.headingSearch.points, "heading check: observed points each heading is scored on")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();
  cmd->add_option("--heading-translation-steps", s.headingSearch.translationSteps,
                  "heading check: Gauss-Newton steps of the shape's position at each heading")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  addSwitchOption(cmd, "--mug-heading", s.mugHeading,
                  "auto (on with --refine), on or off: turn each mug to the heading within about 20 degrees of the pose "
                  "stage's at which its shape fits the points best");
}

}  // namespace dtf::options

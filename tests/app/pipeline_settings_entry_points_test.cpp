// The four entry points of the pipeline (`dtf detect`, `dtf eval pipeline`, `dtf bench`,
// dtf-viewer) parse the same flags into the same settings: each command line goes through the
// program's own registration, and the resolved settings' JSON is compared. Also the eval stages'
// separate option sets: the pipeline's options are refused by `dtf eval detector`, naming the
// stage that reads them, and the old `--stage X` names the new spelling.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/pipeline_commands.h"
#include "app/viewer/viewer_options.h"
#include "nets/pipeline/settings.h"

namespace {

using dtf::nets::PipelineSettings;
const std::string kAssets = std::string(DTF_SOURCE_DIR) + "/assets";

void parse(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
}

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The settings `dtf` parses from `args` with the command's own registration.
PipelineSettings parsedByDtf(const std::string& command, const std::vector<std::string>& args) {
  std::optional<PipelineSettings> seen;
  auto probe = [&](const PipelineSettings& s) { seen = s; };
  CLI::App app;
  std::vector<std::string> line;
  if (command == "detect") {
    dtf::cli::addDetectCommand(app, probe);
    line = {"detect", "--frame", "F/0000", "--out", "R.json"};
  } else if (command == "eval") {
    dtf::cli::addEvalCommand(app, probe);
    line = {"eval", "pipeline", "--data", "D", "--out", "E.json"};
  } else {
    dtf::cli::addBenchCommand(app, probe);
    line = {"bench"};
  }
  parse(app, joined(line, args));
  EXPECT_TRUE(seen.has_value()) << command;
  return seen.value_or(PipelineSettings{});
}

PipelineSettings parsedByViewer(const std::vector<std::string>& args) {
  dtf::viewer::ViewerOptions options;
  CLI::App app;
  dtf::viewer::addViewerOptions(app, options);
  parse(app, args);
  return options.pipeline;
}

nlohmann::json resolved(const PipelineSettings& s) { return s.resolve(s.refineIterations).toJson(); }

// The same resolved settings from every entry point; returns them.
nlohmann::json sameEverywhere(const std::vector<std::string>& flags) {
  const std::vector<std::string> args =
      joined({"--detector", kAssets + "/detector", "--pose", kAssets + "/pose", "--field", kAssets + "/field/model",
              "--classifier", kAssets + "/classifier"},
             flags);
  const nlohmann::json detect = resolved(parsedByDtf("detect", args));
  EXPECT_EQ(resolved(parsedByDtf("eval", args)), detect) << "dtf eval pipeline";
  EXPECT_EQ(resolved(parsedByDtf("bench", args)), detect) << "dtf bench";
  EXPECT_EQ(resolved(parsedByViewer(args)), detect) << "dtf-viewer";
  return detect;
}

std::string parseError(CLI::App& app, const std::vector<std::string>& args) {
  try {
    parse(app, args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(PipelineSettingsEntryPoints, TheSameFlagsResolveTheSameEverywhere) {
  const nlohmann::json j = sameEverywhere({"--refine", "2", "--pose-subsets", "2", "--heading-check", "off"});
  EXPECT_EQ(j["refine_iterations"], 2);
  EXPECT_EQ(j["pose_subsets"], 2);
  EXPECT_EQ(j["heading_check"]["enabled"], false);
  EXPECT_EQ(j["mug_heading"], true);      // auto, with refinement
  EXPECT_EQ(j["detector_mirror"], true);  // the same
  EXPECT_EQ(j["category_check"]["enabled"], false);  // auto, the point classifier is on
  EXPECT_EQ(j["detector"], kAssets + "/detector");
}

TEST(PipelineSettingsEntryPoints, EveryOptionHasOneNameEverywhere) {
  const nlohmann::json j = sameEverywhere(
      {"--refine", "1", "--refine-scale", "on", "--refine-steps", "12", "--refine-points", "256",
       "--weak-score-threshold", "0.1", "--detector-mirror", "off", "--point-classifier", "off",
       "--point-classifier-probability", "0.7", "--point-classifier-scores", "off", "--category-check", "auto",
       "--category-switch-ratio", "0.5", "--category-min-score", "0.05", "--heading-switch-ratio", "0.8",
       "--heading-coarse", "8", "--heading-fine-rounds", "2", "--heading-points", "64", "--heading-translation-steps",
       "1", "--mug-heading", "off"});
  EXPECT_EQ(j["refine_scale"], "on");
  EXPECT_EQ(j["refine_steps"], 12);
  EXPECT_EQ(j["weak_score_threshold"], 0.1);
  EXPECT_EQ(j["detector_mirror"], false);
  EXPECT_EQ(j["category_check"]["enabled"], true);  // auto, refinement without the point classifier
  EXPECT_EQ(j["heading_check"]["coarse_headings"], 8);
  EXPECT_EQ(j["mug_heading"], false);
}

TEST(PipelineSettingsEntryPoints, EvalDetectorRefusesThePipelinesOptionsNamingItsStage) {
  CLI::App app;
  dtf::cli::addEvalCommand(app);
  const std::string error = parseError(app, {"eval", "detector", "--data", "D", "--out", "E.json", "--refine", "2"});
  EXPECT_NE(error.find("--refine is an option of dtf eval pipeline"), std::string::npos) << error;
}

TEST(PipelineSettingsEntryPoints, TheOldStageOptionNamesTheSubcommand) {
  CLI::App app;
  dtf::cli::addEvalCommand(app);
  const std::string error = parseError(app, {"eval", "--stage", "pipeline", "--data", "D", "--out", "E.json"});
  EXPECT_NE(error.find("dtf eval pipeline"), std::string::npos) << error;
}

}  // namespace

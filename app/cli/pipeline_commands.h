// The commands that run the pipeline (`dtf detect`, `dtf eval detector|pipeline`, `dtf bench`),
// each added to an app by one function: the command registry adds them to `dtf`, and tests add
// them with a probe, which then receives the settings the command parsed instead of the command
// running (tests/app/pipeline_settings_entry_points_test.cpp).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

#include "nets/pipeline/settings.h"

namespace dtf::cli {

using SettingsProbe = std::function<void(const nets::PipelineSettings&)>;

CLI::App* addDetectCommand(CLI::App& app, SettingsProbe probe = {});
// `dtf eval` with its subcommands `detector` and `pipeline`; the probe sees stage pipeline's.
CLI::App* addEvalCommand(CLI::App& app, SettingsProbe probe = {});
CLI::App* addBenchCommand(CLI::App& app, SettingsProbe probe = {});

}  // namespace dtf::cli

// How a `dtf` subcommand plugs into the command line: each subcommand lives in its own file and
// registers itself with DTF_REGISTER_COMMAND, so adding one touches no other file.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace dtf::cli {

// Adds a subcommand (with its options and callback) to the top-level app.
using CommandRegistrar = std::function<void(CLI::App& app)>;

std::vector<CommandRegistrar>& commandRegistry();

struct RegisterCommand {
  explicit RegisterCommand(CommandRegistrar r) { commandRegistry().push_back(std::move(r)); }
};

}  // namespace dtf::cli

#define DTF_CONCAT_INNER(a, b) a##b
#define DTF_CONCAT(a, b) DTF_CONCAT_INNER(a, b)
#define DTF_REGISTER_COMMAND(fn) \
  static const ::dtf::cli::RegisterCommand DTF_CONCAT(dtfCommand_, __LINE__){fn};

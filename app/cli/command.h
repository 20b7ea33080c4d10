// How a `dtf` subcommand plugs into the command line: each subcommand lives in its own file and
// registers itself with DTF_REGISTER_COMMAND, so adding one touches no other file.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace dtf::cli {

// Adds a subcommand (with its options and callback) to the top-level app.
using CommandRegistrar = std::function<void(CLI::App& app)>;

std::vector<CommandRegistrar>& commandRegistry();

// The subcommand group `name` of app (e.g. `train`), created with `description` on first use so
// that several files can add their subcommands under it in any registration order. A created
// group requires one of its subcommands.
inline CLI::App* subcommandGroup(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  CLI::App* group = app.add_subcommand(name, description);
  group->require_subcommand(1);
  return group;
}

struct RegisterCommand {
  explicit RegisterCommand(CommandRegistrar r) { commandRegistry().push_back(std::move(r)); }
};

}  // namespace dtf::cli

#define DTF_CONCAT_INNER(a, b) a##b
#define DTF_CONCAT(a, b) DTF_CONCAT_INNER(a, b)
#define DTF_REGISTER_COMMAND(fn) \
  static const ::dtf::cli::RegisterCommand DTF_CONCAT(dtfCommand_, __LINE__){fn};

// How a training command ends when it stops before its last step (Ctrl-C, SIGTERM, --stop-after):
// it names the step, where the checkpoint is, and the exact command line that continues it.
#pragma once
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/training/interrupt.h"

namespace dtf::cli {

inline std::string shellQuoted(const std::string& s) {
  const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_./:=@%+-,").find(c) != std::string_view::npos;
  });
  if (plain) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command's own command line as parsed (the program as the shell ran it, the subcommand path,
// every option given), without the long options in `drop` (e.g. "stop-after"), plus --resume;
// values quoted for a POSIX shell where needed.
// A rank started by `--procs N` (app/cli/local_ranks.cpp) has N in this variable: its resume line
// drops the rendezvous flags the supervisor added and says --procs N again.
inline constexpr const char* kLocalProcsVariable = "DTF_LOCAL_PROCS";

inline std::string resumeCommandLine(const CLI::App& command, std::vector<std::string> drop = {}) {
  const char* localProcs = std::getenv(kLocalProcsVariable);
  if (localProcs) drop.insert(drop.end(), {"rank", "world-size", "dist-url", "procs"});
  std::vector<std::string> path;
  for (const CLI::App* app = &command; app; app = app->get_parent()) path.push_back(app->get_name());
  if (path.back().empty()) path.back() = "dtf";  // parse() names the root after argv[0]
  std::string line;
  for (auto it = path.rbegin(); it != path.rend(); ++it) line += (line.empty() ? "" : " ") + shellQuoted(*it);
  bool resume = false;
  for (const CLI::Option* opt : command.get_options()) {
    if (opt->count() == 0 || opt->get_lnames().empty()) continue;
    const std::string& name = opt->get_lnames().front();
    if (std::find(drop.begin(), drop.end(), name) != drop.end()) continue;
    if (name == "resume") resume = true;
    line += " --" + name;
    if (opt->get_items_expected_max() == 0) continue;  // a flag
    for (const std::string& value : opt->results()) line += " " + shellQuoted(value);
  }
  if (localProcs) line += std::string(" --procs ") + localProcs;
  if (!resume) line += " --resume";
  return line;
}

// Prints "dtf: stopped at <at>; checkpoint in <checkpoint>; resume with:\n  <line>" to stderr,
// without `drop` in the resume line.
inline void printResumeHint(const CLI::App& command, const std::string& at, const std::string& checkpoint,
                            const std::vector<std::string>& drop = {}) {
  std::cout << std::flush;
  std::cerr << "dtf: stopped at " << at << "; checkpoint in " << checkpoint << "; resume with:\n  "
            << resumeCommandLine(command, drop) << "\n";
}

// For a run ended by SIGINT/SIGTERM: prints "dtf: interrupted (Ctrl-C) at <at>; ..." and throws
// CLI::RuntimeError, which `dtf`'s main turns into the exit status 128 + signal (130 for Ctrl-C)
// without a further message.
[[noreturn]] inline void exitInterruptedTraining(const CLI::App& command, const std::string& at,
                                                 const std::string& checkpoint) {
  std::cout << std::flush;
  std::cerr << "dtf: interrupted (" << trainingInterruptName() << ") at " << at << "; checkpoint in " << checkpoint
            << "; resume with:\n  " << resumeCommandLine(command) << "\n";
  throw CLI::RuntimeError(interruptedExitStatus());
}

}  // namespace dtf::cli

// The data-parallel flags of the `dtf train ...` commands (nets/distributed/data_parallel.h), one
// definition for all four: rendezvous by --dist-url/--world-size/--rank or torchrun's variables
// (MASTER_ADDR, MASTER_PORT, WORLD_SIZE, RANK, LOCAL_RANK), or --procs N for N local processes.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "nets/distributed/data_parallel.h"

namespace dtf::options {

struct DistributedFlags {
  std::string url;
  int worldSize = 1, rank = 0, procs = 1;
  double timeoutSeconds = 300;
  // Tests of a dying rank: "R:S" makes rank R kill itself (SIGKILL) after its step S.
  std::string debugExitRankAfterStep;
};

inline void addDistributedOptions(CLI::App* cmd, DistributedFlags& flags) {
  cmd->add_option("--dist-url", flags.url,
                  "data-parallel rendezvous tcp://HOST:PORT (rank 0 serves it; empty: MASTER_ADDR/MASTER_PORT)")
      ->capture_default_str()
      ->group("Data-parallel");
  cmd->add_option("--world-size", flags.worldSize, "number of data-parallel processes (else WORLD_SIZE)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Data-parallel");
  cmd->add_option("--rank", flags.rank, "this process's rank, 0 = the one that writes (else RANK)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber)
      ->group("Data-parallel");
  cmd->add_option("--dist-timeout", flags.timeoutSeconds,
                  "seconds a rank waits for the others (rendezvous, each all-reduce) before failing")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Data-parallel");
  cmd->add_option("--procs", flags.procs,
                  "start N local processes of this command on loopback, ranks 0..N-1 (the global batch is split)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->group("Data-parallel");
  cmd->add_option("--debug-exit-rank-after-step", flags.debugExitRankAfterStep, "")->group("");
}

// The options these flags and the environment give (distributedFromEnvironment's checks), for a
// run on `device`.
inline nets::DistributedOptions distributedOptions(const DistributedFlags& flags, torch::Device device) {
  nets::DistributedOptions given;
  given.url = flags.url;
  given.worldSize = flags.worldSize;
  given.rank = flags.rank;
  given.timeoutSeconds = flags.timeoutSeconds;
  given.device = device;
  nets::DistributedOptions options = nets::distributedFromEnvironment(given);
  if (!flags.debugExitRankAfterStep.empty()) {
    const size_t colon = flags.debugExitRankAfterStep.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      const int rank = std::stoi(flags.debugExitRankAfterStep.substr(0, colon));
      const long step = std::stol(flags.debugExitRankAfterStep.substr(colon + 1));
      if (rank == options.rank) options.debugKillAfterStep = step;
    } catch (const std::exception&) {
      throw std::invalid_argument("--debug-exit-rank-after-step must be RANK:STEP, got \"" +
                                  flags.debugExitRankAfterStep + "\"");
    }
  }
  return options;
}

}  // namespace dtf::options

// `dtf train ... --procs N`: one machine's data-parallel run. This process becomes a supervisor
// that starts N processes of the same command (/proc/self/exe with this argv less --procs, plus
// --rank r --world-size N --dist-url tcp://127.0.0.1:<free port>), rank 0 with this process's
// stdout and stderr, the others with stdout to /dev/null (their errors still on stderr); it waits
// for all of them and, as soon as one exits non-zero or dies, stops the others (SIGTERM, then
// SIGKILL after 10 s) and fails naming that rank and its status. Also how a train command joins
// its group.
#pragma once
#include <memory>

#include "app/options/distributed_flags.h"

namespace dtf::cli {

// procs > 1: runs the N ranks as above and returns true once all ended with status 0 (throws
// std::runtime_error naming the first rank that failed otherwise); procs == 1: returns false and
// the caller trains in this process. --procs with --world-size/--rank/--dist-url is refused.
bool runLocalRanks(const options::DistributedFlags& flags);

// The group of this process from its flags and torchrun's variables (one process: a group of one).
std::shared_ptr<nets::DataParallelGroup> joinTrainingGroup(const options::DistributedFlags& flags, torch::Device device);

}  // namespace dtf::cli

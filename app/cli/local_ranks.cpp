#include "app/cli/local_ranks.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/training_interruption.h"
#include "core/common/text_file.h"

namespace dtf::cli {
namespace {

// A signal sent to the supervisor by kill(2) (a scheduler's SIGTERM), to be passed on to the
// ranks. One from the terminal (Ctrl-C) reaches every process of the foreground group, the ranks
// included, so it is not passed on (a second one would end them without their checkpoint).
std::atomic<int> forwardSignal{0};

extern "C" void onSupervisorSignal(int signal, siginfo_t* info, void*) {
  if (info && info->si_code == SI_USER) forwardSignal.store(signal);
}

std::vector<std::string> ownCommandLine() {
  const std::string bytes = readWholeFile("/proc/self/cmdline");
  std::vector<std::string> args;
  std::string current;
  for (char c : bytes) {
    if (c == '\0') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) args.push_back(current);
  return args;
}

// A port free on loopback now (the kernel's pick); rank 0's store binds it a moment later.
int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error(std::string("--procs: cannot open a socket: ") + std::strerror(errno));
  sockaddr_in address = {};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof(address);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("--procs: no free port on 127.0.0.1: " + why);
  }
  ::close(fd);
  return ntohs(address.sin_port);
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    const char* name = ::sigabbrev_np(signal);
    return "was killed by signal " + std::to_string(signal) + (name ? std::string(" (SIG") + name + ")" : "");
  }
  return "ended with status " + std::to_string(status);
}

// An exit of a rank that was interrupted (128 + SIGINT or SIGTERM): the others stop at the same
// step by themselves (the loop reduces the flag), rank 0 writing the checkpoint meanwhile.
bool interruptedExit(int status) {
  return WIFEXITED(status) && (WEXITSTATUS(status) == 128 + SIGINT || WEXITSTATUS(status) == 128 + SIGTERM);
}

}  // namespace

bool runLocalRanks(const options::DistributedFlags& flags) {
  if (flags.procs <= 1) return false;
  if (!flags.url.empty() || flags.worldSize != 1 || flags.rank != 0)
    throw std::invalid_argument("--procs starts its own ranks on this machine: give it without --dist-url, --world-size and --rank");
  const int procs = flags.procs;
  std::vector<std::string> base = ownCommandLine();
  std::vector<std::string> args;
  for (size_t i = 0; i < base.size(); ++i) {
    if (base[i] == "--procs") {
      ++i;
      continue;
    }
    if (base[i].rfind("--procs=", 0) == 0) continue;
    args.push_back(base[i]);
  }
  const std::string url = "tcp://127.0.0.1:" + std::to_string(freeLoopbackPort());
  // The ranks' resume hint names --procs N, not the rendezvous flags added here (that port is gone
  // by the time the user resumes).
  ::setenv(kLocalProcsVariable, std::to_string(procs).c_str(), 1);
  // torchrun's variables of an outer launcher must not override the ranks' own flags.
  for (const char* name : {"MASTER_ADDR", "MASTER_PORT", "WORLD_SIZE", "RANK", "LOCAL_RANK"}) ::unsetenv(name);
  // The cores shared out between the ranks (torch's default is every core in each of them),
  // unless OMP_NUM_THREADS or a rank's --threads says otherwise.
  if (!std::getenv("OMP_NUM_THREADS"))
    ::setenv("OMP_NUM_THREADS", std::to_string(std::max(1u, std::thread::hardware_concurrency() / procs)).c_str(), 1);

  struct sigaction action = {}, previousInt = {}, previousTerm = {};
  action.sa_sigaction = onSupervisorSignal;
  action.sa_flags = SA_SIGINFO | SA_RESTART;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt);
  sigaction(SIGTERM, &action, &previousTerm);
  forwardSignal.store(0);

  std::cout << std::flush;
  std::cerr << std::flush;
  std::vector<pid_t> pids(procs, -1);
  const pid_t supervisor = ::getpid();
  for (int rank = 0; rank < procs; ++rank) {
    std::vector<std::string> rankArgs = args;
    for (const std::string& extra : {std::string("--rank"), std::to_string(rank), std::string("--world-size"),
                                     std::to_string(procs), std::string("--dist-url"), url})
      rankArgs.push_back(extra);
    std::vector<char*> argv;
    for (std::string& a : rankArgs) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string localRank = "LOCAL_RANK=" + std::to_string(rank);
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int r = 0; r < rank; ++r) ::kill(pids[r], SIGKILL);
      throw std::runtime_error(std::string("--procs: cannot start rank ") + std::to_string(rank) + ": " + std::strerror(errno));
    }
    if (pid == 0) {
      // Only async-signal-safe calls between fork and exec. A rank outlives no supervisor.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != supervisor) ::_exit(127);
      if (rank > 0) {
        const int devnull = ::open("/dev/null", O_WRONLY);
        if (devnull >= 0) ::dup2(devnull, STDOUT_FILENO);
      }
      ::putenv(const_cast<char*>(localRank.c_str()));
      ::execv("/proc/self/exe", argv.data());
      ::_exit(127);
    }
    pids[rank] = pid;
  }

  // Waits for every rank; the first that fails (not an interruption) stops the others.
  int failedRank = -1, failedStatus = 0, interruptedStatus = 0;
  int running = procs;
  std::optional<std::chrono::steady_clock::time_point> killAt;
  while (running > 0) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      for (int rank = 0; rank < procs; ++rank) {
        if (pids[rank] != pid) continue;
        pids[rank] = -1;
        --running;
        if (status == 0) break;
        if (interruptedExit(status)) {
          interruptedStatus = WEXITSTATUS(status);
          break;
        }
        if (failedRank < 0) {
          failedRank = rank, failedStatus = status;
          for (pid_t other : pids)
            if (other > 0) ::kill(other, SIGTERM);
          killAt = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        }
        break;
      }
      continue;
    }
    if (const int signal = forwardSignal.exchange(0))
      for (pid_t other : pids)
        if (other > 0) ::kill(other, signal);
    if (killAt && std::chrono::steady_clock::now() > *killAt) {
      for (pid_t other : pids)
        if (other > 0) ::kill(other, SIGKILL);
      killAt.reset();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  sigaction(SIGINT, &previousInt, nullptr);
  sigaction(SIGTERM, &previousTerm, nullptr);
  if (failedRank >= 0)
    throw std::runtime_error("rank " + std::to_string(failedRank) + " of " + std::to_string(procs) + " " +
                             describeStatus(failedStatus) + "; stopped the other ranks");
  if (interruptedStatus) throw CLI::RuntimeError(interruptedStatus);
  return true;
}

std::shared_ptr<nets::DataParallelGroup> joinTrainingGroup(const options::DistributedFlags& flags, torch::Device device) {
  const nets::DistributedOptions options = options::distributedOptions(flags, device);
  if (options.worldSize > 1)
    std::cerr << "rank " << options.rank << " of " << options.worldSize << ": joining " << options.url << "\n";
  return nets::DataParallelGroup::connect(options);
}

}  // namespace dtf::cli

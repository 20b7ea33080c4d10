// Ctrl-C (SIGINT) and SIGTERM during training. The handler only raises a flag, all that a signal
// handler may safely do; the trainers read it between steps, write their checkpoint through their
// usual checkpoint code and return marked as interrupted, so that the command can say at which
// step it stopped and how to resume. A second signal while that checkpoint is being written ends
// the process at once with 128 + signal: checkpoint files are written atomically, so the previous
// checkpoint stays whole.
#pragma once
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <stdexcept>
#include <string>

namespace dtf {

namespace interrupt_detail {
// A lock-free atomic is async-signal-safe to store from a handler (a plain int is not).
inline std::atomic<int> pendingSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);
inline std::atomic<bool> scopeAlive{false};
inline struct sigaction previousInt, previousTerm;

extern "C" inline void onInterruptSignal(int signal) {
  int expected = 0;
  if (pendingSignal.compare_exchange_strong(expected, signal)) return;
  // The second signal: the user does not want to wait for the checkpoint. write and _exit are
  // async-signal-safe; std::exit and iostreams are not.
  const char message[] = "\ninterrupted again: exiting without waiting for the checkpoint\n";
  [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, message, sizeof message - 1);
  ::_exit(128 + signal);
}
}  // namespace interrupt_detail

// Installs the handlers for SIGINT and SIGTERM (each unless it is ignored) and clears the flag;
// the destructor puts the previous handlers back. One at a time (a second live scope throws
// std::logic_error).
class TrainingInterruptScope {
 public:
  TrainingInterruptScope() {
    using namespace interrupt_detail;
    if (scopeAlive.exchange(true)) throw std::logic_error("TrainingInterruptScope: one is already installed");
    pendingSignal = 0;
    struct sigaction action = {};
    action.sa_handler = onInterruptSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a read or write the signal lands in carries on instead of failing with EINTR.
    action.sa_flags = SA_RESTART;
    // A signal the parent ignores stays ignored (a shell without job control ignores SIGINT in
    // its background jobs, so that a Ctrl-C meant for the foreground leaves them running).
    auto install = [&](int signal, struct sigaction& previous) {
      sigaction(signal, nullptr, &previous);
      if (previous.sa_handler != SIG_IGN) sigaction(signal, &action, nullptr);
    };
    install(SIGINT, previousInt);
    install(SIGTERM, previousTerm);
  }
  ~TrainingInterruptScope() {
    using namespace interrupt_detail;
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
    scopeAlive = false;
  }
  TrainingInterruptScope(const TrainingInterruptScope&) = delete;
  TrainingInterruptScope& operator=(const TrainingInterruptScope&) = delete;
};

// True once SIGINT or SIGTERM arrived under a TrainingInterruptScope (or requestTrainingInterrupt).
inline bool trainingInterruptRequested() { return interrupt_detail::pendingSignal.load() != 0; }
// The signal that raised the flag (SIGINT, SIGTERM), 0 when none did.
inline int trainingInterruptSignal() { return interrupt_detail::pendingSignal.load(); }
// What the handler does, without a signal.
inline void requestTrainingInterrupt(int signal) { interrupt_detail::pendingSignal = signal; }
inline void clearTrainingInterrupt() { interrupt_detail::pendingSignal = 0; }
// 128 + the signal, the shell's status of a process ended by it (130 for Ctrl-C).
inline int interruptedExitStatus() {
  const int s = interrupt_detail::pendingSignal.load();
  return 128 + (s ? s : SIGINT);
}
// "Ctrl-C" or "SIGTERM".
inline std::string trainingInterruptName() {
  return interrupt_detail::pendingSignal.load() == SIGTERM ? "SIGTERM" : "Ctrl-C";
}

}  // namespace dtf

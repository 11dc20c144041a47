#pragma once
/// @file A small process supervisor: starts the nodes of a local cluster, restarts the ones
/// that crash (with exponential backoff), and stops them all cleanly.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace tcap {

/// One supervised program.
struct ProcessSpec {
  std::string name;               ///< for logs and the summary ("fusion", "edge-3")
  std::vector<std::string> argv;  ///< argv[0] is the executable's path
  std::string log_path;           ///< stdout and stderr go here (appended across restarts)
  /// Restart after a crash (non-zero exit or signal). A clean exit (0) is final.
  bool restart_on_failure = true;
  /// Non-zero exit codes that are final too: the process finished and said it failed
  /// (e.g. kExitNoPeople of tcap-fusion); a restart would only repeat it.
  std::vector<int> final_exit_codes;
};

/// Options of Supervisor.
struct SupervisorOptions {
  int max_restarts = 5;                                     ///< per process
  std::chrono::milliseconds first_backoff{250};            ///< doubles after every restart
  std::chrono::milliseconds max_backoff{4000};
  std::chrono::milliseconds stop_grace{5000};              ///< SIGTERM, then SIGKILL after this
};

/// State of one supervised process.
struct ProcessState {
  ProcessSpec spec;
  pid_t pid = -1;          ///< -1 when not running
  int restarts = 0;
  int last_exit_code = 0;  ///< exit status, or 128 + signal
  bool finished = false;   ///< exited cleanly, or out of restarts
  std::chrono::steady_clock::time_point restart_at{};
};

/// Runs a set of processes. Not thread-safe; call Poll() regularly from one thread.
class Supervisor {
 public:
  explicit Supervisor(SupervisorOptions options = {}) : options_(options) {}
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts a process now. @returns its index. @throws std::runtime_error if it cannot start.
  size_t Start(ProcessSpec spec);
  /// Reaps exited processes and restarts crashed ones whose backoff has passed.
  void Poll();
  /// Sends SIGTERM to every running process, waits up to stop_grace, then SIGKILLs the rest.
  void StopAll();
  /// Kills one process with `signal` (fault injection in tests, or stopping one node).
  void Signal(size_t index, int signal);

  const std::vector<ProcessState>& processes() const { return processes_; }
  bool Running(size_t index) const { return processes_[index].pid > 0; }

 private:
  void Launch(ProcessState& p);
  void Reaped(ProcessState& p, int status);

  SupervisorOptions options_;
  std::vector<ProcessState> processes_;
};

}  // namespace tcap

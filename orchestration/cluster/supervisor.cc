#include "orchestration/cluster/supervisor.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace tcap {

Supervisor::~Supervisor() { StopAll(); }

size_t Supervisor::Start(ProcessSpec spec) {
  ProcessState p;
  p.spec = std::move(spec);
  Launch(p);
  processes_.push_back(std::move(p));
  return processes_.size() - 1;
}

void Supervisor::Launch(ProcessState& p) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!p.spec.log_path.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, p.spec.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  std::vector<char*> argv;
  for (const auto& a : p.spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error("cannot start " + p.spec.name + " (" + p.spec.argv[0] + "): " + std::strerror(rc));
  p.pid = pid;
}

void Supervisor::Reaped(ProcessState& p, int status) {
  p.pid = -1;
  p.last_exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const bool final_code = std::find(p.spec.final_exit_codes.begin(), p.spec.final_exit_codes.end(),
                                    p.last_exit_code) != p.spec.final_exit_codes.end();
  if (p.last_exit_code == 0 || final_code || !p.spec.restart_on_failure || p.restarts >= options_.max_restarts) {
    p.finished = true;
    return;
  }
  auto backoff = options_.first_backoff * (1 << std::min(p.restarts, 16));
  backoff = std::min<std::chrono::milliseconds>(backoff, options_.max_backoff);
  p.restart_at = std::chrono::steady_clock::now() + backoff;
}

void Supervisor::Poll() {
  for (ProcessState& p : processes_) {
    if (p.pid > 0) {
      int status = 0;
      if (waitpid(p.pid, &status, WNOHANG) == p.pid) Reaped(p, status);
    } else if (!p.finished && std::chrono::steady_clock::now() >= p.restart_at) {
      ++p.restarts;
      Launch(p);
    }
  }
}

void Supervisor::Signal(size_t index, int signal) {
  if (processes_.at(index).pid > 0) kill(processes_[index].pid, signal);
}

void Supervisor::StopAll() {
  for (ProcessState& p : processes_) {
    p.finished = true;  // no restarts while stopping
    if (p.pid > 0) kill(p.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + options_.stop_grace;
  for (ProcessState& p : processes_) {
    while (p.pid > 0) {
      int status = 0;
      if (waitpid(p.pid, &status, WNOHANG) == p.pid) {
        p.last_exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        p.pid = -1;
      } else if (std::chrono::steady_clock::now() >= deadline) {
        kill(p.pid, SIGKILL);
        waitpid(p.pid, &status, 0);
        p.last_exit_code = 128 + SIGKILL;
        p.pid = -1;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
  }
}

}  // namespace tcap

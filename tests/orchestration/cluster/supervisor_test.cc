// The supervisor restarts crashed processes with backoff, leaves clean exits alone, and
// stops everything (SIGTERM, then SIGKILL) on request.
#include "orchestration/cluster/supervisor.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

namespace tcap {
namespace {

void PollFor(Supervisor& s, std::chrono::milliseconds duration) {
  const auto end = std::chrono::steady_clock::now() + duration;
  while (std::chrono::steady_clock::now() < end) {
    s.Poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

TEST(Supervisor, CrashedProcessIsRestartedUntilTheLimitWithGrowingBackoff) {
  SupervisorOptions o;
  o.max_restarts = 3;
  o.first_backoff = std::chrono::milliseconds(20);
  Supervisor s(o);
  s.Start({"crasher", {"/bin/sh", "-c", "exit 3"}, "", true, {}});
  PollFor(s, std::chrono::milliseconds(800));  // 20 + 40 + 80 ms of backoff, well inside
  const ProcessState& p = s.processes()[0];
  EXPECT_EQ(p.restarts, 3);
  EXPECT_TRUE(p.finished);
  EXPECT_EQ(p.last_exit_code, 3);
}

TEST(Supervisor, CleanExitIsFinalAndKilledProcessComesBack) {
  SupervisorOptions o;
  o.first_backoff = std::chrono::milliseconds(10);
  Supervisor s(o);
  s.Start({"done", {"/bin/true"}, "", true, {}});
  const size_t sleeper = s.Start({"sleeper", {"/bin/sleep", "30"}, "", true, {}});
  PollFor(s, std::chrono::milliseconds(200));
  EXPECT_TRUE(s.processes()[0].finished);
  EXPECT_EQ(s.processes()[0].restarts, 0);
  ASSERT_TRUE(s.Running(sleeper));
  const pid_t first = s.processes()[sleeper].pid;
  s.Signal(sleeper, SIGKILL);
  PollFor(s, std::chrono::milliseconds(300));
  EXPECT_TRUE(s.Running(sleeper));
  EXPECT_NE(s.processes()[sleeper].pid, first);
  EXPECT_EQ(s.processes()[sleeper].restarts, 1);
  EXPECT_EQ(s.processes()[sleeper].last_exit_code, 128 + SIGKILL);
}

TEST(Supervisor, StopAllEndsEverythingEvenWhatIgnoresSigterm) {
  SupervisorOptions o;
  o.stop_grace = std::chrono::milliseconds(300);
  Supervisor s(o);
  s.Start({"polite", {"/bin/sleep", "30"}, "", true, {}});
  s.Start({"stubborn", {"/bin/sh", "-c", "trap '' TERM; sleep 30"}, "", true, {}});
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto t0 = std::chrono::steady_clock::now();
  s.StopAll();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(3));
  EXPECT_FALSE(s.Running(0));
  EXPECT_FALSE(s.Running(1));
  EXPECT_EQ(s.processes()[0].last_exit_code, 128 + SIGTERM);
  EXPECT_EQ(s.processes()[1].last_exit_code, 128 + SIGKILL);
}

TEST(Supervisor, UnstartableProgramIsAClearError) {
  Supervisor s;
  try {
    s.Start({"ghost", {"/no/such/program"}, "", true, {}});
    // posix_spawn may report the failure through the child's exit code 127 instead.
    PollFor(s, std::chrono::milliseconds(100));
    EXPECT_EQ(s.processes()[0].last_exit_code, 127);
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/program"), std::string::npos);
  }
}

}  // namespace
}  // namespace tcap

#pragma once
// Hosts of their own for the multi-host tests: fusion and N edges, each in a network
// namespace joined by a veth pair to a bridge in a hub namespace (all made in SetUp and
// removed in TearDown), so DDS runs over unicast peers between addresses and a host's link
// can be cut. Needs root (CAP_NET_ADMIN); the test is skipped, and says so, without it.
// Traffic stays inside the namespaces made here.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/orchestration/process/process_test_util.h"

namespace tcap::testing_netns {

/// Runs a shell command quietly; true when it exits 0.
inline bool Sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()) == 0; }

/// A fixture holding hosts 0 (fusion) .. edges (the edges), a scratch folder dir_ and the
/// processes started in them (killed at TearDown when still running).
class NetnsRig : public ::testing::Test {
 protected:
  /// `edges` hosts for edges besides fusion's host 0.
  explicit NetnsRig(int edges) : edges_(edges) {}

  void SetUp() override {
    tag_ = std::to_string(getpid() % 100000);
    if (geteuid() != 0 || !Sh("ip netns add tc" + tag_ + "probe")) {
      GTEST_SKIP() << "needs root and `ip netns` (CAP_NET_ADMIN) to build the multi-host rig; skipped";
    }
    Sh("ip netns del tc" + tag_ + "probe");
    hub_ = "tc" + tag_ + "h";
    ASSERT_TRUE(Sh("ip netns add " + hub_));
    made_.push_back(hub_);
    ASSERT_TRUE(Sh("ip -n " + hub_ + " link add br0 type bridge && ip -n " + hub_ + " link set br0 up"));
    for (int i = 0; i <= edges_; ++i) {
      const std::string ns = Host(i), veth = Veth(i);
      ASSERT_TRUE(Sh("ip netns add " + ns));
      made_.push_back(ns);
      ASSERT_TRUE(Sh("ip -n " + hub_ + " link add " + veth + " type veth peer name eth0 netns " + ns));
      ASSERT_TRUE(Sh("ip -n " + hub_ + " link set " + veth + " master br0 up"));
      ASSERT_TRUE(Sh("ip -n " + ns + " addr add " + Address(i) + "/24 dev eth0 && ip -n " + ns +
                     " link set eth0 up && ip -n " + ns + " link set lo up"));
    }
    dir_ = std::filesystem::temp_directory_path() / ("tcap_netns_" + tag_);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    for (pid_t p : pids_) {  // only children still running: a reaped pid may be reused
      if (p > 0 && waitpid(p, nullptr, WNOHANG) == 0) kill(p, SIGKILL), waitpid(p, nullptr, 0);
    }
    for (const auto& ns : made_) Sh("ip netns del " + ns);
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  /// Host 0 is fusion, hosts 1..edges_ the edges.
  std::string Host(int i) const { return "tc" + tag_ + "n" + std::to_string(i); }
  /// The hub's end of host i's link.
  std::string Veth(int i) const { return "v" + tag_ + "n" + std::to_string(i); }
  static std::string Address(int i) { return "10.213.0." + std::to_string(i + 1); }
  /// Every host's address, comma separated (the nodes' --peers).
  std::string Peers() const {
    std::string peers;
    for (int i = 0; i <= edges_; ++i) peers += (i ? "," : "") + Address(i);
    return peers;
  }
  /// Cuts (up = false) or restores host i's link to the bridge; true when ip did it.
  bool SetLink(int host, bool up) {
    return Sh("ip -n " + hub_ + " link set " + Veth(host) + (up ? " up" : " down"));
  }

  /// Starts `args` (args[0] a path) in host `host`'s namespace, output to `log`. `ip netns
  /// exec` execs the program itself, so the pid is the node's: a signal to it reaches the node.
  pid_t SpawnIn(int host, std::vector<std::string> args, const std::string& log) {
    args.insert(args.begin(), {"/usr/sbin/ip", "netns", "exec", Host(host)});
    if (!std::filesystem::exists(args[0])) args[0] = "/sbin/ip";
    const pid_t pid = testing_process::SpawnLogged(std::move(args), log);
    pids_.push_back(pid);
    return pid;
  }

  int edges_;
  std::string tag_, hub_;
  std::vector<std::string> made_;
  std::vector<pid_t> pids_;
  std::filesystem::path dir_;
};

}  // namespace tcap::testing_netns

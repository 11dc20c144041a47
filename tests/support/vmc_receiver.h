#pragma once
/// @file Test support: a VMC receiver (liblo server threads on consecutive loopback ports)
/// that records what a VMC sender delivered: bundles per port with their arrival times,
/// the /VMC/Ext/T values, the bone names and how far any bone quaternion is from unit.

#include <lo/lo.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace tcap::unit {

class VmcReceiver {
 public:
  using Clock = std::chrono::steady_clock;

  /// Listens on `ports` consecutive free UDP ports (ok() is false when none were found).
  explicit VmcReceiver(int ports) {
    for (int attempt = 0; attempt < 20 && !ok(); ++attempt) {
      Close();
      base_ = 40000 + ports * ((::getpid() * 7 + attempt * 97) % (20000 / ports));
      for (int k = 0; k < ports; ++k) {
        lo_server_thread s = lo_server_thread_new(std::to_string(base_ + k).c_str(), nullptr);
        if (!s) break;
        servers_.push_back(s);
      }
      if (static_cast<int>(servers_.size()) == ports) ports_ = ports;
    }
    for (int k = 0; k < ports_; ++k) {
      handlers_.push_back(std::make_unique<Handler>(Handler{this, base_ + k}));
      lo_server_thread_add_method(servers_[k], "/VMC/Ext/OK", "i", OnOk, handlers_.back().get());
      lo_server_thread_add_method(servers_[k], "/VMC/Ext/T", "f", OnTime, handlers_.back().get());
      lo_server_thread_add_method(servers_[k], "/VMC/Ext/Bone/Pos", "sfffffff", OnBone, handlers_.back().get());
      lo_server_thread_start(servers_[k]);
    }
  }
  ~VmcReceiver() { Close(); }

  bool ok() const { return ports_ > 0; }
  int base_port() const { return base_; }
  /// Stops receiving (what arrived stays readable).
  void Stop() {
    for (lo_server_thread s : servers_) lo_server_thread_stop(s);
  }

  std::vector<Clock::time_point> Arrivals(int port) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = arrivals_.find(port);
    return it == arrivals_.end() ? std::vector<Clock::time_point>{} : it->second;
  }
  std::vector<double> Times(int port) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = times_.find(port);
    return it == times_.end() ? std::vector<double>{} : it->second;
  }
  std::set<std::string> Bones() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bones_;
  }
  int BoneMessages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return bone_messages_;
  }
  double WorstQuaternionError() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return worst_quaternion_error_;
  }

 private:
  struct Handler {
    VmcReceiver* receiver;
    int port;
  };
  static int OnOk(const char*, const char*, lo_arg**, int, lo_message, void* data) {
    auto* h = static_cast<Handler*>(data);
    std::lock_guard<std::mutex> lock(h->receiver->mutex_);
    h->receiver->arrivals_[h->port].push_back(Clock::now());
    return 0;
  }
  static int OnTime(const char*, const char*, lo_arg** argv, int, lo_message, void* data) {
    auto* h = static_cast<Handler*>(data);
    std::lock_guard<std::mutex> lock(h->receiver->mutex_);
    h->receiver->times_[h->port].push_back(argv[0]->f);
    return 0;
  }
  static int OnBone(const char*, const char*, lo_arg** argv, int, lo_message, void* data) {
    auto* h = static_cast<Handler*>(data);
    std::lock_guard<std::mutex> lock(h->receiver->mutex_);
    h->receiver->bones_.insert(&argv[0]->s);
    double n2 = 0;
    for (int i = 4; i < 8; ++i) n2 += static_cast<double>(argv[i]->f) * argv[i]->f;
    h->receiver->worst_quaternion_error_ = std::max(h->receiver->worst_quaternion_error_, std::abs(std::sqrt(n2) - 1));
    ++h->receiver->bone_messages_;
    return 0;
  }
  void Close() {
    for (lo_server_thread s : servers_) lo_server_thread_free(s);
    servers_.clear();
  }

  int base_ = 0, ports_ = 0;
  std::vector<lo_server_thread> servers_;
  std::vector<std::unique_ptr<Handler>> handlers_;
  mutable std::mutex mutex_;
  std::map<int, std::vector<Clock::time_point>> arrivals_;
  std::map<int, std::vector<double>> times_;
  std::set<std::string> bones_;
  int bone_messages_ = 0;
  double worst_quaternion_error_ = 0;
};

}  // namespace tcap::unit

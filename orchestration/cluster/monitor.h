#pragma once
/// @file `tcap monitor`: the cluster's health reports (health topic, 1 Hz per node) as a
/// per-node table in the terminal, redrawn every second, or printed once.

#include <atomic>
#include <chrono>
#include <map>
#include <ostream>
#include <string>

#include "common/dds/convert.h"
#include "common/dds/qos.h"
#include "orchestration/nodes/dds_args.h"
#include "orchestration/cli/command.h"

namespace tcap {

/// The latest health report of every node that reported, with the time it arrived. Pure
/// data (no DDS), so the rendering and the staleness rule are testable with made-up times.
class HealthTable {
 public:
  using Clock = std::chrono::steady_clock;

  /// A node is stale once its newest report is older than `stale_after` (default: the
  /// health topic's deadline, three report periods).
  explicit HealthTable(Clock::duration stale_after = std::chrono::nanoseconds(dds::kHealthDeadline));

  /// Keeps `report` as its node's latest, received at `received`.
  void Update(dds::HealthReport report, Clock::time_point received);

  /// Whether `node_id` has sent no report for more than stale_after at `now`; true for a
  /// node that never reported.
  bool IsStale(const std::string& node_id, Clock::time_point now) const;

  /// Nodes that reported at least once.
  size_t size() const { return nodes_.size(); }
  /// Whether no node reported yet.
  bool empty() const { return nodes_.empty(); }
  /// Of those, how many are stale at `now`.
  size_t StaleCount(Clock::time_point now) const;

  /// The table at `now`, one line per node and stage, nodes in id order: node, role, fps,
  /// frames, last frame, stage with p50/p90/p99/max (ms), queue depths, dropped, late, age
  /// of the report (s) and state ("ok" or "STALE"). Then, for each node reporting a
  /// calibration check (fusion), a line per camera: its residual median, p90 and shift (px)
  /// over the newest window, the residuals counted, and "ok" or "MOVED? (at about frame N)".
  /// Lines end with '\n'.
  std::string Render(Clock::time_point now) const;

 private:
  struct Entry {
    dds::HealthReport report;
    Clock::time_point received;
  };
  Clock::duration stale_after_;
  std::map<std::string, Entry> nodes_;
};

/// Arguments of `tcap monitor`.
struct MonitorArgs {
  DdsArgs dds;
  bool once = false;   ///< print the table once and exit instead of redrawing it
  double wait_s = 3;   ///< with `once`: longest wait for reports (s)
};

/// Runs the monitor until SIGINT/SIGTERM (live) or once. Live, the table is redrawn every
/// second, clearing the screen first when `out` is std::cout on a terminal. With
/// args.once it waits up to wait_s for reports, lingers a report period after the first
/// so every live node gets to report, prints the table and returns.
/// @return 0; 1 when `once` and no node reported; 2 on bad arguments or a DDS failure.
int RunMonitor(const MonitorArgs& args, std::ostream& out, std::ostream& err);

/// RunMonitor that ends when `stop` becomes true instead of on a signal (for embedding).
int RunMonitor(const MonitorArgs& args, std::ostream& out, std::ostream& err, const std::atomic<bool>& stop);

/// Registers `tcap monitor` (command.h).
void AddMonitorCommand(CLI::App& app, CommandAction* action);

}  // namespace tcap

#include "orchestration/cluster/monitor.h"

#include <CLI/CLI.hpp>
#include <memory>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string_view>
#include <optional>
#include <vector>

#include "common/dds/topics.h"
#include "common/dds/waitset.h"

namespace tcap {

HealthTable::HealthTable(Clock::duration stale_after) : stale_after_(stale_after) {}

void HealthTable::Update(dds::HealthReport report, Clock::time_point received) {
  const std::string id = report.node_id;
  nodes_.insert_or_assign(id, Entry{std::move(report), received});
}

bool HealthTable::IsStale(const std::string& node_id, Clock::time_point now) const {
  const auto it = nodes_.find(node_id);
  return it == nodes_.end() || now - it->second.received > stale_after_;
}

size_t HealthTable::StaleCount(Clock::time_point now) const {
  return static_cast<size_t>(
      std::count_if(nodes_.begin(), nodes_.end(), [&](const auto& n) { return IsStale(n.first, now); }));
}

namespace {

/// Column titles; `kRightAligned` marks the numeric ones.
constexpr const char* kColumns[] = {"node", "role", "fps",  "frames", "last", "stage", "p50",  "p90",
                                    "p99",  "max",  "queues", "dropped", "late", "age", "state"};
constexpr bool kRightAligned[] = {false, false, true, true, true, false, true, true,
                                  true,  true,  false, true, true, true, false};
constexpr size_t kColumnCount = std::size(kColumns);
using Row = std::vector<std::string>;

std::string Ms(double ms) { return fmt::format("{:.2f}", ms); }

/// "name=depth" for every queue, space separated ("-" when the node reports none).
std::string Queues(const std::vector<dds::NamedCount>& queues) {
  if (queues.empty()) return "-";
  std::string s;
  for (const auto& [name, depth] : queues) s += fmt::format("{}{}={}", s.empty() ? "" : " ", name, depth);
  return s;
}

/// Pads every cell to its column's widest entry; two spaces between columns, none at
/// the end of a line.
std::string Layout(const std::vector<Row>& rows) {
  std::vector<size_t> width(kColumnCount, 0);
  for (const Row& row : rows)
    for (size_t c = 0; c < kColumnCount; ++c) width[c] = std::max(width[c], row[c].size());
  std::string text;
  for (const Row& row : rows) {
    std::string line;
    for (size_t c = 0; c < kColumnCount; ++c) {
      if (c > 0) line += "  ";
      line += kRightAligned[c] ? fmt::format("{:>{}}", row[c], width[c]) : fmt::format("{:<{}}", row[c], width[c]);
    }
    line.erase(line.find_last_not_of(' ') + 1);
    text += line + "\n";
  }
  return text;
}

std::string Px(double px) { return std::isnan(px) ? "-" : fmt::format("{:.1f}", px); }

/// One line per camera of a node's calibration check (none when it reports no check).
std::string CalibrationLines(const std::string& node, const std::vector<dds::CameraCheckHealth>& cameras) {
  if (cameras.empty()) return "";
  size_t width = std::string_view("camera").size();
  for (const dds::CameraCheckHealth& c : cameras) width = std::max(width, c.camera.size());
  std::string text = fmt::format("calibration check of {}:\n  {:<{}}  {:>13}  {:>8}  {:>10}  {:>9}  state\n", node,
                                 "camera", width, "residual (px)", "p90 (px)", "shift (px)", "residuals");
  for (const dds::CameraCheckHealth& c : cameras) {
    const std::string state = c.moved ? fmt::format("MOVED? (at about frame {})", c.moved_at_frame) : "ok";
    text += fmt::format("  {:<{}}  {:>13}  {:>8}  {:>10}  {:>9}  {}\n", c.camera, width, Px(c.median_px), Px(c.p90_px),
                        Px(c.shift_px), c.count, state);
  }
  return text;
}

}  // namespace

std::string HealthTable::Render(Clock::time_point now) const {
  std::vector<Row> rows;
  rows.emplace_back(std::begin(kColumns), std::end(kColumns));
  for (const auto& [id, entry] : nodes_) {
    const dds::HealthReport& r = entry.report;
    const double age_s = std::chrono::duration<double>(now - entry.received).count();
    Row row = {id, r.role, fmt::format("{:.1f}", r.fps), std::to_string(r.frames), std::to_string(r.last_frame_id),
               "-", "-", "-", "-", "-", Queues(r.queue_depths), std::to_string(r.dropped), std::to_string(r.late),
               fmt::format("{:.1f}s", age_s), IsStale(id, now) ? "STALE" : "ok"};
    // The node's scalar columns go on its first line; each further stage gets a line of
    // its own with only the stage columns, so the table stays one row per stage.
    for (size_t s = 0; s < std::max<size_t>(1, r.stages.size()); ++s) {
      if (s > 0) row.assign(kColumnCount, "");
      if (s < r.stages.size()) {
        const dds::StageLatency& st = r.stages[s];
        row[5] = st.name;
        row[6] = Ms(st.p50_ms);
        row[7] = Ms(st.p90_ms);
        row[8] = Ms(st.p99_ms);
        row[9] = Ms(st.max_ms);
      }
      rows.push_back(row);
    }
  }
  std::string text = Layout(rows);
  for (const auto& [id, entry] : nodes_) text += CalibrationLines(id, entry.report.calibration);
  return text;
}

namespace {

using Clock = HealthTable::Clock;

/// One report period of the nodes (they publish health once a second).
constexpr std::chrono::seconds kReportPeriod{1};

/// A reader of the nodes' health reports on the domain the DDS flags name.
class HealthListener {
 public:
  explicit HealthListener(const DdsArgs& dds)
      : participant_(ParticipantFrom(dds)), topic_(participant_), reader_(participant_, topic_), data_(reader_),
        waitset_(participant_) {
    waitset_.Attach(data_, 1);
  }

  /// Waits for data until `until` (at most 100 ms, so a stop request is seen promptly), then
  /// takes every report into `table`.
  void WaitAndTake(Clock::time_point until, HealthTable* table) {
    waitset_.Wait(std::clamp<Clock::duration>(until - Clock::now(), Clock::duration::zero(),
                                              std::chrono::milliseconds(100)));
    reader_.Take([&](const tcap_NodeHealth& sample, const dds_sample_info_t&) {
      table->Update(dds::FromWire(sample), Clock::now());
    });
  }

 private:
  dds::Participant participant_;
  dds::Topic<tcap_NodeHealth> topic_;
  dds::Reader<tcap_NodeHealth> reader_;
  dds::ReadCondition data_;
  dds::WaitSet waitset_;
};

/// --once: collects reports for up to args.wait_s and prints the table once (1: no node reported).
int PrintOnce(const MonitorArgs& args, HealthListener* listener, const std::atomic<bool>& stop, std::ostream& out,
              std::ostream& err) {
  HealthTable table;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(args.wait_s));
  // Nodes report once a period and are discovered one by one: after the first report,
  // a period and a margin more lets every live node's next report arrive.
  std::optional<Clock::time_point> settled;
  while (!stop && Clock::now() < std::min(deadline, settled.value_or(deadline))) {
    listener->WaitAndTake(std::min(deadline, settled.value_or(deadline)), &table);
    if (!table.empty() && !settled) settled = Clock::now() + kReportPeriod + std::chrono::milliseconds(500);
  }
  if (table.empty()) {
    err << fmt::format("tcap monitor: no node reported on domain {} within {} s\n", args.dds.domain, args.wait_s);
    return 1;
  }
  out << table.Render(Clock::now()) << std::flush;
  return 0;
}

/// Live: redraws the table once a report period until `stop`.
int DrawLive(const MonitorArgs& args, HealthListener* listener, const std::atomic<bool>& stop, std::ostream& out) {
  HealthTable table;
  // Clearing the screen only makes sense on a terminal; piped, each table is appended.
  const bool tty = &out == &std::cout && isatty(STDOUT_FILENO) == 1;
  auto next_draw = Clock::now();
  while (!stop) {
    listener->WaitAndTake(next_draw, &table);
    const auto now = Clock::now();
    if (now < next_draw) continue;
    if (tty) out << "\x1b[H\x1b[2J";
    out << fmt::format("tcap monitor: domain {}, {} nodes, {} stale\n", args.dds.domain, table.size(),
                       table.StaleCount(now));
    out << (table.empty() ? std::string("(waiting for health reports)\n") : table.Render(now));
    if (!tty) out << "\n";
    out << std::flush;
    next_draw = now + kReportPeriod;  // after a stall, no burst of catch-up redraws
  }
  return 0;
}

}  // namespace

int RunMonitor(const MonitorArgs& args, std::ostream& out, std::ostream& err) {
  return RunMonitor(args, out, err, StopOnSignals());
}

int RunMonitor(const MonitorArgs& args, std::ostream& out, std::ostream& err, const std::atomic<bool>& stop) {
  if (!(args.wait_s >= 0) || args.wait_s > 3600) {
    err << "tcap monitor: --wait must be between 0 and 3600 s\n";
    return 2;
  }
  try {
    HealthListener listener(args.dds);
    return args.once ? PrintOnce(args, &listener, stop, out, err) : DrawLive(args, &listener, stop, out);
  } catch (const std::exception& e) {
    err << "tcap monitor: " << e.what() << "\n";
    return 2;
  }
}

void AddMonitorCommand(CLI::App& app, CommandAction* action) {
  auto args = std::make_shared<MonitorArgs>();
  CLI::App* cmd = app.add_subcommand("monitor", "Live per-node health table of a running cluster");
  cmd->add_flag("--once", args->once, "Print the table once and exit (1 if no node reported)");
  cmd->add_option("--wait", args->wait_s, "With --once: longest wait for reports (s)")
      ->check(CLI::Range(0.0, 3600.0))->capture_default_str();
  AddDdsFlags(*cmd, &args->dds);
  cmd->callback([action, args] {
    *action = [args] { return RunMonitor(*args, std::cout, std::cerr); };
  });
}

}  // namespace tcap

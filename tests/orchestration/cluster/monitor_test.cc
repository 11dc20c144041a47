// `tcap monitor`: the health table's rendering and staleness rule with hand-made reports
// and times, then the command end to end against a health writer over DDS (loopback).
#include "orchestration/cluster/monitor.h"

#include <gmock/gmock.h>

#include <cmath>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <sstream>
#include <thread>

#include "common/dds/config.h"
#include "common/dds/topics.h"
#include "orchestration/cli/cli.h"

namespace tcap {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using Clock = HealthTable::Clock;
using namespace std::chrono_literals;

dds::HealthReport FusionReport() {
  dds::HealthReport r;
  r.node_id = "fusion";
  r.role = "fusion";
  r.fps = 24.96;
  r.frames = 1234;
  r.last_frame_id = 1233;
  r.stages = {{"processing", 1.25, 2.5, 4.75, 9.5, 100}, {"end_to_end", 3.125, 5.5, 7.25, 12.0, 100}};
  r.queue_depths = {{"pending_frames", 2}};
  r.dropped = 7;
  r.late = 11;
  return r;
}

dds::HealthReport EdgeReport(const std::string& id) {
  dds::HealthReport r;
  r.node_id = id;
  r.role = "edge";
  r.fps = 25;
  r.frames = 1300;
  r.last_frame_id = 1299;
  r.stages = {{"publish", 0.05, 0.08, 0.125, 0.5, 1000}};
  return r;
}

/// The lines of `text` that contain `needle`.
std::vector<std::string> LinesWith(const std::string& text, const std::string& needle) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(needle) != std::string::npos) lines.push_back(line);
  return lines;
}

TEST(MonitorHealthTable, RendersEveryColumnAndOneLinePerStage) {
  HealthTable table;
  const auto t0 = Clock::time_point{} + 100s;
  table.Update(FusionReport(), t0);
  table.Update(EdgeReport("edge-0"), t0 + 500ms);
  const std::string text = table.Render(t0 + 1s);
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  for (const char* column : {"node", "role", "fps", "frames", "last", "stage", "p50", "p90", "p99", "max", "queues",
                             "dropped", "late", "age", "state"})
    EXPECT_THAT(header, HasSubstr(column));
  // Nodes in id order; fusion's second stage on a line of its own.
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 4) << text;
  const auto fusion = LinesWith(text, "fusion");
  ASSERT_EQ(fusion.size(), 1u);
  EXPECT_THAT(fusion[0], AllOf(HasSubstr("25.0"), HasSubstr("1234"), HasSubstr("1233"), HasSubstr("processing"),
                               HasSubstr("1.25"), HasSubstr("2.50"), HasSubstr("4.75"), HasSubstr("9.50"),
                               HasSubstr("pending_frames=2"), HasSubstr("  7  "), HasSubstr("  11  "),
                               HasSubstr("1.0s"), HasSubstr("ok")));
  const auto second_stage = LinesWith(text, "end_to_end");
  ASSERT_EQ(second_stage.size(), 1u);
  EXPECT_THAT(second_stage[0], AllOf(HasSubstr("3.12"), HasSubstr("5.50"), HasSubstr("7.25"), HasSubstr("12.00")));
  EXPECT_EQ(second_stage[0].find_first_not_of(' '), header.find("stage")) << "continuation line starts at the stage column";
  const auto edge = LinesWith(text, "edge-0");
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_THAT(edge[0], AllOf(HasSubstr("edge"), HasSubstr("publish"), HasSubstr("0.12"), HasSubstr("0.50"),
                             HasSubstr("0.5s"), HasSubstr("ok")));
  EXPECT_LT(text.find("edge-0"), text.find("fusion"));
}

TEST(MonitorHealthTable, FusionsCalibrationCheckIsALinePerCameraWithMovedFlagged) {
  HealthTable table;
  dds::HealthReport r = FusionReport();
  r.calibration = {{"cam0", 7.5, 20.25, 1.5, 1800, false, -1},
                   {"cam1", 22.0, 31.5, 20.75, 2100, true, 4321},
                   {"cam2", std::nan(""), std::nan(""), std::nan(""), 0, false, -1}};
  table.Update(r, Clock::time_point{});
  table.Update(EdgeReport("edge-0"), Clock::time_point{});
  const std::string text = table.Render(Clock::time_point{});
  ASSERT_EQ(LinesWith(text, "calibration check of fusion:").size(), 1u) << text;
  const auto header = LinesWith(text, "residual (px)");
  ASSERT_EQ(header.size(), 1u);
  EXPECT_THAT(header[0], AllOf(HasSubstr("camera"), HasSubstr("p90 (px)"), HasSubstr("shift (px)"),
                               HasSubstr("residuals"), HasSubstr("state")));
  const auto cam0 = LinesWith(text, "cam0"), cam1 = LinesWith(text, "cam1"), cam2 = LinesWith(text, "cam2");
  ASSERT_EQ(cam0.size(), 1u);
  ASSERT_EQ(cam1.size(), 1u);
  ASSERT_EQ(cam2.size(), 1u);
  EXPECT_THAT(cam0[0], AllOf(HasSubstr("7.5"), HasSubstr("20.2"), HasSubstr("1.5"), HasSubstr("1800"),
                             HasSubstr(" ok"), Not(HasSubstr("MOVED"))));
  EXPECT_THAT(cam1[0], AllOf(HasSubstr("22.0"), HasSubstr("31.5"), HasSubstr("20.8"), HasSubstr("2100"),
                             HasSubstr("MOVED? (at about frame 4321)")));
  EXPECT_THAT(cam2[0], AllOf(HasSubstr(" - "), HasSubstr(" ok")));  // nothing measured yet
  // Only fusion reports a check: no calibration lines for the edge.
  EXPECT_TRUE(LinesWith(text, "calibration check of edge-0").empty());
  EXPECT_GT(text.find("calibration check"), text.find("edge-0")) << "after the node table";
}

TEST(MonitorHealthTable, NodeWithoutStagesOrQueuesShowsDashes) {
  HealthTable table;
  dds::HealthReport r;
  r.node_id = "bare";
  r.role = "monitor";
  table.Update(r, Clock::time_point{});
  const auto lines = LinesWith(table.Render(Clock::time_point{}), "bare");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_THAT(lines[0], AllOf(HasSubstr("monitor"), HasSubstr(" - "), HasSubstr("0.0s"), HasSubstr("ok")));
}

TEST(MonitorHealthTable, NodeIsStaleAfterThreeSilentSeconds) {
  HealthTable table;
  const auto t0 = Clock::time_point{} + 10s;
  table.Update(EdgeReport("edge-0"), t0);
  table.Update(EdgeReport("edge-1"), t0 + 2s);
  EXPECT_FALSE(table.IsStale("edge-0", t0 + 3s));
  EXPECT_TRUE(table.IsStale("edge-0", t0 + 3s + 1ms));
  EXPECT_FALSE(table.IsStale("edge-1", t0 + 3s + 1ms));
  EXPECT_TRUE(table.IsStale("never-reported", t0));
  EXPECT_EQ(table.StaleCount(t0 + 3500ms), 1u);

  const std::string text = table.Render(t0 + 3500ms);
  EXPECT_THAT(LinesWith(text, "edge-0").at(0), AllOf(HasSubstr("STALE"), HasSubstr("3.5s")));
  EXPECT_THAT(LinesWith(text, "edge-1").at(0), AllOf(HasSubstr("ok"), Not(HasSubstr("STALE"))));

  // A fresh report brings the node back, and replaces the old one.
  dds::HealthReport again = EdgeReport("edge-0");
  again.frames = 4242;
  table.Update(again, t0 + 4s);
  EXPECT_FALSE(table.IsStale("edge-0", t0 + 4s));
  EXPECT_EQ(table.size(), 2u);
  EXPECT_THAT(LinesWith(table.Render(t0 + 4s), "edge-0").at(0), AllOf(HasSubstr("4242"), HasSubstr("ok")));
}

TEST(MonitorHealthTable, StaleAfterIsConfigurable) {
  HealthTable table(500ms);
  table.Update(EdgeReport("e"), Clock::time_point{});
  EXPECT_FALSE(table.IsStale("e", Clock::time_point{} + 500ms));
  EXPECT_TRUE(table.IsStale("e", Clock::time_point{} + 501ms));
}

/// A domain of this test process alone among the tests that use the default topic names
/// (cluster tests take 201..230).
int TestDomain() { return 150 + static_cast<int>(getpid() % 50); }

TEST(MonitorOnce, ShowsANodePublishingHealthOverDds) {
  const int domain = TestDomain();
  const std::string node = "edge-monitor-test-" + std::to_string(getpid());
  dds::Participant participant(domain, dds::LoopbackConfigXml());
  dds::Topic<tcap_NodeHealth> topic(participant);
  dds::Writer<tcap_NodeHealth> writer(participant, topic);
  // Like a node, but faster than 1 Hz so the test does not wait on the period.
  std::atomic<bool> done{false};
  std::thread publisher([&] {
    dds::HealthReport report = EdgeReport(node);
    while (!done) {
      ++report.frames;
      auto wire = dds::ToWire(report);
      writer.WriteStamped(*wire);
      std::this_thread::sleep_for(100ms);
    }
  });

  MonitorArgs args;
  args.dds.domain = domain;
  args.once = true;
  args.wait_s = 20;
  std::ostringstream out, err;
  const auto start = Clock::now();
  const int rc = RunMonitor(args, out, err);
  const auto took = Clock::now() - start;
  done = true;
  publisher.join();

  EXPECT_EQ(rc, 0) << err.str();
  const auto lines = LinesWith(out.str(), node);
  ASSERT_EQ(lines.size(), 1u) << out.str();
  EXPECT_THAT(lines[0], AllOf(HasSubstr("edge"), HasSubstr("publish"), HasSubstr("0.50"), HasSubstr("ok")));
  EXPECT_THAT(out.str(), Not(HasSubstr("\x1b["))) << "no terminal codes when not writing to a terminal";
  EXPECT_LT(took, 10s) << "--once returns a report period after the first report, not at --wait";
}

TEST(MonitorOnce, ExitsOneWhenNoNodeReported) {
  MonitorArgs args;
  args.dds.domain = TestDomain();
  args.once = true;
  args.wait_s = 0;  // nothing can arrive in no time, whatever else runs on this domain
  std::ostringstream out, err;
  EXPECT_EQ(RunMonitor(args, out, err), 1);
  EXPECT_THAT(err.str(), HasSubstr("no node reported on domain " + std::to_string(args.dds.domain)));
  EXPECT_EQ(out.str(), "");
}

TEST(MonitorOnce, RejectsANegativeWait) {
  MonitorArgs args;
  args.once = true;
  args.wait_s = -1;
  std::ostringstream out, err;
  EXPECT_EQ(RunMonitor(args, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("--wait"));
}

TEST(MonitorCli, MonitorSubcommandRunsTheMonitor) {
  const std::string domain = std::to_string(TestDomain());
  std::vector<std::string> words = {"tcap", "monitor", "--once", "--wait", "0", "--domain", domain, "--dds-config",
                                    "loopback"};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  const int rc = RunCli(static_cast<int>(argv.size()), argv.data());
  std::cerr.rdbuf(old);
  EXPECT_EQ(rc, 1);
  EXPECT_THAT(captured.str(), HasSubstr("tcap monitor: no node reported on domain " + domain));
}

}  // namespace
}  // namespace tcap

// tcap bench transport: a tiny rig over DDS prints every figure and loses no frame; the
// ddsperf output parser. Timings are reported by the bench, never asserted here.
#include <gtest/gtest.h>

#include <sstream>

#include "orchestration/bench/bench_transport.h"

namespace tcap {
namespace {

/// The whitespace-separated fields after `label` on its line of `text` ("" when absent).
std::vector<std::string> FieldsAfter(const std::string& text, const std::string& label) {
  const size_t at = text.find("\n" + label);
  if (at == std::string::npos) return {};
  const size_t begin = at + 1 + label.size();
  std::istringstream line(text.substr(begin, text.find('\n', begin) - begin));
  std::vector<std::string> fields;
  for (std::string f; line >> f;) fields.push_back(f);
  return fields;
}

TEST(BenchTransport, TinyRigReportsEveryFigureAndEveryFrame) {
  BenchTransportArgs args;
  args.cameras = 2;
  args.people = 1;
  args.fps = 30;
  args.seconds = 1;
  args.repeats = 1;
  args.domain = 231;         // above the ranges the DDS and cluster tests draw from
  args.ddsperf_seconds = 0;  // ddsperf needs over 2 s per run; the parser is tested below
  args.start_delay_s = 0.5;
  std::ostringstream out, err;
  ASSERT_EQ(RunBenchTransport(args, out, err), 0) << err.str();
  const std::string text = out.str();
  EXPECT_NE(text.find("bench transport: 2 cameras x 30 fps, 1 people, 30 frames (1 s) per run, 1 repeats"),
            std::string::npos)
      << text;
  for (const char* label :
       {"DDS capture->published p50 (ms)", "DDS capture->published p90 (ms)", "DDS capture->published p99 (ms)",
        "DDS capture->published max (ms)", "in-process processing p50 (ms)", "in-process processing p99 (ms)",
        "added latency p50 (ms)", "added latency p99 (ms)", "edge publish p50, slowest (ms)",
        "edge publish max (ms)", "fusion processing p50 (ms)",
        "fusion processing p99 (ms)", "fusion processing max (ms)", "incomplete frames",
        "max pending frames in fusion", "edge samples dropped"})
    EXPECT_EQ(FieldsAfter(text, label).size(), 2u) << label << "\n" << text;  // repeat 1, median
  const std::vector<std::string> produced = FieldsAfter(text, "frames produced (of 30)");
  ASSERT_EQ(produced.size(), 2u) << text;
  EXPECT_EQ(produced[0], "30");
  EXPECT_EQ(produced[1], "30");
  EXPECT_NE(text.find("\ntarget: added p50 < 1 ms"), std::string::npos) << text;
  EXPECT_NE(text.find("\nddsperf: skipped"), std::string::npos) << text;
}

TEST(BenchTransport, InvalidArgumentsExitWith2) {
  std::ostringstream out, err;
  BenchTransportArgs args;
  args.repeats = 0;
  EXPECT_EQ(RunBenchTransport(args, out, err), 2);
  args = {};
  args.domain = 500;
  EXPECT_EQ(RunBenchTransport(args, out, err), 2);
  args = {};
  args.cameras = 0;  // rejected by the synthetic world, whose message names the field
  EXPECT_EQ(RunBenchTransport(args, out, err), 2);
  EXPECT_NE(err.str().find("camera_count"), std::string::npos) << err.str();
}

TEST(BenchTransport, ParsesDdsperfPingDroppingTheWarmUpInterval) {
  const std::string output =
      "[18919] participant vm:18919: new (self)\n"
      "[18919] 2.002  vm:18918 size 12 mean 23.011us min 10.188us 50% 14.692us 90% 17.612us 99% 40.295us "
      "max 4023.031us cnt 21646\n"
      "[18919] 2.002  rss:7.7MB vcsw:9594 ivcsw:12071 recvUC:13%+20%\n"
      "[18919] 3.000  vm:18918 size 12 mean 20.000us min 10.249us 50% 14.000us 90% 16.000us 99% 40.000us "
      "max 2750.581us cnt 100\n"
      "[18919] 4.000  vm:18918 size 12 mean 30.000us min 10.219us 50% 15.000us 90% 17.000us 99% 30.000us "
      "max 3641.231us cnt 300\n";
  const std::optional<DdsperfLatency> l = ParseDdsperfPing(output);
  ASSERT_TRUE(l.has_value());
  EXPECT_EQ(l->intervals, 2);
  EXPECT_EQ(l->round_trips, 400);
  EXPECT_DOUBLE_EQ(l->mean_us, 27.5);  // (20 * 100 + 30 * 300) / 400
  EXPECT_DOUBLE_EQ(l->p50_us, 14.0);   // nearest-rank median of two: the lower
  EXPECT_DOUBLE_EQ(l->max_us, 3641.231);
  EXPECT_FALSE(ParseDdsperfPing("[1] participant vm:1: new (self)\n").has_value());
}

}  // namespace
}  // namespace tcap

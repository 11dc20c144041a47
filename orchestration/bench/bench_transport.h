#pragma once
/// @file `tcap bench transport`: the latency the DDS path adds to the body pipeline, with
/// Cyclone's own `ddsperf` ping-pong on the same machine as the yardstick.

#include <optional>
#include <ostream>
#include <string_view>
#include "orchestration/cli/command.h"

namespace tcap {

/// Arguments of RunBenchTransport.
struct BenchTransportArgs {
  int cameras = 8;            ///< cameras of the synthetic rig, one edge node each
  int people = 4;             ///< people in the synthetic world
  double fps = 30.0;          ///< frame rate of every edge (Hz)
  double seconds = 10.0;      ///< length of each run: fps * seconds frames
  int repeats = 3;            ///< independent runs; the report gives each and their median
  /// DDS domain of the runs and of ddsperf; -1 picks one from the process id so that two
  /// benches (or a bench and the tests) on one host do not share a domain.
  int domain = -1;
  /// Length of each ddsperf measurement (s); 0 skips ddsperf. ddsperf prints its first
  /// statistics after 2 s, so shorter runs measure nothing.
  double ddsperf_seconds = 5.0;
  /// Lead time from setting the common start to the first capture (s): room for the nodes
  /// to create their participants and match before frame 0 is due.
  double start_delay_s = 1.5;
};

/// Round-trip latency from one ddsperf ping run (microseconds).
struct DdsperfLatency {
  int intervals = 0;  ///< 1 s statistics lines used
  long long round_trips = 0;
  double mean_us = 0;  ///< weighted by each interval's round trips
  double p50_us = 0, p90_us = 0, p99_us = 0;  ///< median over the intervals' percentiles
  double max_us = 0;  ///< largest over the intervals
};

/// Parses the output of `ddsperf ping`: one "size S mean Xus min Xus 50% Xus 90% Xus
/// 99% Xus max Xus cnt N" line per second. The first interval is dropped when there are
/// more, since it holds discovery and warm-up. std::nullopt when no such line is present.
std::optional<DdsperfLatency> ParseDdsperfPing(std::string_view output);

/// In one process, `repeats` times: a FusionNode and one EdgeNode per camera of a
/// synthetic rig, each in its own thread, on one DDS domain with the loopback config and a
/// common start; the edges publish their camera's detections at `fps`. Then the same
/// frames go through FourDAssociator directly (no DDS), timed per frame. Prints, per repeat
/// and as the median over repeats: capture to skeletons published over DDS (p50/p90/p99/
/// max), in-process processing (p50/p99), their difference (the added latency), fusion's
/// own processing time, frames produced vs expected, incomplete frames and the most frames
/// waiting in fusion at once; then ddsperf's ping-pong round trip (two processes over
/// loopback UDP, and both ends in one process) when ddsperf is on PATH. Returns the exit
/// code: 0, 1 when a node failed, 2 on invalid arguments.
int RunBenchTransport(const BenchTransportArgs& args, std::ostream& out, std::ostream& err);

/// Registers `tcap bench transport` under the `bench` subcommand (command.h).
void AddBenchTransportCommand(CLI::App& bench, CommandAction* action);

}  // namespace tcap

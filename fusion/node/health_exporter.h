#pragma once
/// @file The cluster's health as a Prometheus endpoint: fusion feeds every node's health
/// report (its own included) into a HealthExporter, which serves them on HTTP /metrics.
///
/// Metrics (every one labelled by `node`, the reporting node's id):
///
/// | name                       | type    | extra labels              | value                          |
/// |----------------------------|---------|---------------------------|--------------------------------|
/// | tcap_node_up               | gauge   | role                      | 1 while reports come, 0 stale  |
/// | tcap_node_fps              | gauge   |                           | throughput of the last report  |
/// | tcap_node_last_frame       | gauge   |                           | newest frame the node finished |
/// | tcap_node_frames_total     | counter |                           | frames processed since start   |
/// | tcap_node_dropped_total    | counter |                           | samples dropped since start    |
/// | tcap_node_late_total       | counter |                           | samples/views past deadline    |
/// | tcap_node_frames_lost_total | counter |                          | frames never finished (lost)   |
/// | tcap_node_queue_depth      | gauge   | queue                     | current depth                  |
/// | tcap_stage_latency_ms      | gauge   | stage, quantile           | 0.5, 0.9, 0.99 and 1 (= max)   |
/// | tcap_stage_latency_samples | gauge   | stage                     | durations in the window        |
/// | tcap_node_counter_total    | counter | counter                   | each named counter as reported |
/// | tcap_camera_views_total    | counter | camera, outcome           | per-camera counters, see below |
/// | tcap_camera_residual_px    | gauge   | camera, stat              | calibration check, see below   |
/// | tcap_camera_residual_samples | gauge | camera                    | residuals in its newest window |
/// | tcap_camera_moved          | gauge   | camera                    | 1 once flagged as moved, else 0 |
/// | tcap_camera_moved_at_frame | gauge   | camera                    | frame it moved at about; -1    |
///
/// The `_total` values are counters although reports carry absolute counts: Prometheus'
/// rate() and increase() then apply, and a node restart (its count going down) shows as
/// a counter reset, which is what it is. Latencies are gauges of the node's own sliding
/// window percentiles, not Prometheus summaries, because the quantiles are computed on the
/// node and cannot be aggregated anyway.
///
/// Named counters whose name is `<outcome>_<camera>` or `<outcome>/<camera>` with outcome
/// one of late, lost, missing, received, rejected (e.g. fusion's "missing_3") are also exported
/// per camera as tcap_camera_views_total{camera="3",outcome="missing"}.
///
/// The calibration check (fusion's reports, calibration/check) exports each camera's
/// leave-one-out reprojection residuals of its newest window: stat "median", "p90" and
/// "shift" (the systematic part the check judges; NaN before a window was measured).

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "common/dds/convert.h"
#include "common/dds/qos.h"

namespace prometheus {
class Exposer;
class Registry;
}  // namespace prometheus

namespace tcap {

/// Where tcap-fusion serves /metrics when asked without an address (9464: the port
/// range Prometheus exporters conventionally use; loopback only, so nothing is exposed
/// to the network unless an address says so).
inline constexpr std::string_view kDefaultMetricsAddress = "127.0.0.1:9464";

/// The port of a civetweb listening address: "PORT", "HOST:PORT" or "[IPV6]:PORT".
/// @throws std::invalid_argument when the port is missing, not a number, or above 65535.
int MetricsPort(std::string_view address);

/// Serves the latest health report of every node as Prometheus metrics (see the file
/// comment). Update and ExpireStale may be called from any thread; scrapes are served by
/// the exporter's own threads.
class HealthExporter {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts serving /metrics on `bind_address` (e.g. "127.0.0.1:9464", "0.0.0.0:9464"),
  /// unless its port is 0: then nothing listens and serving() is false, but the metrics
  /// are still kept. A node is stale after `stale_after` without a report (default: the
  /// health topic's deadline). With a `token`, a scrape must present it as the HTTP basic
  /// auth password (any user name; Prometheus' `basic_auth: {password_file: ...}`); an
  /// address off loopback (common/io/http_access.h) must have one.
  /// @throws std::invalid_argument for a malformed address (MetricsPort) or an address off
  /// loopback without a token; std::runtime_error naming the address when it cannot be
  /// bound (e.g. port in use).
  explicit HealthExporter(const std::string& bind_address = std::string(kDefaultMetricsAddress),
                          Clock::duration stale_after = std::chrono::nanoseconds(dds::kHealthDeadline),
                          const std::string& token = {});
  /// Stops the HTTP server. This can take up to 2 s: civetweb's listener notices the stop
  /// only at the end of its fixed 2 s poll interval.
  ~HealthExporter();
  HealthExporter(const HealthExporter&) = delete;
  HealthExporter& operator=(const HealthExporter&) = delete;

  /// Whether an HTTP server is listening.
  bool serving() const { return exposer_ != nullptr; }
  /// The port listened on (0 when not serving).
  int port() const;

  /// What a scrape of /metrics returns now (Prometheus text format), also when not serving.
  std::string MetricsText() const;

  /// Sets every metric of `report.node_id` from `report`, received at `received`, and
  /// marks the node up.
  void Update(const dds::HealthReport& report, Clock::time_point received);
  /// Sets tcap_node_up to 0 for every node whose last report is older than stale_after at
  /// `now`. The other metrics keep their last values, so a dashboard shows where a node
  /// stood when it went silent.
  void ExpireStale(Clock::time_point now);

 private:
  struct Families;  // the metric families, built once in the registry
  struct NodeSeen {
    std::string role;
    Clock::time_point received;
  };

  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<Families> families_;
  std::unique_ptr<prometheus::Exposer> exposer_;  // after registry_: stops serving first
  Clock::duration stale_after_;
  std::mutex mutex_;  // guards nodes_ and the counter updates (read, then add)
  std::map<std::string, NodeSeen> nodes_;
};

}  // namespace tcap

#include "fusion/node/health_exporter.h"

#include <prometheus/counter.h>
#include <prometheus/exposer.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/registry.h>
#include <prometheus/text_serializer.h>

#include <array>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/io/host_port.h"
#include "common/io/http_access.h"

namespace tcap {

int MetricsPort(std::string_view address) {
  if (const std::optional<HostPort> parsed = ParseHostPort(address)) return parsed->port;
  if (!address.empty() && address.front() == '[')
    throw std::invalid_argument("metrics address '" + std::string(address) + "': expected [IPV6]:PORT");
  throw std::invalid_argument("metrics address '" + std::string(address) +
                              "': expected PORT, HOST:PORT or [IPV6]:PORT with a port of 0..65535");
}

struct HealthExporter::Families {
  using Gauges = prometheus::Family<prometheus::Gauge>;
  using Counters = prometheus::Family<prometheus::Counter>;
  explicit Families(prometheus::Registry& r)
      : up(Gauge(r, "tcap_node_up", "1 while the node's health reports keep coming, 0 once they stopped")),
        fps(Gauge(r, "tcap_node_fps", "Frames per second the node processed over its last report interval")),
        last_frame(Gauge(r, "tcap_node_last_frame", "Newest frame id the node finished")),
        queue_depth(Gauge(r, "tcap_node_queue_depth", "Current depth of one of the node's queues")),
        latency(Gauge(r, "tcap_stage_latency_ms", "Stage latency percentile over the node's sliding window (ms)")),
        samples(Gauge(r, "tcap_stage_latency_samples", "Durations in the stage's latency window")),
        frames(Counter(r, "tcap_node_frames_total", "Frames processed since the node started")),
        dropped(Counter(r, "tcap_node_dropped_total", "Samples dropped since the node started")),
        late(Counter(r, "tcap_node_late_total", "Samples or views that missed their deadline since the node started")),
        frames_lost(Counter(r, "tcap_node_frames_lost_total",
                            "Frames the node never finished since it started: an edge's frames not published "
                            "(skipped when behind), fusion's frame ids never assembled")),
        counter(Counter(r, "tcap_node_counter_total", "A named counter of the node's health report")),
        camera_views(Counter(r, "tcap_camera_views_total", "Per-camera view outcomes counted by the node")),
        residual(Gauge(r, "tcap_camera_residual_px",
                       "Calibration check: a camera's leave-one-out reprojection residual over its newest window (px)")),
        residual_samples(Gauge(r, "tcap_camera_residual_samples", "Calibration check: residuals in that window")),
        moved(Gauge(r, "tcap_camera_moved", "Calibration check: 1 once the camera was flagged as moved, else 0")),
        moved_at(Gauge(r, "tcap_camera_moved_at_frame", "Calibration check: the frame a moved camera moved at; -1")) {}

  static Gauges& Gauge(prometheus::Registry& r, const std::string& name, const std::string& help) {
    return prometheus::BuildGauge().Name(name).Help(help).Register(r);
  }
  static Counters& Counter(prometheus::Registry& r, const std::string& name, const std::string& help) {
    return prometheus::BuildCounter().Name(name).Help(help).Register(r);
  }

  // In the order the constructor registers them.
  Gauges &up, &fps, &last_frame, &queue_depth, &latency, &samples;
  Counters &frames, &dropped, &late, &frames_lost, &counter, &camera_views;
  Gauges &residual, &residual_samples, &moved, &moved_at;
};

namespace {

/// Brings a counter to `value`, an absolute count from a report. A count below the
/// counter's value means the node restarted: the series is recreated so that Prometheus
/// sees a counter reset rather than the old total.
void SetCounter(prometheus::Family<prometheus::Counter>& family, const prometheus::Labels& labels, double value) {
  prometheus::Counter* c = &family.Add(labels);
  if (value < c->Value()) {
    family.Remove(c);
    c = &family.Add(labels);
  }
  c->Increment(value - c->Value());
}

/// Splits a per-camera counter name ("missing_3", "late/cam3") into outcome and camera.
std::optional<std::pair<std::string, std::string>> CameraCounter(const std::string& name) {
  static constexpr std::array<std::string_view, 6> kOutcomes = {"late",     "lost",   "missing", "out_of_window",
                                                                 "received", "rejected"};
  for (const std::string_view outcome : kOutcomes) {
    if (name.size() > outcome.size() + 1 && name.starts_with(outcome) &&
        (name[outcome.size()] == '_' || name[outcome.size()] == '/'))
      return std::pair{std::string(outcome), name.substr(outcome.size() + 1)};
  }
  return std::nullopt;
}

}  // namespace

HealthExporter::HealthExporter(const std::string& bind_address, Clock::duration stale_after, const std::string& token)
    : registry_(std::make_shared<prometheus::Registry>()),
      families_(std::make_unique<Families>(*registry_)),
      stale_after_(stale_after) {
  if (MetricsPort(bind_address) == 0) return;
  RequireTokenOffLoopback("metrics address", bind_address, token, "give tcap-fusion --metrics-token-file FILE");
  try {
    // One thread serves scrapes; a second keeps /metrics answering while one is slow.
    exposer_ = std::make_unique<prometheus::Exposer>(bind_address, 2);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot serve Prometheus metrics on " + bind_address + ": " + e.what());
  }
  if (!token.empty())
    exposer_->RegisterAuth([token](const std::string&, const std::string& password) { return TokenMatches(password, token); },
                           "tcap metrics");
  exposer_->RegisterCollectable(registry_);
}

HealthExporter::~HealthExporter() = default;

int HealthExporter::port() const {
  if (!exposer_) return 0;
  const std::vector<int> ports = exposer_->GetListeningPorts();
  return ports.empty() ? 0 : ports.front();
}

std::string HealthExporter::MetricsText() const { return prometheus::TextSerializer().Serialize(registry_->Collect()); }

void HealthExporter::Update(const dds::HealthReport& report, Clock::time_point received) {
  const std::lock_guard lock(mutex_);
  Families& f = *families_;
  const std::string& node = report.node_id;
  auto [it, inserted] = nodes_.try_emplace(node, NodeSeen{report.role, received});
  if (!inserted && it->second.role != report.role) {
    // A node id now reporting another role: its old `up` series would otherwise linger.
    f.up.Remove(&f.up.Add({{"node", node}, {"role", it->second.role}}));
    it->second.role = report.role;
  }
  it->second.received = received;

  f.up.Add({{"node", node}, {"role", report.role}}).Set(1);
  f.fps.Add({{"node", node}}).Set(report.fps);
  f.last_frame.Add({{"node", node}}).Set(static_cast<double>(report.last_frame_id));
  SetCounter(f.frames, {{"node", node}}, static_cast<double>(report.frames));
  SetCounter(f.dropped, {{"node", node}}, static_cast<double>(report.dropped));
  SetCounter(f.late, {{"node", node}}, static_cast<double>(report.late));
  SetCounter(f.frames_lost, {{"node", node}}, static_cast<double>(report.frames_lost));
  for (const auto& [queue, depth] : report.queue_depths)
    f.queue_depth.Add({{"node", node}, {"queue", queue}}).Set(static_cast<double>(depth));
  for (const dds::StageLatency& s : report.stages) {
    for (const auto& [quantile, ms] : {std::pair{"0.5", s.p50_ms}, std::pair{"0.9", s.p90_ms},
                                       std::pair{"0.99", s.p99_ms}, std::pair{"1", s.max_ms}})
      f.latency.Add({{"node", node}, {"stage", s.name}, {"quantile", quantile}}).Set(ms);
    f.samples.Add({{"node", node}, {"stage", s.name}}).Set(s.count);
  }
  for (const auto& [name, value] : report.counters) {
    SetCounter(f.counter, {{"node", node}, {"counter", name}}, static_cast<double>(value));
    if (const auto camera = CameraCounter(name))
      SetCounter(f.camera_views, {{"node", node}, {"camera", camera->second}, {"outcome", camera->first}},
                 static_cast<double>(value));
  }
  for (const dds::CameraCheckHealth& c : report.calibration) {
    for (const auto& [stat, px] : {std::pair{"median", c.median_px}, std::pair{"p90", c.p90_px},
                                   std::pair{"shift", c.shift_px}})
      f.residual.Add({{"node", node}, {"camera", c.camera}, {"stat", stat}}).Set(px);
    f.residual_samples.Add({{"node", node}, {"camera", c.camera}}).Set(c.count);
    f.moved.Add({{"node", node}, {"camera", c.camera}}).Set(c.moved ? 1 : 0);
    f.moved_at.Add({{"node", node}, {"camera", c.camera}}).Set(static_cast<double>(c.moved_at_frame));
  }
}

void HealthExporter::ExpireStale(Clock::time_point now) {
  const std::lock_guard lock(mutex_);
  for (const auto& [node, seen] : nodes_)
    if (now - seen.received > stale_after_) families_->up.Add({{"node", node}, {"role", seen.role}}).Set(0);
}

}  // namespace tcap

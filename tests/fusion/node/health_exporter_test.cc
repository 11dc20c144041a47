// The Prometheus health exporter: metrics from hand-made reports, scraped over HTTP on
// 127.0.0.1 with a plain socket, and the fusion node serving the cluster's health.
#include "fusion/node/health_exporter.h"

#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

#include "common/dds/config.h"
#include "common/dds/topics.h"
#include "fusion/node/fusion_node.h"

namespace tcap {
namespace {

using ::testing::HasSubstr;
using Clock = HealthExporter::Clock;
using Labels = std::map<std::string, std::string>;
using namespace std::chrono_literals;

/// A socket on 127.0.0.1, closed on scope exit.
struct Socket {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  ~Socket() { close(fd); }
};

sockaddr_in Loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

/// A port free on 127.0.0.1 right now: the kernel's pick for port 0 (the exporter treats
/// port 0 as "off", so the test asks the kernel first).
int FreePort() {
  Socket s;
  sockaddr_in a = Loopback(0);
  if (bind(s.fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return -1;
  socklen_t len = sizeof a;
  getsockname(s.fd, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

/// An exporter on a free loopback port; retried because another process may take the
/// port between FreePort and the bind.
std::unique_ptr<HealthExporter> ServeOnFreePort() {
  for (int attempt = 0;; ++attempt) {
    try {
      return std::make_unique<HealthExporter>("127.0.0.1:" + std::to_string(FreePort()));
    } catch (const std::runtime_error&) {
      if (attempt == 4) throw;
    }
  }
}

/// GET `path` from 127.0.0.1:`port` over HTTP/1.0; returns the whole response ("" when
/// the connection failed).
std::string HttpGet(int port, const std::string& path, const std::string& headers = {}) {
  Socket s;
  const timeval timeout{5, 0};
  setsockopt(s.fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  sockaddr_in a = Loopback(port);
  if (connect(s.fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) return "";
  const std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n" + headers + "\r\n";
  if (send(s.fd, request.data(), request.size(), 0) != static_cast<ssize_t>(request.size())) return "";
  std::string response;
  char buffer[4096];
  for (ssize_t n; (n = recv(s.fd, buffer, sizeof buffer, 0)) > 0;) response.append(buffer, static_cast<size_t>(n));
  return response;
}

/// The value of sample `name{labels}` in Prometheus text `text` (labels matched as a set).
std::optional<double> Sample(const std::string& text, const std::string& name, const Labels& labels) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.compare(0, name.size() + 1, name + "{") != 0) continue;
    const size_t close = line.find('}');
    Labels found;
    std::istringstream pairs(line.substr(name.size() + 1, close - name.size() - 1));
    for (std::string pair; std::getline(pairs, pair, ',');) {
      const size_t eq = pair.find('=');
      found[pair.substr(0, eq)] = pair.substr(eq + 2, pair.size() - eq - 3);  // strip the quotes
    }
    if (found == labels) return std::stod(line.substr(close + 1));
  }
  return std::nullopt;
}

dds::HealthReport FusionReport() {
  dds::HealthReport r;
  r.node_id = "fusion";
  r.role = "fusion";
  r.fps = 24.5;
  r.frames = 1234;
  r.last_frame_id = 1233;
  r.stages = {{"processing", 1.25, 2.5, 4.75, 9.5, 100}};
  r.queue_depths = {{"pending_frames", 2}};
  r.dropped = 7;
  r.late = 11;
  r.counters = {{"missing_0", 3}, {"late/cam1", 5}, {"skeletons_received", 9}, {"lost_0", 13}};
  r.frames_lost = 10;
  r.calibration = {{"0", 7.5, 20.25, 1.5, 1800, false, -1}, {"1", 22.0, 31.5, 20.75, 2100, true, 4321}};
  return r;
}

TEST(HealthExporterAddress, ParsesThePort) {
  EXPECT_EQ(MetricsPort("127.0.0.1:9464"), 9464);
  EXPECT_EQ(MetricsPort("9464"), 9464);
  EXPECT_EQ(MetricsPort("0.0.0.0:0"), 0);
  EXPECT_EQ(MetricsPort("[::1]:80"), 80);
  EXPECT_EQ(MetricsPort(kDefaultMetricsAddress), 9464);
  for (const char* bad : {"", "host:", "host:x", "host:70000", "host:-1", "[::1]", "9464 "})
    EXPECT_THROW(MetricsPort(bad), std::invalid_argument) << bad;
}

TEST(HealthExporterServer, OffLoopbackWithoutATokenIsRefused) {
  try {
    HealthExporter exporter("0.0.0.0:" + std::to_string(FreePort()));
    FAIL() << "metrics on every interface without a token";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--metrics-token-file"), std::string::npos) << e.what();
  }
}

TEST(HealthExporterServer, WithATokenAScrapeWithoutItIsUnauthorised) {
  const std::string token = "0123456789abcdef0123";
  const int port = FreePort();
  HealthExporter exporter("0.0.0.0:" + std::to_string(port), std::chrono::seconds(3), token);
  exporter.Update(FusionReport(), HealthExporter::Clock::now());
  EXPECT_NE(HttpGet(port, "/metrics").find("401"), std::string::npos);
  // Basic auth "tcap:<wrong>" and "tcap:<token>" (base64 of the user:password pair).
  EXPECT_NE(HttpGet(port, "/metrics", "Authorization: Basic dGNhcDp3cm9uZw==\r\n").find("401"), std::string::npos);
  const std::string ok = HttpGet(port, "/metrics", "Authorization: Basic dGNhcDowMTIzNDU2Nzg5YWJjZGVmMDEyMw==\r\n");
  EXPECT_NE(ok.find("200 OK"), std::string::npos) << ok;
  EXPECT_NE(ok.find("tcap_node_up"), std::string::npos);
}

TEST(HealthExporterServer, PortZeroServesNothing) {
  HealthExporter exporter("127.0.0.1:0");
  EXPECT_FALSE(exporter.serving());
  EXPECT_EQ(exporter.port(), 0);
  exporter.Update(FusionReport(), Clock::now());  // still accepted, just not served
  EXPECT_EQ(Sample(exporter.MetricsText(), "tcap_node_up", {{"node", "fusion"}, {"role", "fusion"}}), 1.0);
}

TEST(HealthExporterServer, PortInUseIsAnErrorNamingTheAddress) {
  Socket listener;
  sockaddr_in a = Loopback(0);
  ASSERT_EQ(bind(listener.fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(listen(listener.fd, 1), 0);
  socklen_t len = sizeof a;
  getsockname(listener.fd, reinterpret_cast<sockaddr*>(&a), &len);
  const std::string address = "127.0.0.1:" + std::to_string(ntohs(a.sin_port));
  try {
    HealthExporter exporter(address);
    FAIL() << "bound a port that is in use";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(address));
  }
}

TEST(HealthExporterServer, ScrapeReturnsTheReportAsLabelledMetrics) {
  const auto exporter = ServeOnFreePort();
  ASSERT_TRUE(exporter->serving());
  ASSERT_GT(exporter->port(), 0);
  exporter->Update(FusionReport(), Clock::now());

  const std::string response = HttpGet(exporter->port(), "/metrics");
  ASSERT_THAT(response, HasSubstr("200 OK"));
  const Labels node = {{"node", "fusion"}};
  EXPECT_EQ(Sample(response, "tcap_node_up", {{"node", "fusion"}, {"role", "fusion"}}), 1.0);
  EXPECT_EQ(Sample(response, "tcap_node_fps", node), 24.5);
  EXPECT_EQ(Sample(response, "tcap_node_last_frame", node), 1233.0);
  EXPECT_EQ(Sample(response, "tcap_node_frames_total", node), 1234.0);
  EXPECT_EQ(Sample(response, "tcap_node_dropped_total", node), 7.0);
  EXPECT_EQ(Sample(response, "tcap_node_late_total", node), 11.0);
  EXPECT_EQ(Sample(response, "tcap_node_frames_lost_total", node), 10.0);
  EXPECT_EQ(Sample(response, "tcap_camera_views_total", {{"node", "fusion"}, {"camera", "0"}, {"outcome", "lost"}}), 13.0);
  EXPECT_EQ(Sample(response, "tcap_node_queue_depth", {{"node", "fusion"}, {"queue", "pending_frames"}}), 2.0);
  for (const auto& [quantile, ms] : {std::pair{"0.5", 1.25}, std::pair{"0.9", 2.5}, std::pair{"0.99", 4.75},
                                     std::pair{"1", 9.5}})
    EXPECT_EQ(Sample(response, "tcap_stage_latency_ms", {{"node", "fusion"}, {"stage", "processing"}, {"quantile", quantile}}),
              ms) << quantile;
  EXPECT_EQ(Sample(response, "tcap_stage_latency_samples", {{"node", "fusion"}, {"stage", "processing"}}), 100.0);
  EXPECT_EQ(Sample(response, "tcap_node_counter_total", {{"node", "fusion"}, {"counter", "skeletons_received"}}), 9.0);
  EXPECT_EQ(Sample(response, "tcap_camera_views_total", {{"node", "fusion"}, {"camera", "0"}, {"outcome", "missing"}}), 3.0);
  EXPECT_EQ(Sample(response, "tcap_camera_views_total", {{"node", "fusion"}, {"camera", "cam1"}, {"outcome", "late"}}), 5.0);
  EXPECT_FALSE(Sample(response, "tcap_camera_views_total",
                      {{"node", "fusion"}, {"camera", "received"}, {"outcome", "skeletons"}}).has_value());
  for (const auto& [camera, median, p90, shift] : {std::tuple{"0", 7.5, 20.25, 1.5}, std::tuple{"1", 22.0, 31.5, 20.75}}) {
    EXPECT_EQ(Sample(response, "tcap_camera_residual_px", {{"node", "fusion"}, {"camera", camera}, {"stat", "median"}}),
              median);
    EXPECT_EQ(Sample(response, "tcap_camera_residual_px", {{"node", "fusion"}, {"camera", camera}, {"stat", "p90"}}), p90);
    EXPECT_EQ(Sample(response, "tcap_camera_residual_px", {{"node", "fusion"}, {"camera", camera}, {"stat", "shift"}}),
              shift);
  }
  EXPECT_EQ(Sample(response, "tcap_camera_residual_samples", {{"node", "fusion"}, {"camera", "1"}}), 2100.0);
  EXPECT_EQ(Sample(response, "tcap_camera_moved", {{"node", "fusion"}, {"camera", "0"}}), 0.0);
  EXPECT_EQ(Sample(response, "tcap_camera_moved", {{"node", "fusion"}, {"camera", "1"}}), 1.0);
  EXPECT_EQ(Sample(response, "tcap_camera_moved_at_frame", {{"node", "fusion"}, {"camera", "1"}}), 4321.0);
  EXPECT_THAT(response, HasSubstr("# TYPE tcap_node_frames_total counter"));
  EXPECT_THAT(response, HasSubstr("# TYPE tcap_node_fps gauge"));
  EXPECT_EQ(HttpGet(exporter->port(), "/metrics").find("200 OK") != std::string::npos, true) << "serves repeatedly";
}

TEST(HealthExporterServer, NodeIsDownAfterThreeSilentSecondsAndUpAgainOnReport) {
  HealthExporter exporter("127.0.0.1:0");
  const auto t0 = Clock::time_point{} + 10s;
  exporter.Update(FusionReport(), t0);
  const Labels up = {{"node", "fusion"}, {"role", "fusion"}};
  exporter.ExpireStale(t0 + 3s);
  EXPECT_EQ(Sample(exporter.MetricsText(), "tcap_node_up", up), 1.0);
  exporter.ExpireStale(t0 + 3s + 1ms);
  EXPECT_EQ(Sample(exporter.MetricsText(), "tcap_node_up", up), 0.0);
  EXPECT_EQ(Sample(exporter.MetricsText(), "tcap_node_fps", {{"node", "fusion"}}), 24.5) << "last values kept";
  exporter.Update(FusionReport(), t0 + 4s);
  EXPECT_EQ(Sample(exporter.MetricsText(), "tcap_node_up", up), 1.0);
}

TEST(HealthExporterServer, CountsGoingDownAreACounterResetAndRoleChangesReplaceUp) {
  HealthExporter exporter("127.0.0.1:0");
  dds::HealthReport r = FusionReport();
  exporter.Update(r, Clock::now());
  r.frames = 10;  // the node restarted
  r.role = "edge";
  exporter.Update(r, Clock::now());
  const std::string text = exporter.MetricsText();
  EXPECT_EQ(Sample(text, "tcap_node_frames_total", {{"node", "fusion"}}), 10.0);
  EXPECT_EQ(Sample(text, "tcap_node_up", {{"node", "fusion"}, {"role", "edge"}}), 1.0);
  EXPECT_FALSE(Sample(text, "tcap_node_up", {{"node", "fusion"}, {"role", "fusion"}}).has_value());
}

/// A two-camera rig (the least fusion accepts); the test sends it no detections.
std::vector<Camera> TwoCameras() {
  Eigen::Matrix3d K;
  K << 1000, 0, 320, 0, 1000, 240, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> first = Eigen::Matrix<double, 3, 4>::Identity(), second = first;
  second(0, 3) = -1;  // one metre to the side
  return {Camera("0", K, first, 640, 480), Camera("1", K, second, 640, 480)};
}

TEST(HealthExporterFusion, FusionNodeServesEveryNodesHealth) {
  const int domain = 150 + static_cast<int>((getpid() + 17) % 50);  // default topic names: a domain of our own
  const std::string pid = std::to_string(getpid());
  const int port = FreePort();
  FusionNodeOptions options;
  options.node_id = "fusion-test-" + pid;
  options.metrics_address = "127.0.0.1:" + std::to_string(port);
  options.idle_timeout_s = 10;
  options.dds.domain_id = static_cast<dds_domainid_t>(domain);
  options.dds.config = dds::LoopbackConfigXml();
  FusionNode node(options, TwoCameras());
  std::atomic<bool> stop{false};
  std::string failure;
  std::atomic<bool> ended{false};
  std::thread fusion([&] {
    try {
      node.Run(stop);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    ended = true;
  });

  dds::Participant participant(domain, dds::LoopbackConfigXml());
  dds::Topic<tcap_NodeHealth> topic(participant);
  dds::Writer<tcap_NodeHealth> writer(participant, topic);
  dds::HealthReport edge;
  edge.node_id = "edge-test-" + pid;
  edge.role = "edge";
  edge.frames = 321;
  std::string text;
  const auto end = Clock::now() + 20s;
  // Until both this test's edge report and fusion's own (after its first second) show.
  while (Clock::now() < end && !ended) {
    auto wire = dds::ToWire(edge);
    writer.WriteStamped(*wire);
    std::this_thread::sleep_for(200ms);
    text = HttpGet(port, "/metrics");
    if (Sample(text, "tcap_node_up", {{"node", options.node_id}, {"role", "fusion"}}) &&
        Sample(text, "tcap_node_frames_total", {{"node", edge.node_id}}))
      break;
  }
  stop = true;
  fusion.join();
  ASSERT_EQ(failure, "");
  EXPECT_EQ(Sample(text, "tcap_node_up", {{"node", edge.node_id}, {"role", "edge"}}), 1.0) << text;
  EXPECT_EQ(Sample(text, "tcap_node_frames_total", {{"node", edge.node_id}}), 321.0);
  EXPECT_EQ(Sample(text, "tcap_node_up", {{"node", options.node_id}, {"role", "fusion"}}), 1.0);
  EXPECT_TRUE(Sample(text, "tcap_node_queue_depth", {{"node", options.node_id}, {"queue", "pending_frames"}}));
  EXPECT_EQ(Sample(text, "tcap_camera_views_total", {{"node", options.node_id}, {"camera", "0"}, {"outcome", "missing"}}),
            0.0);
  EXPECT_EQ(HttpGet(port, "/metrics"), "") << "the endpoint goes away with the node";
}

}  // namespace
}  // namespace tcap

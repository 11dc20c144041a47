// The viewer's server over loopback with civetweb's own clients: the page and three.js
// over HTTP (nothing outside the three.js folder), the scene on connecting to /ws, replies
// to a client's requests and broadcasts to every client.
#include "fusion/viewer/viewer_server.h"

#include <civetweb.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tcap::viewer {
namespace {

namespace fs = std::filesystem;

/// A three.js folder with the two files the page imports.
fs::path FakeThree() {
  const fs::path dir = fs::temp_directory_path() / ("tcap_viewer_three_" + std::to_string(getpid()));
  fs::create_directories(dir / "build");
  fs::create_directories(dir / "examples/jsm/controls");
  std::ofstream(dir / "build/three.module.js") << "export const REVISION = 'test';";
  std::ofstream(dir / "examples/jsm/controls/OrbitControls.js") << "export class OrbitControls {}";
  std::ofstream(dir.parent_path() / "tcap_viewer_secret.txt") << "secret";
  return dir;
}

/// HTTP GET of `uri`: the status and body.
std::pair<int, std::string> Get(int port, const std::string& uri) {
  char error[256] = "";
  mg_connection* conn =
      mg_download("127.0.0.1", port, 0, error, sizeof error, "GET %s HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n", uri.c_str());
  if (conn == nullptr) return {-1, error};
  const int status = mg_get_response_info(conn)->status_code;
  std::string body;
  char buffer[4096];
  for (int n; (n = mg_read(conn, buffer, sizeof buffer)) > 0;) body.append(buffer, n);
  mg_close_connection(conn);
  return {status, body};
}

/// A WebSocket client recording the text messages it receives.
struct Client {
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<std::string> messages;
  mg_connection* conn = nullptr;

  static int OnData(mg_connection*, int bits, char* data, size_t size, void* self_ptr) {
    auto* self = static_cast<Client*>(self_ptr);
    if ((bits & 0x0f) == MG_WEBSOCKET_OPCODE_TEXT) {
      std::lock_guard lock(self->mutex);
      self->messages.emplace_back(data, size);
      self->arrived.notify_all();
    }
    return 1;
  }
  explicit Client(int port) {
    char error[256] = "";
    conn = mg_connect_websocket_client("127.0.0.1", port, 0, error, sizeof error, "/ws", nullptr, &Client::OnData,
                                       nullptr, this);
  }
  ~Client() {
    if (conn) mg_close_connection(conn);
  }
  /// Waits until `count` messages arrived (at most 10 s); returns them.
  std::vector<std::string> WaitFor(size_t count) {
    std::unique_lock lock(mutex);
    arrived.wait_for(lock, std::chrono::seconds(10), [&] { return messages.size() >= count; });
    return messages;
  }
};

ViewerServerOptions Options() {
  ViewerServerOptions options;
  options.address = "127.0.0.1:0";
  options.three_dir = FakeThree().string();
  return options;
}

TEST(ViewerServerOptions, ValidateNamesTheFieldAndTheFix) {
  ViewerServerOptions options = Options();
  options.Validate();
  for (const char* bad : {"127.0.0.1", "127.0.0.1:99999", ":80", "host:port"}) {
    options.address = bad;
    EXPECT_THROW(options.Validate(), std::invalid_argument) << bad;
  }
  options = Options();
  options.three_dir = "/nonexistent";
  try {
    options.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scripts/fetch_models.sh"), std::string::npos) << e.what();
  }
}

TEST(ViewerServerOptions, OffLoopbackNeedsAToken) {
  ViewerServerOptions options = Options();
  options.address = "0.0.0.0:0";
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options.token = "0123456789abcdef";
  EXPECT_NO_THROW(options.Validate());
}

TEST(ViewerServer, WithATokenOnlyTheTokenOrItsCookieGetsIn) {
  ViewerServerOptions options = Options();
  options.token = "0123456789abcdef";
  const ViewerServer server(options, "{}");
  EXPECT_EQ(Get(server.port(), "/").first, 401);
  EXPECT_EQ(Get(server.port(), "/?token=wrong").first, 401);
  EXPECT_EQ(Get(server.port(), "/three/build/three.module.js").first, 401);
  EXPECT_EQ(Get(server.port(), "/?token=0123456789abcdef").first, 200);
  Client refused(server.port());
  EXPECT_EQ(refused.conn, nullptr) << "the WebSocket without the token";
  char error[256] = "";
  mg_connection* conn = mg_download("127.0.0.1", server.port(), 0, error, sizeof error,
                                    "GET /viewer.js HTTP/1.0\r\nHost: 127.0.0.1\r\nCookie: tcap_viewer_token=%s\r\n\r\n",
                                    options.token.c_str());
  ASSERT_NE(conn, nullptr) << error;
  EXPECT_EQ(mg_get_response_info(conn)->status_code, 200);
  mg_close_connection(conn);
}

TEST(ViewerServer, ServesThePageAndThreeJsAndNothingElse) {
  const ViewerServer server(Options(), "{}");
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  const auto [status, page] = Get(server.port(), "/");
  EXPECT_EQ(status, 200);
  EXPECT_NE(page.find("importmap"), std::string::npos);
  EXPECT_NE(Get(server.port(), "/viewer.js").second.find("WebSocket"), std::string::npos);
  EXPECT_EQ(Get(server.port(), "/three/build/three.module.js"),
            std::make_pair(200, std::string("export const REVISION = 'test';")));
  EXPECT_EQ(Get(server.port(), "/three/../tcap_viewer_secret.txt").first, 404);
  EXPECT_EQ(Get(server.port(), "/nothing.js").first, 404);
}

TEST(ViewerServer, SendsTheSceneAnswersRequestsAndBroadcasts) {
  ViewerServer server(Options(), R"({"type":"scene"})",
                      [](const std::string& m) { return m == "ping" ? std::string("pong") : std::string(); });
  Client a(server.port()), b(server.port());
  ASSERT_NE(a.conn, nullptr);
  ASSERT_NE(b.conn, nullptr);
  EXPECT_EQ(a.WaitFor(1).at(0), R"({"type":"scene"})");
  EXPECT_EQ(b.WaitFor(1).at(0), R"({"type":"scene"})");
  for (int i = 0; i < 50 && server.clients() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(server.clients(), 2);
  mg_websocket_client_write(a.conn, MG_WEBSOCKET_OPCODE_TEXT, "ping", 4);
  EXPECT_EQ(a.WaitFor(2).at(1), "pong");  // the reply goes to the asker only
  server.Broadcast("frame 1");
  EXPECT_EQ(b.WaitFor(2).at(1), "frame 1");
  EXPECT_EQ(a.WaitFor(3).at(2), "frame 1");
  EXPECT_EQ(server.sent(), 1);
}

}  // namespace
}  // namespace tcap::viewer

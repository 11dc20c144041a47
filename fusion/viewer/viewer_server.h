#pragma once
/// @file The 3D web viewer's server (civetweb): HTTP serves the page (web/index.html and
/// web/viewer.js, built into the binary) and three.js from a local npm folder (nothing from
/// the internet); a WebSocket at /ws sends each client the scene on connecting, then frames
/// (viewer_frame.h). Live, the owner Broadcast()s each frame; for a finished run the page
/// asks for frames ({"get": f}) and the owner's MessageHandler answers.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>

struct mg_context;
struct mg_connection;

namespace tcap::viewer {

/// Where the viewer listens and where it finds three.js.
struct ViewerServerOptions {
  /// HOST:PORT to listen on. Default loopback only: the viewer has no authentication.
  /// Port 0 picks a free port (ViewerServer::port()).
  std::string address = "127.0.0.1:8088";
  /// The npm package folder of three (build/three.module.js, examples/jsm/controls/
  /// OrbitControls.js); default: the build's build/npm/node_modules/three, which
  /// scripts/fetch_models.sh fills.
  std::string three_dir = DefaultThreeDir();
  /// Required when `address` is off loopback (common/io/http_access.h): the browser opens
  /// http://HOST:PORT/?token=TOKEN once, the answer sets a same-site cookie, and every
  /// request and the WebSocket without the token or the cookie gets 401. Empty: no check.
  std::string token;

  /// The build's three.js folder (see three_dir).
  static std::string DefaultThreeDir();
  /// @throws std::invalid_argument naming the field: a malformed address, an address off
  /// loopback without a token, or a three_dir without the three.js files (the message says
  /// to run scripts/fetch_models.sh).
  void Validate() const;
};

/// A running viewer server; stops when destroyed. Thread-safe.
class ViewerServer {
 public:
  /// Answers a client's text message; an empty reply sends nothing.
  using MessageHandler = std::function<std::string(const std::string& message)>;

  /// Starts listening. `scene_json` (SceneJson) goes to every client on connecting.
  /// @throws std::invalid_argument for invalid options, std::runtime_error when the
  /// address cannot be listened on (e.g. the port is taken).
  ViewerServer(ViewerServerOptions options, std::string scene_json, MessageHandler on_message = {});
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  /// Queues `message` for every connected client and returns at once: a sender thread
  /// sends the newest queued message, so a slow browser skips frames instead of slowing
  /// the caller.
  void Broadcast(std::string message);

  int port() const { return port_; }  ///< the port listened on
  std::string url() const;            ///< http://HOST:PORT/ (without the token)
  int clients() const;                ///< connected WebSocket clients
  long long sent() const;             ///< broadcast messages handed to the sender thread and sent
  long long skipped() const;          ///< broadcast messages replaced by a newer one before sending

 private:
  static int HandleHttp(mg_connection* conn, void* self);
  static int HandleWsConnect(const mg_connection* conn, void* self);
  /// Whether the request carries the token (query or cookie); true when there is none to check.
  bool Authorised(const mg_connection* conn) const;
  static void HandleWsReady(mg_connection* conn, void* self);
  static int HandleWsData(mg_connection* conn, int bits, char* data, size_t size, void* self);
  static void HandleWsClose(const mg_connection* conn, void* self);
  void SendLoop();
  void Send(mg_connection* conn, const std::string& message);

  ViewerServerOptions options_;
  std::string scene_json_;
  MessageHandler on_message_;
  std::string host_;
  int port_ = 0;
  mg_context* context_ = nullptr;

  mutable std::mutex mutex_;  // guards the fields below and every write to a connection
  std::condition_variable wake_;
  std::set<mg_connection*> clients_;
  std::string pending_;
  bool has_pending_ = false;
  bool stopping_ = false;
  long long sent_ = 0;
  long long skipped_ = 0;
  std::thread sender_;
};

}  // namespace tcap::viewer

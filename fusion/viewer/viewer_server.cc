#include "fusion/viewer/viewer_server.h"

#include <civetweb.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <stdexcept>
#include <vector>

#include "common/io/host_port.h"
#include "common/io/http_access.h"
#include "fusion/viewer/thread_stack.h"
#include "fusion/viewer/web_assets.h"

namespace tcap::viewer {
namespace {

namespace fs = std::filesystem;

/// The files of three_dir the page imports (index.html's import map).
constexpr const char* kThreeFiles[] = {"build/three.module.js", "examples/jsm/controls/OrbitControls.js"};

/// HOST and PORT of "HOST:PORT". @throws std::invalid_argument naming the field.
std::pair<std::string, int> SplitAddress(const std::string& address) {
  const std::optional<HostPort> parsed = ParseHostPort(address);
  if (!parsed || parsed->host.empty())
    throw std::invalid_argument("ViewerServerOptions.address \"" + address +
                                "\": expected HOST:PORT, e.g. 127.0.0.1:8088 (port 0 picks a free one)");
  return {parsed->host, parsed->port};
}

/// three_dir's file for a request /three/<rest>, or "" for none (or a path leaving the folder).
std::string ThreeFile(const std::string& three_dir, const std::string& uri) {
  const std::string prefix = "/three/";
  if (uri.rfind(prefix, 0) != 0 || uri.find("..") != std::string::npos) return "";
  const fs::path path = fs::path(three_dir) / uri.substr(prefix.size());
  return fs::is_regular_file(path) ? path.string() : "";
}

/// Writes a whole response. The header is written with mg_write: Debian's civetweb 1.15
/// crashes formatting headers in mg_printf (and so in mg_send_mime_file) on this build.
int Respond(mg_connection* conn, int status, std::string_view mime, std::string_view body,
            std::string_view extra_header = {}) {
  const char* reason = status == 200 ? " OK" : status == 401 ? " Unauthorized" : " Not Found";
  const std::string header = "HTTP/1.1 " + std::to_string(status) + reason + "\r\nContent-Type: " + std::string(mime) +
                             "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n" + std::string(extra_header) +
                             "Cache-Control: no-cache\r\nConnection: close\r\n\r\n";
  mg_write(conn, header.data(), header.size());
  mg_write(conn, body.data(), body.size());
  return status;
}

constexpr const char* kTokenCookie = "tcap_viewer_token";

/// The value of `name` in a query string or a Cookie header (civetweb's parsers), "" for none.
std::string QueryValue(const char* query, const char* name) {
  if (query == nullptr) return "";
  char value[256] = {};
  return mg_get_var(query, std::strlen(query), name, value, sizeof(value)) > 0 ? value : "";
}
std::string CookieValue(const char* cookies, const char* name) {
  if (cookies == nullptr) return "";
  char value[256] = {};
  return mg_get_cookie(cookies, name, value, sizeof(value)) > 0 ? value : "";
}

}  // namespace

std::string ViewerServerOptions::DefaultThreeDir() { return TCAP_DEFAULT_THREE_DIR; }

void ViewerServerOptions::Validate() const {
  SplitAddress(address);
  RequireTokenOffLoopback("ViewerServerOptions.address", address, token,
                          "set ViewerServerOptions.token (tcap-fusion --viewer-token-file FILE, tcap view --token-file FILE)");
  for (const char* file : kThreeFiles)
    if (!fs::is_regular_file(fs::path(three_dir) / file))
      throw std::invalid_argument("ViewerServerOptions.three_dir: " + (fs::path(three_dir) / file).string() +
                                  " is missing: run scripts/fetch_models.sh (it fetches three.js into build/npm) "
                                  "or give the npm folder of three with --three DIR");
}

ViewerServer::ViewerServer(ViewerServerOptions options, std::string scene_json, MessageHandler on_message)
    : options_(std::move(options)), scene_json_(std::move(scene_json)), on_message_(std::move(on_message)) {
  options_.Validate();
  host_ = SplitAddress(options_.address).first;
  if (!ThreadStackRaised())
    throw std::runtime_error("viewer: civetweb's worker threads would overflow their stack (thread_stack.h)");
  mg_init_library(0);
  const char* mg_options[] = {"listening_ports", options_.address.c_str(), "num_threads", "8", nullptr};
  mg_callbacks callbacks{};
  context_ = mg_start(&callbacks, this, mg_options);
  if (context_ == nullptr)
    throw std::runtime_error("viewer: cannot listen on " + options_.address + " (is the port taken?)");
  mg_server_port ports[4];
  if (mg_get_server_ports(context_, 4, ports) > 0) port_ = ports[0].port;
  mg_set_request_handler(context_, "/", &ViewerServer::HandleHttp, this);
  mg_set_websocket_handler(context_, "/ws", &ViewerServer::HandleWsConnect, &ViewerServer::HandleWsReady,
                           &ViewerServer::HandleWsData, &ViewerServer::HandleWsClose, this);
  sender_ = std::thread([this] { SendLoop(); });
}

ViewerServer::~ViewerServer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  sender_.join();
  mg_stop(context_);  // closes the connections (HandleWsClose) and joins civetweb's threads
}

void ViewerServer::Broadcast(std::string message) {
  {
    std::lock_guard lock(mutex_);
    if (has_pending_) ++skipped_;
    pending_ = std::move(message);
    has_pending_ = true;
  }
  wake_.notify_one();
}

std::string ViewerServer::url() const { return "http://" + host_ + ":" + std::to_string(port_) + "/"; }

int ViewerServer::clients() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(clients_.size());
}

long long ViewerServer::sent() const {
  std::lock_guard lock(mutex_);
  return sent_;
}

long long ViewerServer::skipped() const {
  std::lock_guard lock(mutex_);
  return skipped_;
}

void ViewerServer::SendLoop() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || has_pending_; });
    if (stopping_) return;
    const std::string message = std::move(pending_);
    has_pending_ = false;
    for (mg_connection* conn : clients_) Send(conn, message);
    ++sent_;
  }
}

void ViewerServer::Send(mg_connection* conn, const std::string& message) {
  mg_websocket_write(conn, MG_WEBSOCKET_OPCODE_TEXT, message.data(), message.size());
}

bool ViewerServer::Authorised(const mg_connection* conn) const {
  if (options_.token.empty()) return true;
  const mg_request_info* request = mg_get_request_info(conn);
  return TokenMatches(QueryValue(request->query_string, "token"), options_.token) ||
         TokenMatches(CookieValue(mg_get_header(conn, "Cookie"), kTokenCookie), options_.token);
}

int ViewerServer::HandleHttp(mg_connection* conn, void* self_ptr) {
  const auto* self = static_cast<ViewerServer*>(self_ptr);
  if (!self->Authorised(conn))
    return Respond(conn, 401, "text/plain", "this viewer needs its token: open http://HOST:PORT/?token=TOKEN\n");
  const std::string uri = mg_get_request_info(conn)->local_uri;
  // The page's own requests (scripts, the WebSocket) then carry the token as a cookie.
  const std::string cookie = self->options_.token.empty() ? std::string()
                             : std::string("Set-Cookie: ") + kTokenCookie + "=" + self->options_.token +
                                   "; Path=/; HttpOnly; SameSite=Strict\r\n";
  if (const WebAsset* asset = FindWebAsset(uri)) return Respond(conn, 200, asset->mime, asset->content, cookie);
  const std::string file = ThreeFile(self->options_.three_dir, uri);
  std::ifstream in(file, std::ios::binary);
  if (file.empty() || !in) return Respond(conn, 404, "text/plain", "not found\n");
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return Respond(conn, 200, "text/javascript; charset=utf-8", content);
}

int ViewerServer::HandleWsConnect(const mg_connection* conn, void* self_ptr) {
  return static_cast<const ViewerServer*>(self_ptr)->Authorised(conn) ? 0 : 1;  // non-zero refuses
}

void ViewerServer::HandleWsReady(mg_connection* conn, void* self_ptr) {
  auto* self = static_cast<ViewerServer*>(self_ptr);
  std::lock_guard lock(self->mutex_);
  self->Send(conn, self->scene_json_);
  self->clients_.insert(conn);
}

int ViewerServer::HandleWsData(mg_connection* conn, int bits, char* data, size_t size, void* self_ptr) {
  auto* self = static_cast<ViewerServer*>(self_ptr);
  const int opcode = bits & 0x0f;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  if (opcode != MG_WEBSOCKET_OPCODE_TEXT || !self->on_message_) return 1;
  const std::string reply = self->on_message_(std::string(data, size));
  if (!reply.empty()) {
    std::lock_guard lock(self->mutex_);
    self->Send(conn, reply);
  }
  return 1;
}

void ViewerServer::HandleWsClose(const mg_connection* conn, void* self_ptr) {
  auto* self = static_cast<ViewerServer*>(self_ptr);
  std::lock_guard lock(self->mutex_);
  self->clients_.erase(const_cast<mg_connection*>(conn));
}

}  // namespace tcap::viewer

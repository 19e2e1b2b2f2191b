// The HTTP and WebSocket server of `shipsim station` (Boost.Beast on Boost.Asio, docs/station.md): serves the
// page's files built into the binary (tools/station/web/, embedded by embed_assets.cmake) and one WebSocket
// endpoint, /ws, that carries JSON text messages both ways. Single-threaded: nothing runs but inside Poll(), on
// the caller's thread, so the callbacks may use the caller's state (the station's DDS client) without locks.
// Boost stays inside web_server.cc (its headers cost some 20 s of compile time per translation unit).
#pragma once

#include <cstddef>
#include <cstdint>
#include <expected>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace shipsim::tools::station {

struct WebServerOptions {
  std::string address = "127.0.0.1";  // numeric IPv4 or IPv6
  uint16_t port = 8080;               // 0: any free port (see WebServer::port())
  // When not empty, every request (the page's files and the WebSocket upgrade) must carry ?token=<this> or the
  // cookie a page served with ?token=<this> was given (shipsim_station_token, HttpOnly, SameSite=Strict);
  // anything else gets 401. Compared in constant time.
  std::string token;
  size_t max_queued_messages = 256;   // per WebSocket client; beyond it new messages to that client are dropped
};

struct WebServerCallbacks {
  std::function<void(uint64_t client)> on_open;                           // a WebSocket client has connected
  std::function<void(uint64_t client, std::string_view text)> on_message;  // one text message from it
  std::function<void(uint64_t client)> on_close;                          // it has gone (closed, reloaded, error)
};

struct WebServerCounters {
  uint64_t http_requests = 0, http_unauthorized = 0, http_not_found = 0;
  uint64_t ws_opened = 0, ws_closed = 0, ws_messages_in = 0, ws_messages_out = 0, ws_dropped = 0;
};

// A file served at `path`: what embed_assets.cmake generates (station_assets.cc).
struct StaticAsset {
  std::string_view path;          // "/", "/station.js", ...
  std::string_view content_type;  // "text/html; charset=utf-8", ...
  std::string_view body;
};
// The embedded files, ending with an entry whose path is empty.
const StaticAsset* EmbeddedAssets();

class WebServer {
 public:
  // Binds and listens; the message names the address and the system's reason on failure.
  static std::expected<std::unique_ptr<WebServer>, std::string> Start(const WebServerOptions& opt,
                                                                      WebServerCallbacks cb);
  ~WebServer();
  uint16_t port() const;  // the bound port
  // Runs whatever is ready (accepts, reads, writes) and returns without waiting.
  void Poll();
  // Queues a text message to one client, or to every open one.
  void Send(uint64_t client, std::string text);
  void Broadcast(const std::string& text);
  size_t clients() const;
  const WebServerCounters& counters() const;
  struct Impl;  // in web_server.cc (the sessions reach it)

 private:
  WebServer() = default;
  std::unique_ptr<Impl> impl_;
};

// "127.0.0.1:8080", "[::1]:8080", "0.0.0.0:0" into address and port; the message says what is wrong.
std::expected<std::pair<std::string, uint16_t>, std::string> ParseListen(const std::string& s);
// Whether a numeric address is a loopback one (127.0.0.0/8, ::1); false for anything that does not parse.
bool IsLoopbackAddress(const std::string& address);

}  // namespace shipsim::tools::station

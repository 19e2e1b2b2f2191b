#include "tools/station/web_server.h"

#include <chrono>
#include <deque>
#include <map>
#include <utility>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <fmt/format.h>

namespace shipsim::tools::station {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

constexpr size_t kMaxMessageIn = 64 * 1024;  // bytes: the page's commands are a few hundred

bool SameToken(std::string_view a, std::string_view b) {  // constant time in the content
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

// The value of `key` in a target's query ("/ws?token=ab&x=1"), undecoded; empty if absent.
std::string QueryValue(std::string_view target, std::string_view key) {
  const size_t q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const size_t amp = rest.find('&');
    const std::string_view kv = rest.substr(0, amp);
    const size_t eq = kv.find('=');
    if (kv.substr(0, eq) == key) return std::string(eq == std::string_view::npos ? "" : kv.substr(eq + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return "";
}

// The value of cookie `name` in a Cookie header ("a=1; shipsim_station_token=ab"); empty if absent.
std::string CookieValue(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const size_t semi = header.find(';');
    std::string_view kv = header.substr(0, semi);
    while (!kv.empty() && kv.front() == ' ') kv.remove_prefix(1);
    const size_t eq = kv.find('=');
    if (eq != std::string_view::npos && kv.substr(0, eq) == name) return std::string(kv.substr(eq + 1));
    if (semi == std::string_view::npos) break;
    header = header.substr(semi + 1);
  }
  return "";
}

constexpr std::string_view kTokenCookie = "shipsim_station_token";

}  // namespace

class WsSession;

struct WebServer::Impl {
  asio::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  WebServerOptions opt;
  WebServerCallbacks cb;
  WebServerCounters counters;
  std::map<uint64_t, std::shared_ptr<WsSession>> sessions;  // the open WebSocket clients
  uint64_t next_id = 1;

  void Accept();
};

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& s, WebServer::Impl* srv, uint64_t id) : ws_(std::move(s)), srv_(srv), id_(id) {}

  void Accept(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxMessageIn);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      self->srv_->sessions[self->id_] = self;
      ++self->srv_->counters.ws_opened;
      if (self->srv_->cb.on_open) self->srv_->cb.on_open(self->id_);
      self->Read();
    });
  }

  void Send(std::string text) {
    if (!open_) return;
    if (queue_.size() >= srv_->opt.max_queued_messages) {
      ++srv_->counters.ws_dropped;
      return;
    }
    queue_.push_back(std::move(text));
    if (!writing_) Write();
  }

 private:
  void Read() {
    ws_.async_read(buf_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) return self->Gone();
      const std::string text = beast::buffers_to_string(self->buf_.data());
      self->buf_.consume(self->buf_.size());
      ++self->srv_->counters.ws_messages_in;
      if (self->ws_.got_text() && self->srv_->cb.on_message) self->srv_->cb.on_message(self->id_, text);
      if (self->open_) self->Read();
    });
  }

  void Write() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(queue_.front()), [self = shared_from_this()](beast::error_code ec, size_t) {
      self->queue_.pop_front();
      if (ec || !self->open_) {  // the client has gone: nothing more to write
        self->queue_.clear();
        self->writing_ = false;
        return self->Gone();
      }
      ++self->srv_->counters.ws_messages_out;
      if (!self->queue_.empty()) {
        self->Write();
      } else {
        self->writing_ = false;
      }
    });
  }

  void Gone() {
    if (!open_) return;
    open_ = false;
    if (!writing_) queue_.clear();  // else the write in flight still reads its front; its handler clears
    ++srv_->counters.ws_closed;
    auto keep = shared_from_this();
    srv_->sessions.erase(id_);
    if (srv_->cb.on_close) srv_->cb.on_close(id_);
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buf_;
  std::deque<std::string> queue_;
  bool writing_ = false, open_ = false;
  WebServer::Impl* srv_;
  uint64_t id_;
};

namespace {

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& s, WebServer::Impl* srv) : stream_(std::move(s)), srv_(srv) {}

  void Read() {
    req_ = {};
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buf_, req_, [self = shared_from_this()](beast::error_code ec, size_t) {
      if (ec) return;  // closed, timed out or malformed: drop the connection
      self->Handle();
    });
  }

 private:
  void Reply(http::status status, std::string_view type, std::string body, bool set_cookie = false) {
    auto res = std::make_shared<http::response<http::string_body>>(status, req_.version());
    res->set(http::field::server, "shipsim station");
    res->set(http::field::content_type, beast::string_view(type.data(), type.size()));
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    // the page loads nothing but its own files and talks to nothing but its own WebSocket
    res->set("Content-Security-Policy",
             "default-src 'self'; connect-src 'self' ws: wss:; img-src 'self' data:; frame-ancestors 'none'");
    // the page's own files (station.js, station.css) are loaded without the query: a cookie carries the token
    // to them, sent only to this station and never on another site's request (SameSite=Strict)
    if (set_cookie) {
      res->set(http::field::set_cookie,
               fmt::format("{}={}; Path=/; HttpOnly; SameSite=Strict", kTokenCookie, srv_->opt.token));
    }
    res->keep_alive(req_.keep_alive());
    const bool head = req_.method() == http::verb::head;
    res->body() = std::move(body);
    res->prepare_payload();
    if (head) res->body().clear();
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, size_t) {
      if (ec) return;
      if (res->keep_alive()) {
        self->Read();
      } else {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
      }
    });
  }

  void Handle() {
    ++srv_->counters.http_requests;
    const std::string_view target(req_.target().data(), req_.target().size());
    const std::string_view path = target.substr(0, target.find('?'));
    const auto cookie = req_[http::field::cookie];
    const bool by_query = SameToken(QueryValue(target, "token"), srv_->opt.token);
    if (!srv_->opt.token.empty() && !by_query &&
        !SameToken(CookieValue(std::string_view(cookie.data(), cookie.size()), kTokenCookie), srv_->opt.token)) {
      ++srv_->counters.http_unauthorized;
      return Reply(http::status::unauthorized, "text/plain; charset=utf-8",
                   "401 Unauthorized: this station listens beyond loopback; open the address with ?token=... as "
                   "printed by `shipsim station` at start\n");
    }
    if (websocket::is_upgrade(req_)) {
      if (path != "/ws") return Reply(http::status::not_found, "text/plain; charset=utf-8", "no WebSocket here\n");
      // Cross-site WebSocket hijacking: a page of another site open in the same browser may connect to us, and
      // the browser names it in Origin. Only our own page (Origin = http://<Host>) or a non-browser client
      // (no Origin) may.
      const auto origin = req_[http::field::origin];
      const auto host = req_[http::field::host];
      if (!origin.empty() && origin != fmt::format("http://{}", std::string_view(host.data(), host.size()))) {
        ++srv_->counters.http_unauthorized;
        return Reply(http::status::forbidden, "text/plain; charset=utf-8",
                     fmt::format("403 Forbidden: WebSocket from origin {} (only this station's own page)\n",
                                 std::string_view(origin.data(), origin.size())));
      }
      stream_.expires_never();
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), srv_, srv_->next_id++);
      ws->Accept(std::move(req_));
      return;
    }
    if (req_.method() != http::verb::get && req_.method() != http::verb::head) {
      return Reply(http::status::method_not_allowed, "text/plain; charset=utf-8", "GET or HEAD only\n");
    }
    for (const StaticAsset* a = EmbeddedAssets(); !a->path.empty(); ++a) {
      if (a->path == path) {
        return Reply(http::status::ok, a->content_type, std::string(a->body), !srv_->opt.token.empty() && by_query);
      }
    }
    ++srv_->counters.http_not_found;
    Reply(http::status::not_found, "text/plain; charset=utf-8", fmt::format("404 Not Found: {}\n", path));
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buf_;
  http::request<http::string_body> req_;
  WebServer::Impl* srv_;
};

}  // namespace

void WebServer::Impl::Accept() {
  acceptor.async_accept(ioc, [this](beast::error_code ec, tcp::socket s) {
    if (!ec) std::make_shared<HttpSession>(std::move(s), this)->Read();
    if (acceptor.is_open()) Accept();
  });
}

std::expected<std::unique_ptr<WebServer>, std::string> WebServer::Start(const WebServerOptions& opt,
                                                                       WebServerCallbacks cb) {
  std::unique_ptr<WebServer> s(new WebServer);
  s->impl_ = std::make_unique<Impl>();
  Impl& m = *s->impl_;
  m.opt = opt;
  m.cb = std::move(cb);
  beast::error_code ec;
  const auto addr = asio::ip::make_address(opt.address, ec);
  if (ec) return std::unexpected(fmt::format("listen address '{}': not a numeric IP address", opt.address));
  const tcp::endpoint ep(addr, opt.port);
  auto fail = [&](const char* what) {
    return std::unexpected(fmt::format("cannot {} {}:{}: {}", what, opt.address, opt.port, ec.message()));
  };
  if (m.acceptor.open(ep.protocol(), ec); ec) return fail("open a socket for");
  if (m.acceptor.set_option(asio::socket_base::reuse_address(true), ec); ec) return fail("set SO_REUSEADDR on");
  if (m.acceptor.bind(ep, ec); ec) return fail("bind");
  if (m.acceptor.listen(asio::socket_base::max_listen_connections, ec); ec) return fail("listen on");
  m.Accept();
  return s;
}

WebServer::~WebServer() = default;

uint16_t WebServer::port() const {
  beast::error_code ec;
  return impl_->acceptor.local_endpoint(ec).port();
}

void WebServer::Poll() {
  if (impl_->ioc.stopped()) impl_->ioc.restart();
  impl_->ioc.poll();
}

void WebServer::Send(uint64_t client, std::string text) {
  if (auto it = impl_->sessions.find(client); it != impl_->sessions.end()) it->second->Send(std::move(text));
}

void WebServer::Broadcast(const std::string& text) {
  // a copy of the list: a send never closes a session synchronously, but stay safe against callbacks
  std::vector<std::shared_ptr<WsSession>> all;
  all.reserve(impl_->sessions.size());
  for (auto& [id, ws] : impl_->sessions) all.push_back(ws);
  for (auto& ws : all) ws->Send(text);
}

size_t WebServer::clients() const { return impl_->sessions.size(); }
const WebServerCounters& WebServer::counters() const { return impl_->counters; }

std::expected<std::pair<std::string, uint16_t>, std::string> ParseListen(const std::string& s) {
  std::string host, port;
  if (!s.empty() && s[0] == '[') {
    const size_t close = s.find(']');
    if (close == std::string::npos || close + 1 >= s.size() || s[close + 1] != ':')
      return std::unexpected(fmt::format("--listen '{}': expected [IPV6]:PORT", s));
    host = s.substr(1, close - 1), port = s.substr(close + 2);
  } else {
    const size_t colon = s.rfind(':');
    if (colon == std::string::npos || s.find(':') != colon)
      return std::unexpected(fmt::format("--listen '{}': expected ADDR:PORT (IPv6 as [ADDR]:PORT)", s));
    host = s.substr(0, colon), port = s.substr(colon + 1);
  }
  beast::error_code ec;
  asio::ip::make_address(host, ec);
  if (ec) return std::unexpected(fmt::format("--listen '{}': '{}' is not a numeric IP address", s, host));
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port) > 65535)
    return std::unexpected(fmt::format("--listen '{}': port '{}' is not a number in 0..65535", s, port));
  return std::pair{host, static_cast<uint16_t>(std::stoul(port))};
}

bool IsLoopbackAddress(const std::string& address) {
  beast::error_code ec;
  const auto a = asio::ip::make_address(address, ec);
  if (ec) return false;
  if (a.is_v6() && a.to_v6().is_v4_mapped()) {  // ::ffff:127.0.0.1
    return asio::ip::make_address_v4(asio::ip::v4_mapped, a.to_v6()).is_loopback();
  }
  return a.is_loopback();
}

}  // namespace shipsim::tools::station

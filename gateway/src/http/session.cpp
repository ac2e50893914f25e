#include "session.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "han/gateway/http/json_log.h"
#include "read_request.h"

namespace han::gateway::http {

namespace {

namespace beast = boost::beast;
namespace bhttp = boost::beast::http;
namespace net = boost::asio;

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(net::ip::tcp::socket socket, SessionContext& ctx, std::optional<net::ip::address> counted)
      : stream_(std::move(socket)), ctx_(ctx), counted_(std::move(counted)) {
    ++ctx_.connections;
    beast::error_code ec;
    const auto ep = stream_.socket().remote_endpoint(ec);
    if (!ec) remote_ = ep.address().to_string();
  }
  ~Session() {
    if (counted_) ctx_.addresses.remove(*counted_);
    --ctx_.connections;
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void start() { net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read, shared_from_this())); }

 private:
  // The header first: the route, the key and its rate limit are checked before a byte of the body is read,
  // so an unauthenticated or over-limit client cannot make the server read or hold 8 MiB. The header has
  // its own, shorter deadline, from the connection (or the last answer) on: a connection that sends
  // nothing holds its slot for header_timeout_ms, not read_timeout_ms. The body gets read_timeout_ms.
  void read() {
    parser_.emplace();
    apply_limits(*parser_, ctx_.config);
    stream_.expires_after(std::chrono::milliseconds(header_timeout_ms()));
    bhttp::async_read_header(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_header, shared_from_this()));
  }

  static bool gone(const beast::error_code& ec) {
    return ec == bhttp::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
           ec == net::error::connection_reset || ec == net::error::eof;
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (gone(ec)) return close();
    started_ = std::chrono::steady_clock::now();
    if (ec) return refuse(read_refusal(ec, ctx_.config));
    head_ = request_head(parser_->get(), remote_);
    auto admitted = ctx_.dispatcher.admit(head_);
    if (admitted.refusal) {
      // 401/403/404/405/429 without reading the body; a connection whose body is still coming closes.
      body_unread_ = !parser_->is_done();
      keep_alive_ = !body_unread_ && parser_->get().keep_alive() && !ctx_.draining;
      version_ = parser_->get().version();
      ++ctx_.pending;
      return write(std::move(*admitted.refusal), route_label(admitted.route), head_.method, text_route(admitted.route));
    }
    route_ = admitted.route;
    if (parser_->is_done()) return handle();
    stream_.expires_after(std::chrono::milliseconds(ctx_.config.read_timeout_ms));
    bhttp::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_body, shared_from_this()));
  }

  void on_body(beast::error_code ec, std::size_t) {
    if (gone(ec)) return close();
    if (ec) return refuse(read_refusal(ec, ctx_.config));
    handle();
  }

  unsigned header_timeout_ms() const { return std::min(ctx_.config.header_timeout_ms, ctx_.config.read_timeout_ms); }

  static std::string route_label(const Route* route) { return route ? route->pattern : "unmatched"; }
  static bool text_route(const Route* route) { return route && route->text; }

  // The request could not be read whole (a body over the limit, headers too large, not HTTP): answer, then
  // linger, as after a refusal sent before the body. A close with the client's bytes still unread resets
  // the connection, and a client still sending its body lost the 413 to EPIPE/ECONNRESET.
  void refuse(Answer a) {
    keep_alive_ = false;
    body_unread_ = true;
    ++ctx_.pending;
    write(std::move(a), "unparsed", "-");
  }

  void handle() {
    auto msg = parser_->release();
    keep_alive_ = msg.keep_alive() && !ctx_.draining;
    version_ = msg.version();
    Request req = std::move(head_);
    req.body = std::move(msg.body());
    stream_.expires_never();  // the answer may take a validator run; the deadline is for reading only
    ++ctx_.pending;
    auto self = shared_from_this();
    const std::string method = req.method;
    ctx_.dispatcher.run_admitted(*route_, std::move(req), [self, method](Answer a, const Route* route) {
      std::string name = route_label(route);
      const bool text = text_route(route);
      net::post(self->stream_.get_executor(), [self, a = std::move(a), name = std::move(name), method, text]() mutable {
        self->write(std::move(a), name, method, text);
      });
    });
  }

  void write(Answer a, const std::string& route, const std::string& method, bool text = false) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    ctx_.metrics.request(route, method, a.status, seconds);
    if (a.status >= 400) {
      log_json(a.status >= 500 ? spdlog::level::warn : spdlog::level::info, "request",
               {{"method", method}, {"route", route}, {"status", a.status}, {"ms", seconds * 1000},
                {"error", a.body.value("error", "")}, {"remote", remote_}});
    }
    res_ = {};
    res_.version(version_);
    res_.result(static_cast<bhttp::status>(a.status));
    res_.set(bhttp::field::server, "han-gateway");
    if (text) {
      res_.set(bhttp::field::content_type, "text/plain; version=0.0.4; charset=utf-8");
      res_.body() = a.body.is_string() ? a.body.get<std::string>() : a.body.dump();
    } else {
      res_.set(bhttp::field::content_type, "application/json");
      res_.body() = a.body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    if (a.retry_after_s) res_.set(bhttp::field::retry_after, std::to_string(*a.retry_after_s));
    if (a.allow) res_.set(bhttp::field::allow, *a.allow);
    if (ctx_.draining) keep_alive_ = false;
    res_.keep_alive(keep_alive_);
    // Says when an idle connection will be dropped, so that clients do not reuse it just as it closes.
    if (keep_alive_) res_.set(bhttp::field::keep_alive, "timeout=" + std::to_string(std::max(1u, header_timeout_ms() / 1000)));
    res_.prepare_payload();
    // HEAD: the header of the GET answer, its Content-Length included, and no body (RFC 9110 §9.3.2).
    if (method == "HEAD") res_.body().clear();
    stream_.expires_after(std::chrono::milliseconds(ctx_.config.read_timeout_ms));  // a client that never reads
    bhttp::async_write(stream_, res_, beast::bind_front_handler(&Session::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    --ctx_.pending;
    if (!ec && body_unread_) return linger();
    if (ec || !keep_alive_) return close();
    read();
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(net::ip::tcp::socket::shutdown_send, ec);
    stream_.close();
  }

  // After a refusal sent before the body: stop sending, then discard what the client still sends (a close
  // with unread bytes would reset the connection, and the client could lose the answer) until it closes,
  // for one read deadline at most; nothing is kept.
  void linger() {
    beast::error_code ec;
    stream_.socket().shutdown(net::ip::tcp::socket::shutdown_send, ec);
    stream_.expires_after(std::chrono::milliseconds(ctx_.config.read_timeout_ms));
    discard();
  }
  void discard() {
    stream_.async_read_some(net::buffer(discard_), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->stream_.close();
      self->discard();
    });
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<RequestParser> parser_;
  Request head_;                    ///< the request read so far (no body), admitted by the dispatcher
  const Route* route_ = nullptr;    ///< its route
  bool body_unread_ = false;        ///< refused before its body: linger() rather than read the next one
  std::array<char, 4096> discard_{};
  bhttp::response<bhttp::string_body> res_;
  SessionContext& ctx_;
  std::optional<net::ip::address> counted_;  ///< this session's place in ctx_.addresses
  std::string remote_;
  unsigned version_ = 11;
  bool keep_alive_ = false;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace

void start_session(net::ip::tcp::socket socket, SessionContext& ctx, std::optional<net::ip::address> counted) {
  std::make_shared<Session>(std::move(socket), ctx, std::move(counted))->start();
}

}  // namespace han::gateway::http

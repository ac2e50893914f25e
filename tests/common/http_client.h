// A small blocking HTTP/1.1 client over Boost.Beast for the server tests and bench_gateway: one
// keep-alive connection, requests with any method, headers and body, plus raw bytes for broken requests.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <nlohmann/json.hpp>

namespace han::test {

struct HttpReply {
  int status = 0;               ///< 0: no answer (connection closed or failed)
  std::string body;
  std::map<std::string, std::string> headers;
  bool keep_alive = false;
  nlohmann::json json() const { return nlohmann::json::parse(body, nullptr, false); }
};

class HttpClient {
 public:
  HttpClient(std::string host, unsigned short port) : host_(std::move(host)), port_(port) {}

  HttpReply request(const std::string& method, const std::string& target, const std::string& body = {},
                    const std::map<std::string, std::string>& headers = {}) {
    namespace http = boost::beast::http;
    if (!connected() && !connect()) return {};
    http::request<http::string_body> req{http::string_to_verb(method), target, 11};
    req.set(http::field::host, host_);
    if (!body.empty()) req.set(http::field::content_type, "application/json");
    for (const auto& [k, v] : headers) req.set(k, v);
    req.body() = body;
    req.prepare_payload();
    boost::beast::error_code ec;
    http::write(*stream_, req, ec);
    if (ec) return reset();
    return read_reply();
  }

  HttpReply get(const std::string& target, const std::map<std::string, std::string>& headers = {}) {
    return request("GET", target, {}, headers);
  }
  HttpReply post(const std::string& target, const std::string& body, const std::string& key = {}) {
    std::map<std::string, std::string> h;
    if (!key.empty()) h["Authorization"] = "Bearer " + key;
    return request("POST", target, body, h);
  }

  /// Sends `bytes` as they are, then reads one answer (status 0 when the server just closes).
  HttpReply raw(const std::string& bytes) {
    if (!connected() && !connect()) return {};
    boost::beast::error_code ec;
    boost::asio::write(stream_->socket(), boost::asio::buffer(bytes), ec);
    if (ec) return reset();
    return read_reply();
  }

  bool connected() const { return stream_.has_value(); }
  void close() { stream_.reset(); }

 private:
  /// False (and no connection) when nothing accepts.
  bool connect() {
    stream_.emplace(ioc_);
    boost::asio::ip::tcp::endpoint ep(boost::asio::ip::make_address(host_), port_);
    boost::beast::error_code ec;
    stream_->socket().connect(ep, ec);
    if (ec) stream_.reset();
    return !ec;
  }

  HttpReply read_reply() {
    namespace http = boost::beast::http;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64u << 20);
    boost::beast::error_code ec;
    stream_->expires_after(std::chrono::seconds(120));
    http::read(*stream_, buffer_, parser, ec);
    if (ec) return reset();
    auto res = parser.release();
    HttpReply r{static_cast<int>(res.result_int()), res.body(), {}, res.keep_alive()};
    for (const auto& f : res) r.headers[std::string(f.name_string())] = std::string(f.value());
    if (!r.keep_alive) close();
    return r;
  }

  HttpReply reset() {
    close();
    buffer_.clear();
    return {};
  }

  std::string host_;
  unsigned short port_;
  boost::asio::io_context ioc_;
  std::optional<boost::beast::tcp_stream> stream_;
  boost::beast::flat_buffer buffer_;
};

}  // namespace han::test

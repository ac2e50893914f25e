// The HTTP half of RpcClient: one POST per call (http_client.h), errors in the RPC client's codes.
#include "han/chain/http_client.h"
#include "han/chain/rpc_client.h"

namespace han::chain {

Result<RpcClient> RpcClient::connect(const std::string& url, std::chrono::milliseconds timeout) {
  auto u = parse_http_url(url);
  if (!u) return make_error("invalid_rpc_url", "the RPC URL must be http://HOST:PORT[/PATH]", "rpc");
  return RpcClient(url, u->host, u->port, u->target, timeout);
}

RpcClient::RpcClient(std::string url, std::string host, std::string port, std::string target,
                     std::chrono::milliseconds timeout)
    : url_(std::move(url)), host_(std::move(host)), port_(std::move(port)), target_(std::move(target)),
      timeout_(timeout) {}

Result<std::string> RpcClient::post(const std::string& body) const {
  HttpRequest req;
  req.method = "POST";
  req.target = target_;
  req.body = body;
  req.timeout = timeout_;
  auto res = http_request(HttpUrl{host_, port_, target_}, req);
  if (!res) return make_error("rpc_unreachable", "RPC " + host_ + ":" + port_ + ": " + res.error().detail, "rpc");
  if (res->status != 200)
    return make_error("rpc_http_status", "the RPC node answered HTTP " + std::to_string(res->status), "rpc");
  return std::move(res->body);
}

}  // namespace han::chain

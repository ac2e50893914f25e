// Router: segment-wise matching, so "/v1/log/checkpoint" never falls into "/v1/log/{x}" by accident.
#include "router.h"

#include <algorithm>
#include <sstream>

namespace han::gateway::http {

namespace {

std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  std::size_t start = 1;  // paths start with '/'
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    out.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

bool matches(std::string_view pattern, std::string_view path, std::map<std::string, std::string>& params) {
  const auto want = segments(pattern), have = segments(path);
  if (want.size() != have.size()) return false;
  std::map<std::string, std::string> found;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto w = want[i];
    if (w.size() > 2 && w.front() == '{' && w.back() == '}') {
      if (have[i].empty()) return false;
      found[std::string(w.substr(1, w.size() - 2))] = std::string(have[i]);
    } else if (w != have[i]) {
      return false;
    }
  }
  params = std::move(found);
  return true;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && i + 2 < s.size() && hex_digit(s[i + 1]) >= 0 && hex_digit(s[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(s[i + 1]) * 16 + hex_digit(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// HEAD is GET without the body (RFC 9110 §9.3.2): a GET route serves it, and the session drops the body.
bool serves(const Route& route, const std::string& method) {
  return route.method == method || (method == "HEAD" && route.method == "GET");
}

}  // namespace

void split_target(std::string_view target, Request& out) {
  const std::size_t q = target.find('?');
  out.path = std::string(target.substr(0, q));
  if (q == std::string_view::npos) return;
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const std::size_t amp = std::min(rest.find('&'), rest.size());
    const std::string_view pair = rest.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (!pair.empty()) {
      out.query[percent_decode(pair.substr(0, eq))] = eq == std::string_view::npos ? "" : percent_decode(pair.substr(eq + 1));
    }
    rest = amp < rest.size() ? rest.substr(amp + 1) : std::string_view();
  }
}

void Router::add(Route route) { routes_.push_back(std::move(route)); }

std::variant<const Route*, Answer> Router::match(Request& req) const {
  std::vector<std::string> allowed;
  for (const auto& r : routes_) {
    std::map<std::string, std::string> params;
    if (!matches(r.pattern, req.path, params)) continue;
    if (serves(r, req.method)) {
      req.params = std::move(params);
      return &r;
    }
    allowed.push_back(r.method);
    if (r.method == "GET") allowed.push_back("HEAD");
  }
  if (allowed.empty()) return error_answer(404, "not_found", "no endpoint at " + req.path, "path");
  std::ostringstream list;
  for (std::size_t i = 0; i < allowed.size(); ++i) list << (i ? ", " : "") << allowed[i];
  // RFC 9110 §15.5.6: a 405 carries Allow; the detail says the same for a reader of the body.
  Answer a = error_answer(405, "method_not_allowed", req.method + " is not allowed here; allowed: " + list.str(), "method");
  a.allow = list.str();
  return a;
}

}  // namespace han::gateway::http

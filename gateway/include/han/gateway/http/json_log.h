// Structured logs: one JSON object a line through spdlog, for the server and what runs beside it in
// `hanctl serve` (the [chain] anchoring loop). Callers pass only what is safe to print —
// never a key, a password, an API key, an Authorization header or a request body.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

namespace han::gateway::http {

/// {"ts": ISO-8601 UTC, "level", "msg", …fields}.
void log_json(spdlog::level::level_enum level, std::string_view msg, nlohmann::json fields = nlohmann::json::object());

}  // namespace han::gateway::http

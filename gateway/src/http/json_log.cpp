#include "han/gateway/http/json_log.h"

#include <chrono>
#include <ctime>

namespace han::gateway::http {

namespace {
std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return fmt::format("{}.{:03d}Z", buf, static_cast<int>(ms));
}
}  // namespace

void log_json(spdlog::level::level_enum level, std::string_view msg, nlohmann::json fields) {
  if (!spdlog::should_log(level)) return;
  nlohmann::json line = {{"ts", utc_now()}, {"level", spdlog::level::to_string_view(level).data()}, {"msg", msg}};
  if (fields.is_object()) line.update(fields);
  spdlog::log(level, "{}", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace han::gateway::http

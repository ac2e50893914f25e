// Reason: the text and JSON forms.
#include "han/validator/reason.h"

#include <cmath>
#include <cstdio>

namespace han::validator {

std::string Reason::text() const {
  if (value == 0 && limit == 0) return code + (detail.empty() ? "" : ": " + detail);
  char buf[96];
  std::snprintf(buf, sizeof buf, " %.4g vs limit %.4g", value, limit);
  return code + buf + (detail.empty() ? "" : ": " + detail);
}

void to_json(nlohmann::json& j, const Reason& r) {
  j = {{"code", r.code}, {"value", nullptr}, {"limit", r.limit}, {"detail", r.detail}};
  if (std::isfinite(r.value)) j["value"] = r.value;
}

}  // namespace han::validator

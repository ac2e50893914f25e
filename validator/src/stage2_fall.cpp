// The fall criterion's configuration (stage2.h).
#include "gate_json.h"
#include "han/validator/stage2.h"

namespace han::validator {

Result<FallCriterion> fall_criterion_from_json(const nlohmann::json& j, const std::string& field) {
  FallCriterion c;
  JsonFields f(j, field);
  f.number("max_height_dev_m", c.max_height_dev_m, 0.01, 10);
  f.number("max_orient_dev_rad", c.max_orient_dev_rad, 0.01, 3.15);
  f.number("max_horiz_dev_m", c.max_horiz_dev_m, 0.01, 100);
  if (auto e = f.finish()) return *e;
  return c;
}

nlohmann::json to_json(const FallCriterion& c) {
  return {{"max_height_dev_m", c.max_height_dev_m},
          {"max_orient_dev_rad", c.max_orient_dev_rad},
          {"max_horiz_dev_m", c.max_horiz_dev_m}};
}

}  // namespace han::validator

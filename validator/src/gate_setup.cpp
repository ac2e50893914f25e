#include "han/validator/gate_setup.h"

namespace han::validator {

Result<Gate> load_gate(const std::string& robots_dir, const std::string& robot, const std::string& config_path) {
  auto loaded = load_robot(robots_dir.empty() ? std::string(HAN_ROBOTS_DIR) : robots_dir, robot);
  if (!loaded) {
    const Error& e = loaded.error();
    return make_error(e.code, "cannot load robot " + robot + ": " + e.detail, e.field);
  }
  auto config = load_gate_config(config_path.empty() ? default_gate_config_path() : config_path);
  if (!config) {
    const Error& e = config.error();
    return make_error(e.code, "bad gate config: " + e.detail, e.field);
  }
  return Gate::create(std::move(*loaded), std::move(*config));
}

}  // namespace han::validator

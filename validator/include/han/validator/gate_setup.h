// One way to get a ready Gate: robot profile → gate config → Gate (hanctl validate, bench_validator and
// the gateway all start here).
#pragma once

#include <string>

#include "han/validator/gate.h"

namespace han::validator {

/// Loads robots/<robot>/ under `robots_dir` (the project's robots/ when empty) and the gate config at
/// `config_path` (default_gate_config_path() when empty), then creates the Gate. Errors keep the
/// loader's code; the detail says which of the robot or the config failed.
Result<Gate> load_gate(const std::string& robots_dir, const std::string& robot, const std::string& config_path);

}  // namespace han::validator

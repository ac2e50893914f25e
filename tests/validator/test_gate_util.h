// Shared fixtures for the gate tests: the project's G1, the default gate config, zoo motions.
#pragma once

#include <gtest/gtest.h>

#include "han/validator/gate.h"
#include "han/validator/zoo.h"

namespace han::validator::testing {

inline const Robot& g1() {
  static const Robot robot = load_robot(HAN_SOURCE_DIR "/robots", "unitree_g1").value();
  return robot;
}

inline GateConfig default_config() { return load_gate_config(HAN_SOURCE_DIR "/config/gate.json").value(); }

inline const Gate& default_gate() {
  static const Gate gate = Gate::create(g1(), default_config()).value();
  return gate;
}

/// A zoo feasible motion, shortened to `seconds` to keep tests fast.
inline Motion feasible(const std::string& name, double seconds) {
  return make_feasible(g1(), name, seconds).value();
}

}  // namespace han::validator::testing

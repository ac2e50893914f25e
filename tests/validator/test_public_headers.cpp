// The validator's public headers compile without MuJoCo's (issue 11): the gateway and any other user of
// the gate see mjModel / mjData as opaque types only. This file is its own translation unit, kept out of
// the unity batch (tests/validator/CMakeLists.txt), so that no other source's include can hide a header
// that pulls <mujoco/mujoco.h> back in.
#include "han/validator/bands.h"
#include "han/validator/controller.h"
#include "han/validator/eval.h"
#include "han/validator/gate.h"
#include "han/validator/gate_setup.h"
#include "han/validator/motion.h"
#include "han/validator/motion_io.h"
#include "han/validator/mujoco_types.h"
#include "han/validator/reason.h"
#include "han/validator/report.h"
#include "han/validator/robot.h"
#include "han/validator/stage1.h"
#include "han/validator/stage2.h"
#include "han/validator/tracker.h"
#include "han/validator/validator_id.h"
#include "han/validator/zoo.h"

#ifdef mjVERSION_HEADER
#error "a public header of the validator includes <mujoco/mujoco.h>"
#endif

#include <gtest/gtest.h>

#include <type_traits>

namespace han::validator {
namespace {

// The forward declarations name MuJoCo's own structs, so a pointer from the public API is the pointer
// MuJoCo's functions take (checked where both are visible: every validator/src file).
TEST(PublicHeaders, NameMuJoCoTypesWithoutItsHeaders) {
  static_assert(std::is_same_v<mjModel, struct mjModel_>);
  static_assert(std::is_same_v<mjData, struct mjData_>);
  static_assert(std::is_same_v<ModelPtr::element_type, const mjModel>);
  SUCCEED();
}

}  // namespace
}  // namespace han::validator

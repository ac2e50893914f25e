// MuJoCo wrapped once (internal to the validator): error/warning handlers that do not exit the process,
// owned model and data.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"
#include "han/validator/robot.h"  // ModelPtr

namespace han::validator {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
/// One per worker thread.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Installs mju_user_error / mju_user_warning handlers (MuJoCo's default error handler exits the process).
/// After this, a MuJoCo error throws han::validator::MujocoError in the calling thread. Idempotent.
void install_mujoco_handlers();

/// Thrown from the MuJoCo error handler; caught at the library boundary and turned into an Error.
struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The one way the validator calls MuJoCo where it can fail: runs `f` (returning a Result) and turns a
/// MuJoCo error — or any other exception, e.g. bad_alloc from a model copy — into
/// Error{code, message, field}, so that nothing throws out of the library.
template <class F>
auto guarded_mujoco(const std::string& code, const std::string& field, F&& f) -> decltype(f()) {
  install_mujoco_handlers();
  try {
    return f();
  } catch (const std::exception& e) {
    return make_error(code, e.what(), field);
  } catch (...) {
    return make_error(code, "unknown error", field);
  }
}

/// |gravity| of the model: the validator's one source of g (m·g is the unit of the residual and the assist;
/// the zoo's pendulum uses it too).
double gravity_of(const mjModel* m);
/// Σ body masses of the model (the world body has none): the validator's one source of m, for both stages
/// (the robot's total_mass is this too).
double mass_of(const mjModel* m);

/// Loads an MJCF file. Fails with `model_load_failed` and MuJoCo's message.
Result<ModelPtr> load_mjcf(const std::string& path);

/// A fresh mjData for `m`.
DataPtr make_data(const mjModel* m);

/// "2.2.2"-style version string of the linked MuJoCo.
std::string mujoco_version();

}  // namespace han::validator

// MuJoCo wrapped once: error/warning handlers that do not exit the process, owned model and data.
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "han/eip712/result.h"

namespace han::validator {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
/// Read-only after loading; shared by all workers.
using ModelPtr = std::shared_ptr<const mjModel>;
/// One per worker thread.
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Installs mju_user_error / mju_user_warning handlers (MuJoCo's default error handler exits the process).
/// After this, a MuJoCo error throws han::validator::MujocoError in the calling thread. Idempotent.
void install_mujoco_handlers();

/// Thrown from the MuJoCo error handler; caught at the library boundary and turned into an Error.
struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Loads an MJCF file. Fails with `model_load_failed` and MuJoCo's message.
Result<ModelPtr> load_mjcf(const std::string& path);

/// A fresh mjData for `m`.
DataPtr make_data(const mjModel* m);

/// "2.2.2"-style version string of the linked MuJoCo.
std::string mujoco_version();

}  // namespace han::validator

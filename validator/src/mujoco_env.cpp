#include "mujoco_env.h"

#include <array>
#include <mutex>

namespace han::validator {
namespace {

// MuJoCo calls these from the failing thread; throwing out of C code is safe here because MuJoCo's
// error paths do not hold resources that the unwinding would leak beyond the mjData being discarded.
void throw_on_error(const char* msg) { throw MujocoError(msg); }
void ignore_warning(const char* /*msg*/) {}  // Warnings are read from d->warning[] after each step.

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_on_error;
    mju_user_warning = ignore_warning;
  });
}

Result<ModelPtr> load_mjcf(const std::string& path) {
  install_mujoco_handlers();
  return guarded_mujoco("model_load_failed", path, [&]() -> Result<ModelPtr> {
    std::array<char, 1024> err{};
    mjModel* m = mj_loadXML(path.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
    if (m == nullptr) return make_error("model_load_failed", err.data(), path);
    return ModelPtr(m, ModelDeleter{});
  });
}

double gravity_of(const mjModel* m) { return mju_norm3(m->opt.gravity); }

double mass_of(const mjModel* m) {
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  return mass;
}

DataPtr make_data(const mjModel* m) { return DataPtr(mj_makeData(m)); }

std::string mujoco_version() { return mj_versionString(); }

}  // namespace han::validator

// MuJoCo's model and data types, declared without MuJoCo's headers: the public API takes them by pointer
// only, so a user of the gate (the gateway) does not compile MuJoCo's headers. Code that calls MuJoCo
// includes <mujoco/mujoco.h> itself; its typedefs name the same types, which C++ allows to repeat.
#pragma once

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

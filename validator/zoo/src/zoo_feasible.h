// Builders of the feasible zoo motions (each `duration_s` long, at the zoo's fps).
#pragma once

#include "han/eip712/result.h"
#include "han/validator/motion.h"
#include "zoo_body.h"

namespace han::validator::zoo {

/// Quiet standing with a few millimetres of CoM sway and breathing-like root bob.
Result<Motion> build_stand(const ZooBody& body, double duration_s);
/// Repeated squats: root drop `depth_m` per cycle at `freq_hz`, CoM held above the feet, slight lean.
Result<Motion> build_squat(const ZooBody& body, double duration_s, double freq_hz, double depth_m);
/// CoM moved side to side between the feet, both feet planted.
Result<Motion> build_weight_shift(const ZooBody& body, double duration_s);
/// One arm (left) or both arms raised and waving while standing; the IK keeps the CoM above the feet.
Result<Motion> build_wave(const ZooBody& body, double duration_s, bool both_arms);
/// Stepping turn to the left about the feet's centre, 22.5° per pair of steps.
Result<Motion> build_turn_in_place(const ZooBody& body, double duration_s);
/// Alternate steps lifting each foot and putting it back where it was.
Result<Motion> build_step_in_place(const ZooBody& body, double duration_s);
/// Straight walking at `speed_mps` (ZMP preview control + swing feet + IK), standing at both ends.
Result<Motion> build_walk(const ZooBody& body, double duration_s, double speed_mps);

}  // namespace han::validator::zoo

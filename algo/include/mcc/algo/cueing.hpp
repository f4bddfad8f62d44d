#pragma once
// The interface every motion cueing algorithm implements: one call per frame with the mode
// flag of the real-time program, as WASHOPT3(MODE) and NEWOPT4(MODE) are called in the seed.
// Implementations are statically sized and never allocate, throw or block in step().

#include "mcc/algo/common/seed_common_params.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo {

struct CueingConfig {
  float dt_s = seed::kTimeStepS;               // DT
  float pilot_head_z_m = seed::kPilotHeadZ_m;  // RRS(3), Eq. (3.5)
};

class MotionCueing {
 public:
  virtual ~MotionCueing() = default;

  // One frame. RESET drives slowly to neutral (RESETC2) and re-initialises the filters,
  // HOLD trims the tilt (WTRIM3), OPERATE cues. Returns the desired platform states.
  virtual const PlatformCommand& step(Mode mode, const AircraftInput& in) noexcept = 0;

  // RESETC2's braked branch (FLAG2 = 1 in the listing): the next RESET step starts the
  // drive to neutral from this pose (INVPLF of the limited legs) instead of from the last
  // desired states. A one-shot request; the limiter clears its own state.
  virtual void reset_from_pose(const PlatformPose& pose) noexcept = 0;

  // The desired platform states of the last step (comint2.com).
  virtual const PlatformCommand& command() const noexcept = 0;

  virtual float dt_s() const noexcept = 0;
};

}  // namespace mcc::algo

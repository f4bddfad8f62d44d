#pragma once
// The actuator-extension limiter interface (Appendix A; JACKDRVR's "JACK EXTENSION LIMITING").
// Data flow: desired pose -> leg extensions (LI) -> limiter -> limited extensions (RLI) to the
// bus; the limited extensions -> INVPLF -> `limited_pose` of the next step (the seed's brake
// release test compares the desired pose with it).

#include <Eigen/Core>

#include "mcc/algo/types.hpp"

namespace mcc::algo {

// Six actuator values, index j-1 for actuator j of AAIS/BBII.
using LegVector = Eigen::Matrix<float, 6, 1>;

struct StrokeLimits {
  float extension_m = 0.7864f;   // LLIMH: largest extension from neutral (> 0)
  float retraction_m = 0.6487f;  // LLIML: largest retraction from neutral, as a magnitude (> 0)
};

struct LimiterParams {
  StrokeLimits stroke{};
  float brake_decel_mps2 = 0.7f;      // ACMAX (a_b)
  int fade_in_cycles = 400;           // NC2 at DT = 0.016 s (6.4 s); convert with cycles_at()
  float dt_s = 0.016f;                // H
  float braking_coefficient = 0.99f;  // b0 (the listing's 1.98 = 2*b0)
  float clamp_fraction = 0.999f;      // final clamp to 0.999 of the limits
};

struct LimiterOutput {
  LegVector extension_m = LegVector::Zero();   // RLI: limited extensions sent to the actuators
  LegVector velocity_mps = LegVector::Zero();  // RLID
  LegVector accel_mps2 = LegVector::Zero();    // RLIDD
  bool brake = false;  // FLAG2: 1 from brake onset until release (seed); "limiting" (others)
};

class LegLimiter {
 public:
  virtual ~LegLimiter() = default;

  // One step. `desired_m` = LI (JACKDRVR Eq. 2.7), `desired_pose` = X..PSI of the cueing,
  // `limited_pose` = INVPLF of the previous step's limited extensions (SSI, BETAS).
  virtual const LimiterOutput& step(const LegVector& desired_m, const PlatformPose& desired_pose,
                                    const PlatformPose& limited_pose) noexcept = 0;

  // RESETC2's braked branch: clear RLID, RLIDO, IT2, FLAG2 (the limited extensions stay).
  virtual void clear_braking() noexcept = 0;

  virtual const LimiterOutput& output() const noexcept = 0;
};

}  // namespace mcc::algo

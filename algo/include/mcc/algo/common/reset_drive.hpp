#pragma once
// RESETC2 (listing 8.14): the RESET-mode drive of every degree of freedom to neutral with a
// second-order filter (omega_n = 1 rad/s, 2*zeta*omega_n = TWOZOMGN = 3: overdamped,
// zeta = 1.5) whose acceleration and velocity are limited. The limits are those of the
// degrees of freedom (the "performance limit of the base"), not of single actuators.

#include <algorithm>

#include "mcc/algo/types.hpp"

namespace mcc::algo {

struct ResetDriveParams {
  float translational_accel_limit_mps2 = 0.294f;    // T_ACCLIM (0.03 g)
  float translational_velocity_limit_mps = 0.610f;  // T_VELLIM
  float angular_accel_limit_radps2 = 0.03491f;      // A_ACCLIM (2 deg/s^2)
  float angular_velocity_limit_radps = 0.2617f;     // A_VELLIM (15 deg/s)
  float two_zeta_omega_radps = 3.0f;                // TWOZOMGN
};

namespace detail {
// One axis of RESETC2: XDDF = -X - TWOZOMGN*XD; XDD = CLIMIT(XDDF); XD = CLIMIT(XD + XDD*H);
// X = X + XD*H (semi-implicit Euler, as listed). omega_n^2 = 1 is implicit in "-X".
inline float reset_axis(float& x, float& xd, float two_zeta_omega, float acc_lim, float vel_lim,
                        float h) noexcept {
  const float xddf = -x - two_zeta_omega * xd;
  const float xdd = std::min(std::max(xddf, -acc_lim), acc_lim);
  const float xdf = xd + xdd * h;
  xd = std::min(std::max(xdf, -vel_lim), vel_lim);
  x = x + xd * h;
  return xdd;
}
}  // namespace detail

// One RESET step on the desired platform states (comint2). XDD, YDD, ZDD receive the
// limited translational accelerations; the listing keeps no angular accelerations.
inline void reset_drive_step(const ResetDriveParams& p, PlatformCommand& c, float h) noexcept {
  for (int i = 0; i < 3; ++i) {
    c.accel_mps2(i) =
        detail::reset_axis(c.position_m(i), c.velocity_mps(i), p.two_zeta_omega_radps,
                           p.translational_accel_limit_mps2, p.translational_velocity_limit_mps, h);
  }
  // The listing drives PSI, then THETA, then PHI; the axes are independent.
  for (int i = 2; i >= 0; --i) {
    (void)detail::reset_axis(c.euler_rad(i), c.euler_rate_radps(i), p.two_zeta_omega_radps,
                             p.angular_accel_limit_radps2, p.angular_velocity_limit_radps, h);
  }
}

// RESETC2's braked branch (IF (FLAG2.EQ.1) THEN X..PSI = SSI, BETAS): a one-shot request from
// the limiter, applied at the start of the next RESET step, before the drive. Velocities are
// left as they are, as in the listing.
class ResetPoseRequest {
 public:
  void request(const PlatformPose& pose) noexcept {
    pose_ = pose;
    pending_ = true;
  }
  void apply_to(PlatformCommand& c) noexcept {
    if (!pending_)
      return;
    c.position_m = pose_.position_m;
    c.euler_rad = pose_.euler_rad;
    pending_ = false;
  }
  bool pending() const noexcept { return pending_; }

 private:
  bool pending_ = false;  // FLAG2
  PlatformPose pose_;     // SSI, BETAS (INVPLF of the limited legs)
};

}  // namespace mcc::algo

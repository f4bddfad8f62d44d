#pragma once
// WTRIM3 (listing 8.21, Section 2.7, Eq. 2.9): in HOLD, first-order washout filters
// theta_dot/a_x = b1*s/(s + a0) (and phi_dot/a_y likewise) raise the tilt from neutral to the
// attitude that balances the steady body accelerations present at the start; the rates are
// integrated (trapezoid) into the tilt angles, which become the desired PHI and THE.

#include "mcc/algo/common/tilt_coordination.hpp"

namespace mcc::algo {

struct TiltTrimParams {
  float roll_gain = -0.019f;           // T1N1 (b1 of the roll filter, from a_y)
  float roll_pole_radps = 0.333333f;   // T1D0 (a0)
  float pitch_gain = 0.019f;           // T2N1 (b1 of the pitch filter, from a_x)
  float pitch_pole_radps = 0.333333f;  // T2D0 (a0)
};

class TiltTrim {
 public:
  // Zeroes XHO and ACAO (RESET branch).
  void reset() noexcept { *this = TiltTrim{}; }

  // One HOLD step: updates the tilt state and the desired PHI, THE, PHID, THED.
  void step(const TiltTrimParams& p, const Vec3& accel_body_mps2, TiltState& tilt,
            PlatformCommand& cmd, float dt) noexcept {
    // Observable-canonical washout: x' = -a0*(x + b1*u), y = x + b1*u (explicit Euler).
    const float xh0 =
        xh_old_(0) + dt * (-p.roll_pole_radps * (xh_old_(0) + p.roll_gain * accel_old_(1)));
    tilt.rate(0) = xh0 + p.roll_gain * accel_body_mps2.y();
    const float xh1 =
        xh_old_(1) + dt * (-p.pitch_pole_radps * (xh_old_(1) + p.pitch_gain * accel_old_(0)));
    tilt.rate(1) = xh1 + p.pitch_gain * accel_body_mps2.x();
    const Vec2 xh(xh0, xh1);
    for (int k = 0; k < 2; ++k) {
      tilt.angle(k) = tilt.angle_old(k) + dt * 0.5f * (tilt.rate(k) + tilt.rate_old(k));
      tilt.rate_old(k) = tilt.rate(k);
      tilt.angle_old(k) = tilt.angle(k);
      tilt.limited_angle_old(k) = tilt.angle_old(k);
      xh_old_(k) = xh(k);
      accel_old_(k) = accel_body_mps2(k);
    }
    cmd.euler_rad.x() = tilt.angle(0);
    cmd.euler_rad.y() = tilt.angle(1);
    cmd.euler_rate_radps.x() = tilt.rate(0);
    cmd.euler_rate_radps.y() = tilt.rate(1);
  }

 private:
  Vec2 xh_old_ = Vec2::Zero();     // XHO
  Vec3 accel_old_ = Vec3::Zero();  // ACAO (3 elements; WTRIM3 uses the first two)
};

}  // namespace mcc::algo

#pragma once
// Tilt-coordination state shared by WTRIM3 (HOLD) and INTEG3 / INTEG4 (OPERATE), and the
// rate-limited tilt of Eq. (3.3)-(3.4). Index 0 is roll (phi), 1 is pitch (theta).

#include <algorithm>

#include "mcc/algo/types.hpp"

namespace mcc::algo {

struct TiltState {
  Vec2 rate = Vec2::Zero();               // BSDT: desired tilt rate (filter output)
  Vec2 rate_old = Vec2::Zero();           // BSDTO
  Vec2 angle = Vec2::Zero();              // BETAST: desired tilt angle
  Vec2 angle_old = Vec2::Zero();          // BETASTO
  Vec2 limited_angle = Vec2::Zero();      // BETASTL: commanded (rate-limited) tilt angle
  Vec2 limited_angle_old = Vec2::Zero();  // BETASTLO
  Vec2 limited_rate = Vec2::Zero();       // BSDTL
};

struct TiltLimitParams {
  float rate_limit_radps = 0.0873f;  // BDLIM: 5 deg/s (WINIT2)
  float feedback_per_step = 0.005f;  // the 0.005 of Eq. (3.3) at DT = 0.016 s
};

// Eq. (3.3)-(3.4) for one channel, after BETAST(K) has been integrated:
//   DIF = k*(BETAST - BETASTLO) + (BETAST - BETASTO)
//   BETASTL = BETASTLO + clamp(DIF, -BDLIM*DT, BDLIM*DT);  BSDTL = (BETASTL - BETASTLO)/DT
// then the "old" values move on (BETASTO, BETASTLO, BSDTO), as in INTEG3 / INTEG4.
inline void limit_tilt_channel(TiltState& s, int k, const TiltLimitParams& p, float dt) noexcept {
  const float dif =
      p.feedback_per_step * (s.angle(k) - s.limited_angle_old(k)) + (s.angle(k) - s.angle_old(k));
  const float step = p.rate_limit_radps * dt;
  s.limited_angle(k) = s.limited_angle_old(k) + std::max(-step, std::min(step, dif));
  s.limited_rate(k) = (s.limited_angle(k) - s.limited_angle_old(k)) / dt;
  s.angle_old(k) = s.angle(k);
  s.limited_angle_old(k) = s.limited_angle(k);
  s.rate_old(k) = s.rate(k);
}

}  // namespace mcc::algo

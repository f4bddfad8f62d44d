#pragma once
// Touchdown effects of Parrish and Martin (Section 1), at the top of WASHOPT3 / NEWOPT4:
//  - the heave scaling gain and limit switch instantly between in-air and on-ground sets;
//  - the runway-roughness amplitude fades in/out through the SQWASH/EA fairing filter.

#include <algorithm>
#include <cmath>

#include "mcc/algo/common/input_scaling.hpp"

namespace mcc::algo {

// The SQWASH / DELSQ / SQWASHP fairing filter. Effective pole 2*EA-1 (see discrete_time.hpp).
class TouchdownFairing {
 public:
  explicit TouchdownFairing(float ea = 0.939413f) noexcept : ea_(ea) {}

  // One step with SQWASHI = on_ground (0 or 1). Runs in every mode, as in the listing.
  // Returns SQWASHP, the faired on-ground weight of the runway roughness.
  float step(bool on_ground) noexcept {
    const float sqwashi = on_ground ? 1.0f : 0.0f;
    const float sqwash = sqwashp_ * ea_ + sqwashi * (1.0f - ea_);
    const float delsq = std::max(std::min(sqwash - sqwashp_, 1.0f), -1.0f);
    sqwashp_ = sqwash + delsq;
    return sqwashp_;
  }

  float faired_weight() const noexcept { return sqwashp_; }
  float factor() const noexcept { return ea_; }

 private:
  float ea_;              // EA
  float sqwashp_ = 0.0f;  // SQWASHP (WINIT2: 0.0; the listing never resets it)
};

// Blend of the heave gain for SQWASHI (GZ = AA*GZ0 + SQWASHI*GZS, AA = 1 - SQWASHI).
inline CubicGain heave_gain_for(const InputScalingGains& g, bool on_ground) noexcept {
  const float s = on_ground ? 1.0f : 0.0f;
  const float a = 1.0f - s;
  return {a * g.heave_in_air.c1 + s * g.heave_on_ground.c1,
          a * g.heave_in_air.c2 + s * g.heave_on_ground.c2,
          a * g.heave_in_air.c3 + s * g.heave_on_ground.c3};
}
inline float heave_accel_limit_for(const InputScalingGains& g, bool on_ground) noexcept {
  const float s = on_ground ? 1.0f : 0.0f;
  return (1.0f - s) * g.accel_limit_in_air_mps2 + s * g.accel_limit_on_ground_mps2;
}

// Runway roughness (WINIT2: XKA0, XKAS, WB, XKG): z offset XKA*sin((WB + XKG*VGSPD)*T)
// added to the heave displacement by INTEG3 / INTEG4.
struct RunwayRoughnessParams {
  float amplitude_in_air_m = 0.0f;         // XKA0
  float amplitude_on_ground_m = 0.00027f;  // XKAS
  float base_frequency_radps = 30.0f;      // WB
  float speed_gain_rad_per_m = 0.1f;       // XKG: rad/s per m/s of ground speed
};

// XKA = (1 - SQWASHP)*XKA0 + SQWASHP*XKAS.
inline float roughness_amplitude(const RunwayRoughnessParams& p, float sqwashp) noexcept {
  return (1.0f - sqwashp) * p.amplitude_in_air_m + sqwashp * p.amplitude_on_ground_m;
}
// XKA*SIN((WB+XKG*VGSPD)*T), T = time since RESET advanced in OPERATE.
inline float roughness_offset_m(const RunwayRoughnessParams& p, float amplitude_m,
                                float ground_speed_mps, float t_s) noexcept {
  return amplitude_m *
         std::sin((p.base_frequency_radps + p.speed_gain_rad_per_m * ground_speed_mps) * t_s);
}

}  // namespace mcc::algo

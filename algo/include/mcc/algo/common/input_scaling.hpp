#pragma once
// Nonlinear input limiting and cubic scaling (Section 2.4, Eq. 2.3; GAINOPT3 / GAINOPT4).

#include <algorithm>
#include <cmath>

#include "mcc/algo/types.hpp"

namespace mcc::algo {

// y = c1*x + c2*x^2 + c3*x^3 for x >= 0, applied to |x| with the sign of x (GAINOPT).
struct CubicGain {
  float c1 = 0.0f;
  float c2 = 0.0f;
  float c3 = 0.0f;

  // Evaluates the polynomial on a magnitude, in the listing's order of operations.
  constexpr float on_magnitude(float mag) const noexcept {
    return c1 * mag + c2 * (mag * mag) + c3 * (mag * mag * mag);
  }
};

// Eq. (2.3): the cubic through (0,0) and (xmax, ymax) with slope s0 at 0 and s1 at xmax.
// c0 = 0, c1 = s0, c2 = (3*ymax - 2*s0*xmax - s1*xmax)/xmax^2, c3 = (s0*xmax - 2*ymax +
// s1*xmax)/xmax^3. Computed in double: this is a design tool, not loop code.
struct CubicGainDesign {
  double c1, c2, c3;
};
constexpr CubicGainDesign design_cubic_gain(double s0, double s1, double xmax,
                                            double ymax) noexcept {
  return {s0, (3.0 * ymax - 2.0 * s0 * xmax - s1 * xmax) / (xmax * xmax),
          (s0 * xmax - 2.0 * ymax + s1 * xmax) / (xmax * xmax * xmax)};
}

// The coefficient sets of one algorithm (GX3..GR3 of WINIT2 or GX4..GR4 of WINIT4) and the
// shared limits AMX (translational, m/s^2) and BMX (rotational, rad/s).
struct InputScalingGains {
  CubicGain surge, sway, heave_in_air, heave_on_ground, roll, pitch, yaw;
  float accel_limit_in_air_mps2 = 0.0f;     // AMX30 / AMX40
  float accel_limit_on_ground_mps2 = 0.0f;  // AMX3S / AMX4S
  float rate_limit_radps = 0.0f;            // BMX3 / BMX4
};

struct ScaledInputs {
  Vec3 accel_mps2;   // A2N
  Vec3 rates_radps;  // BADN
};

namespace detail {
inline float signed_cubic(const CubicGain& g, float mag, float x) noexcept {
  // FORTRAN SIGN(1., X) is +1 for X >= 0 (and for -0.0 on most compilers): copysign would
  // give -1 for -0.0, which only flips a zero, so the result is the same.
  return x >= 0.0f ? g.on_magnitude(mag) : -g.on_magnitude(mag);
}
}  // namespace detail

// GAINOPT3 / GAINOPT4 with the heave gain and limit already faired for touchdown
// (GZ = (1-SQWASHI)*GZ0 + SQWASHI*GZS, AMX likewise; see TouchdownFairing).
//  1. Absolute values of the inertial accelerations A2 and Euler rates BETAAD.
//  2. Shared limit: if the largest magnitude exceeds the limit, all three magnitudes are
//     scaled by limit/largest (the direction of the vector is kept).
//  3. Cubic scaling of each magnitude, with the sign of the input.
inline ScaledInputs scale_inputs(const InputScalingGains& g, const CubicGain& heave,
                                 float accel_limit_mps2, const Vec3& accel_inertial_mps2,
                                 const Vec3& euler_rates_radps) noexcept {
  Vec3 aa = accel_inertial_mps2.cwiseAbs();
  Vec3 ba = euler_rates_radps.cwiseAbs();
  const float aam = std::max(aa.x(), std::max(aa.y(), aa.z()));
  const float bam = std::max(ba.x(), std::max(ba.y(), ba.z()));
  if (aam > accel_limit_mps2)
    aa *= accel_limit_mps2 / aam;
  if (bam > g.rate_limit_radps)
    ba *= g.rate_limit_radps / bam;
  ScaledInputs out;
  out.accel_mps2 << detail::signed_cubic(g.surge, aa.x(), accel_inertial_mps2.x()),
      detail::signed_cubic(g.sway, aa.y(), accel_inertial_mps2.y()),
      detail::signed_cubic(heave, aa.z(), accel_inertial_mps2.z());
  out.rates_radps << detail::signed_cubic(g.roll, ba.x(), euler_rates_radps.x()),
      detail::signed_cubic(g.pitch, ba.y(), euler_rates_radps.y()),
      detail::signed_cubic(g.yaw, ba.z(), euler_rates_radps.z());
  return out;
}

}  // namespace mcc::algo

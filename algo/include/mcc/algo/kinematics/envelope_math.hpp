#pragma once
// The closed-form pieces of the envelope limiter (docs/envelope-limiter.md), kept apart so that
// tests and tools can evaluate the same formulas the limiter uses.
//
// Discrete braking curve. A leg that moves with velocity v during the next step (position
// update r(k+1) = r(k) + v*dt, the backward-difference velocity of the listing's RLID) and then
// decelerates by a*dt per step travels at most v*dt + v^2/(2a) before it stops (the sum of the
// staircase v-a*dt, v-2a*dt, ... times dt is below the area v^2/(2a)). The largest v with
// v*dt + v^2/(2a) <= gap is
//     v_max(gap) = a * (sqrt(dt^2 + 2*gap/a) - dt) = 2*gap / (dt + sqrt(dt^2 + 2*gap/a)),
// the discrete form of Figure A.2's l_avail = v^2/(2*b0*a_b); the second form has no
// cancellation for small gaps. As dt -> 0 it tends to sqrt(2*a*gap).

#include <algorithm>
#include <cmath>

namespace mcc::algo::envelope {

// Braking-curve speed for `gap_m` of free stroke at deceleration `decel_mps2` (0 for gap <= 0).
inline float braking_curve_speed(float gap_m, float decel_mps2, float dt_s) noexcept {
  if (!(gap_m > 0.0f))
    return 0.0f;
  const float root = std::sqrt(dt_s * dt_s + 2.0f * gap_m / decel_mps2);
  return 2.0f * gap_m / (dt_s + root);
}

// Continuous-time minimum time to bring a double integrator from (x, v) to rest at the origin
// with |acceleration| <= a (bang-bang). Used to state the recovery time of the merge: the
// error e = RLI - LI and its rate obey a double integrator driven by the limiter's own
// acceleration. Computed in double; both branches are bounded by (|v| + 2 sqrt(v^2/2 + a|x|))/a.
inline double min_time_to_rest_s(double x_m, double v_mps, double a_mps2) noexcept {
  // Reflect so that x >= 0.
  if (x_m < 0.0) {
    x_m = -x_m;
    v_mps = -v_mps;
  }
  const double curve = -std::sqrt(2.0 * a_mps2 * x_m);  // switching curve, velocity toward 0
  if (v_mps >= curve) {
    // Accelerate toward the origin, then brake on the curve.
    return (v_mps + 2.0 * std::sqrt(0.5 * v_mps * v_mps + a_mps2 * x_m)) / a_mps2;
  }
  // Too fast toward the origin: brake through it, come back on the curve from the other side.
  return (-v_mps + 2.0 * std::sqrt(std::max(0.0, 0.5 * v_mps * v_mps - a_mps2 * x_m))) / a_mps2;
}

}  // namespace mcc::algo::envelope

#pragma once
// Conversion of the listing's per-step constants to another time step.
//
// The listing was tuned for DT = 0.016 s (62.5 Hz, Section 4.2). A few of its constants are
// per-step quantities, not continuous-time coefficients. Each conversion below is derived
// from the discrete dynamics the constant sits in, so that the behaviour in seconds is
// preserved, and returns exactly the listing's value at DT = 0.016 s.

#include <cmath>

namespace mcc::algo {

// Time step of the listing (Section 4.2): 16 ms, 62.5 Hz.
inline constexpr float kSeedTimeStepS = 0.016f;

// Ratio dt / 0.016, computed in double so that 0.016 gives exactly 1.
inline double seed_step_ratio(float dt_s) noexcept {
  return static_cast<double>(dt_s) / static_cast<double>(kSeedTimeStepS);
}

// Riccati learning rate MU (Eq. 4.6, NFILX/Y/Z/R). P(k+1) = P(k) + MU * dP is an explicit
// Euler step of the neural network's gradient flow dP/dt = (MU/DT) * dP with the same
// number of presentations per step, so MU scales with DT / 0.016.
inline float learning_rate_at(float mu_at_seed_step, float dt_s) noexcept {
  if (dt_s == kSeedTimeStepS)
    return mu_at_seed_step;
  return static_cast<float>(static_cast<double>(mu_at_seed_step) * seed_step_ratio(dt_s));
}

// Tilt feedback 0.005 of INTEG3/INTEG4 (Eq. 3.3). Without the rate limit the error between
// the desired and the limited tilt decays by (1 - k) per step; the same decay per second at
// another DT needs k' = 1 - (1 - k)^(DT / 0.016).
inline float tilt_feedback_at(float k_at_seed_step, float dt_s) noexcept {
  if (dt_s == kSeedTimeStepS)
    return k_at_seed_step;
  const double decay = std::pow(1.0 - static_cast<double>(k_at_seed_step), seed_step_ratio(dt_s));
  return static_cast<float>(1.0 - decay);
}

// Touchdown fairing factor EA (SQWASH logic of WASHOPT3/NEWOPT4). The listing computes
//   SQWASH  = EA*SQWASHP + (1-EA)*SQWASHI
//   SQWASHP = SQWASH + (SQWASH - SQWASHP)      (DELSQ, its +-1 clamp is never active)
// so SQWASHP(k+1) = (2*EA-1)*SQWASHP(k) + 2*(1-EA)*SQWASHI: the effective pole is 2*EA-1,
// not EA. Preserving the pole in seconds: (2*EA'-1) = (2*EA-1)^(DT/0.016).
inline float fairing_factor_at(float ea_at_seed_step, float dt_s) noexcept {
  if (dt_s == kSeedTimeStepS)
    return ea_at_seed_step;
  const double pole = 2.0 * static_cast<double>(ea_at_seed_step) - 1.0;
  const double pole_at_dt = std::pow(pole, seed_step_ratio(dt_s));
  return static_cast<float>(0.5 * (pole_at_dt + 1.0));
}

// A duration counted in cycles (e.g. NC2 = 400 cycles of the brake fade-in, 6.4 s) at
// another DT: the same duration in seconds, rounded to whole cycles, at least 1.
inline int cycles_at(int cycles_at_seed_step, float dt_s) noexcept {
  if (dt_s == kSeedTimeStepS)
    return cycles_at_seed_step;
  const double n = std::round(static_cast<double>(cycles_at_seed_step) / seed_step_ratio(dt_s));
  return n < 1.0 ? 1 : static_cast<int>(n);
}

}  // namespace mcc::algo

#pragma once
// Dryden vertical-gust model (MIL-F-8785C), used by the landing-turbulence maneuver.
//
// Spectrum of the vertical gust for airspeed V, scale length L and intensity sigma:
//   Phi_w(omega) = sigma^2 L/(pi V) (1 + 3 (L omega/V)^2) / (1 + (L omega/V)^2)^2,
// autocorrelation over the distance xi = V tau: R_w(xi) = sigma^2 (1 - xi/(2L)) exp(-xi/L).
// Shaping filter with tau_L = L/V, driven by unit-intensity white noise:
//   H_w(s) = sigma sqrt(tau_L) (1 + sqrt(3) tau_L s) / (1 + tau_L s)^2,
// whose output variance is exactly sigma^2 (for G = (b1 s + b0)/(s^2 + a1 s + a0) the
// variance is (b1^2 a0 + b0^2) / (2 a0 a1); here that is sigma^2 (3 + 1) / 4).
// Integrated on a fixed step h with the Euler-Maruyama scheme (white-noise increment
// sqrt(h) N(0,1)); the variance error of the discretisation is O(h / tau_L).

#include <cstdint>

#include "mcc/maneuvers/random.hpp"

namespace mcc::maneuvers {

struct DrydenParams {
  double sigma_mps = 1.5;      // sigma_w: 0.1 * W20 for "moderate" W20 = 15 m/s (30 kt)
  double length_m = 60.0;      // L_w: scale length (= altitude at low altitude, ~200 ft)
  double airspeed_mps = 70.0;  // V: true airspeed
  double step_s = 0.002;       // h: integration step of the shaping filter
  std::uint64_t seed = 0;      // PRNG seed
};

class DrydenVerticalGust {
 public:
  explicit DrydenVerticalGust(const DrydenParams& p) noexcept;

  // Advances one step h and returns the gust velocity w_g (m/s, along z, down positive).
  double step() noexcept;

  double time_constant_s() const noexcept { return tau_; }

 private:
  SplitMix64 rng_;
  double h_, sqrt_h_;
  double tau_;
  double a0_, a1_, b0_, b1_;  // controllable canonical form of H_w(s)
  double x1_ = 0.0, x2_ = 0.0;
};

}  // namespace mcc::maneuvers

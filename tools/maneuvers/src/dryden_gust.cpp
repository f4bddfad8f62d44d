#include "mcc/maneuvers/dryden_gust.hpp"

#include <cmath>

namespace mcc::maneuvers {

namespace {
constexpr double kSqrt3 = 1.7320508075688772;  // lead of the Dryden vertical filter
}

DrydenVerticalGust::DrydenVerticalGust(const DrydenParams& p) noexcept
    : rng_(p.seed), h_(p.step_s), sqrt_h_(std::sqrt(p.step_s)), tau_(p.length_m / p.airspeed_mps) {
  // H_w(s) = K (1 + sqrt3 tau s)/(1 + tau s)^2 = (b1 s + b0)/(s^2 + a1 s + a0).
  const double k = p.sigma_mps * std::sqrt(tau_);
  a1_ = 2.0 / tau_;
  a0_ = 1.0 / (tau_ * tau_);
  b1_ = k * kSqrt3 / tau_;
  b0_ = k / (tau_ * tau_);
}

double DrydenVerticalGust::step() noexcept {
  // Semi-implicit Euler-Maruyama on x1' = x2, x2' = -a0 x1 - a1 x2 + n(t).
  x2_ += h_ * (-a0_ * x1_ - a1_ * x2_) + sqrt_h_ * rng_.gaussian();
  x1_ += h_ * x2_;
  return b0_ * x1_ + b1_ * x2_;
}

}  // namespace mcc::maneuvers

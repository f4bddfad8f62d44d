#pragma once
// Closed-form building blocks of the maneuvers: smooth cosine ramps and their sums, with exact
// derivatives and integrals, so that an attitude and its rate, or an acceleration and the speed
// and distance it produces, are consistent at any sampling time.

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <vector>

namespace mcc::maneuvers::detail {

// 0 before t0, `amplitude` after t0 + duration, (1 - cos(pi u))/2 in between, u = (t-t0)/T.
// Its derivative is the half-sine pulse (pi/2T) sin(pi u): peak = pi/2 * amplitude / T.
struct CosineRamp {
  double t0_s = 0.0;
  double duration_s = 1.0;
  double amplitude = 0.0;

  double u(double t) const noexcept { return (t - t0_s) / duration_s; }

  double value(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    if (x >= 1.0)
      return amplitude;
    return amplitude * 0.5 * (1.0 - std::cos(std::numbers::pi * x));
  }
  double rate(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0 || x >= 1.0)
      return 0.0;
    return amplitude * 0.5 * std::numbers::pi / duration_s * std::sin(std::numbers::pi * x);
  }
  double second_rate(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0 || x >= 1.0)
      return 0.0;
    const double w = std::numbers::pi / duration_s;
    return amplitude * 0.5 * w * w * std::cos(std::numbers::pi * x);
  }
  // Integral from -infinity (i.e. from t0) to t.
  double integral(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    const double T = duration_s;
    if (x >= 1.0)
      return amplitude * (0.5 * T + (t - t0_s - T));
    return amplitude * T * 0.5 * (x - std::sin(std::numbers::pi * x) / std::numbers::pi);
  }
  // Double integral from t0 to t.
  double integral2(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    const double T = duration_s;
    constexpr double kInvPi2 = 1.0 / (std::numbers::pi * std::numbers::pi);
    if (x >= 1.0) {
      const double after = t - t0_s - T;
      const double at_end = amplitude * T * T * 0.5 * (0.5 - 2.0 * kInvPi2);
      return at_end + amplitude * 0.5 * T * after + amplitude * 0.5 * after * after;
    }
    return amplitude * T * T * 0.5 *
           (0.5 * x * x + (std::cos(std::numbers::pi * x) - 1.0) * kInvPi2);
  }
};

// An initial value plus a sum of ramps. Integrals are taken from `t_ref_s` (the ramps must not
// start before it), so integral(t) = initial * (t - t_ref) + sum of the ramps' integrals.
class RampProfile {
 public:
  RampProfile(double initial, double t_ref_s, std::initializer_list<CosineRamp> ramps = {})
      : initial_(initial), t_ref_(t_ref_s), ramps_(ramps) {}

  void add(const CosineRamp& r) { ramps_.push_back(r); }

  double value(double t) const noexcept {
    double v = initial_;
    for (const auto& r : ramps_)
      v += r.value(t);
    return v;
  }
  double rate(double t) const noexcept {
    double v = 0.0;
    for (const auto& r : ramps_)
      v += r.rate(t);
    return v;
  }
  double second_rate(double t) const noexcept {
    double v = 0.0;
    for (const auto& r : ramps_)
      v += r.second_rate(t);
    return v;
  }
  double integral(double t) const noexcept {
    double v = initial_ * (t - t_ref_);
    for (const auto& r : ramps_)
      v += r.integral(t);
    return v;
  }
  double integral2(double t) const noexcept {
    const double dt = t - t_ref_;
    double v = 0.5 * initial_ * dt * dt;
    for (const auto& r : ramps_)
      v += r.integral2(t);
    return v;
  }

 private:
  double initial_;
  double t_ref_;
  std::vector<CosineRamp> ramps_;
};

// Time at which a ramp of `total` amplitude starting at t0 over T reaches `level`
// (0 < level < total): the inverse of the cosine ramp.
inline double ramp_time_at_level(const CosineRamp& r, double level) noexcept {
  const double frac = level / r.amplitude;
  return r.t0_s + r.duration_s * std::acos(1.0 - 2.0 * frac) / std::numbers::pi;
}

}  // namespace mcc::maneuvers::detail

#pragma once
// Closed-form building blocks of the maneuvers: smooth ramps and their sums, with exact
// derivatives and integrals, so that an attitude and its rate, or an acceleration and the speed
// and distance it produces, are consistent at any sampling time.

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <vector>

namespace mcc::maneuvers::detail {

// A smooth step: 0 before t0, `amplitude` after t0 + duration, u = (t - t0) / T in between.
//  - Cosine:    (1 - cos(pi u))/2. Derivative: the half-sine pulse (pi/2T) sin(pi u), peak
//               pi/2 * amplitude / T; its second derivative jumps at both ends. Used for
//               accelerations and speeds (a jump of jerk or of acceleration is harmless there).
//  - Cycloidal: u - sin(2 pi u)/(2 pi). Derivative (1 - cos(2 pi u))/T, peak 2 * amplitude / T;
//               second derivative 2 pi sin(2 pi u)/T^2, continuous (zero at both ends). Used for
//               attitudes: the angular acceleration, which the cockpit's lever arm turns into a
//               linear acceleration, has no jump.
enum class RampShape { Cosine, Cycloidal };

struct Ramp {
  double t0_s = 0.0;
  double duration_s = 1.0;
  double amplitude = 0.0;
  RampShape shape = RampShape::Cosine;

  double u(double t) const noexcept { return (t - t0_s) / duration_s; }

  double value(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    if (x >= 1.0)
      return amplitude;
    if (shape == RampShape::Cosine)
      return amplitude * 0.5 * (1.0 - std::cos(kPi * x));
    return amplitude * (x - std::sin(2.0 * kPi * x) / (2.0 * kPi));
  }
  double rate(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0 || x >= 1.0)
      return 0.0;
    if (shape == RampShape::Cosine)
      return amplitude * 0.5 * kPi / duration_s * std::sin(kPi * x);
    return amplitude / duration_s * (1.0 - std::cos(2.0 * kPi * x));
  }
  double second_rate(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0 || x >= 1.0)
      return 0.0;
    const double T2 = duration_s * duration_s;
    if (shape == RampShape::Cosine)
      return amplitude * 0.5 * kPi * kPi / T2 * std::cos(kPi * x);
    return amplitude * 2.0 * kPi / T2 * std::sin(2.0 * kPi * x);
  }
  // Integral from t0 to t.
  double integral(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    const double T = duration_s;
    if (x >= 1.0)
      return amplitude * (0.5 * T + (t - t0_s - T));
    if (shape == RampShape::Cosine)
      return amplitude * T * 0.5 * (x - std::sin(kPi * x) / kPi);
    return amplitude * T * (0.5 * x * x + (std::cos(2.0 * kPi * x) - 1.0) / (4.0 * kPi * kPi));
  }
  // Double integral from t0 to t.
  double integral2(double t) const noexcept {
    const double x = u(t);
    if (x <= 0.0)
      return 0.0;
    const double T = duration_s;
    if (x >= 1.0) {
      const double after = t - t0_s - T;
      const double at_end = shape == RampShape::Cosine
                                ? amplitude * T * T * (0.25 - 1.0 / (kPi * kPi))
                                : amplitude * T * T * (1.0 / 6.0 - 1.0 / (4.0 * kPi * kPi));
      return at_end + amplitude * 0.5 * T * after + amplitude * 0.5 * after * after;
    }
    if (shape == RampShape::Cosine) {
      return amplitude * T * T * 0.5 * (0.5 * x * x + (std::cos(kPi * x) - 1.0) / (kPi * kPi));
    }
    return amplitude * T * T *
           (x * x * x / 6.0 + (std::sin(2.0 * kPi * x) / (2.0 * kPi) - x) / (4.0 * kPi * kPi));
  }

 private:
  static constexpr double kPi = std::numbers::pi;
};

inline Ramp cosine_ramp(double t0_s, double duration_s, double amplitude) {
  return {t0_s, duration_s, amplitude, RampShape::Cosine};
}
inline Ramp cycloidal_ramp(double t0_s, double duration_s, double amplitude) {
  return {t0_s, duration_s, amplitude, RampShape::Cycloidal};
}

// An initial value plus a sum of ramps. Integrals are taken from `t_ref_s` (the ramps must not
// start before it), so integral(t) = initial * (t - t_ref) + sum of the ramps' integrals.
class RampProfile {
 public:
  RampProfile(double initial, double t_ref_s, std::initializer_list<Ramp> ramps = {})
      : initial_(initial), t_ref_(t_ref_s), ramps_(ramps) {}

  void add(const Ramp& r) { ramps_.push_back(r); }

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
  std::vector<Ramp> ramps_;
};

// Time at which a ramp reaches `level` (between 0 and its amplitude): bisection on the monotonic
// ramp, to 1e-12 s.
inline double ramp_time_at_level(const Ramp& r, double level) noexcept {
  double lo = r.t0_s, hi = r.t0_s + r.duration_s;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((r.value(mid) - level) * r.amplitude < 0.0 ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace mcc::maneuvers::detail

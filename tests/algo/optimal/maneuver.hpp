#pragma once
// A deterministic synthetic maneuver for the optimal-algorithm tests: surge/sway/heave
// doublets and sines, a vertical gust from a first-order filtered pseudo-random sequence,
// rotation rates with a changing attitude, and a ground roll followed by lift-off.

#include <cmath>
#include <cstdint>

#include "mcc/algo/types.hpp"

namespace mcc::test {

class SyntheticManeuver {
 public:
  explicit SyntheticManeuver(float dt_s) : dt_(dt_s) {}

  mcc::algo::AircraftInput next() {
    const double t = static_cast<double>(k_++) * static_cast<double>(dt_);
    mcc::algo::AircraftInput in;
    const double doublet = std::sin(0.8 * t) > 0.0 ? 1.0 : -1.0;
    in.accel_mps2 = mcc::algo::Vec3(static_cast<float>(1.5 * doublet + 0.8 * std::sin(0.3 * t)),
                                    static_cast<float>(1.2 * std::sin(0.55 * t + 0.4)),
                                    static_cast<float>(0.9 * std::sin(1.7 * t)));
    in.omega_radps = mcc::algo::Vec3(static_cast<float>(0.12 * std::sin(0.9 * t)),
                                     static_cast<float>(0.08 * std::sin(0.6 * t + 1.0)),
                                     static_cast<float>(0.05 * std::sin(0.25 * t)));
    in.euler_rad = mcc::algo::Vec3(static_cast<float>(0.3 * std::sin(0.2 * t)),
                                   static_cast<float>(0.15 * std::sin(0.13 * t + 0.5)),
                                   static_cast<float>(std::fmod(0.05 * t, 6.283185307179586)));
    const double cycle = std::fmod(t, 40.0);
    in.on_ground = cycle < 15.0;
    in.ground_speed_mps = static_cast<float>(in.on_ground ? 4.0 * cycle : 70.0);
    // Gust: first-order low-pass (1 s) of a uniform LCG sequence, about 1 m/s rms.
    seed_ = seed_ * 1664525u + 1013904223u;
    const double white = (static_cast<double>(seed_ >> 8) / 16777216.0 - 0.5) * 12.0;
    gust_ += static_cast<double>(dt_) * (white - gust_);
    in.w_gust_mps = static_cast<float>(gust_);
    return in;
  }

 private:
  float dt_;
  std::uint64_t k_ = 0;
  std::uint32_t seed_ = 12345u;
  double gust_ = 0.0;
};

}  // namespace mcc::test

#pragma once
// Deterministic synthetic aircraft inputs for the nonlinear-algorithm tests.

#include <cmath>
#include <cstdint>

#include "mcc/algo/types.hpp"

namespace mcc::test::nl {

// A small deterministic pseudo-random generator (xorshift32), uniform in [-1, 1].
class Noise {
 public:
  explicit Noise(std::uint32_t seed) : s_(seed) {}
  float next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return static_cast<float>(s_ % 20001u) / 10000.0f - 1.0f;
  }

 private:
  std::uint32_t s_;
};

// Doublets, steps and sines on every axis, beyond the GAINOPT4 limits (AMX40 = 10 m/s^2,
// BMX4 = 1 rad/s), touchdowns and lift-offs every 50 s, gusts of +-8 m/s. t in seconds.
inline algo::AircraftInput aggressive_input(float t, Noise& noise) {
  algo::AircraftInput in;
  const float w = 0.9f;
  const float phase = std::fmod(t, 20.0f);
  const float doublet = phase < 2.0f ? 1.0f : (phase < 4.0f ? -1.0f : 0.0f);
  const float step = std::fmod(t, 40.0f) < 20.0f ? 1.0f : -1.0f;
  in.accel_mps2 << 12.0f * doublet + 3.0f * std::sin(w * t), 6.0f * step * std::sin(0.3f * t),
      -8.0f * std::sin(1.7f * t) + 2.0f * noise.next();
  in.omega_radps << 1.2f * std::sin(1.1f * t), 1.5f * doublet, 0.8f * step;
  in.euler_rad << 0.4f * std::sin(0.2f * t), 0.3f * std::sin(0.13f * t), std::fmod(0.5f * t, 6.2f);
  in.on_ground = std::fmod(t, 100.0f) > 50.0f;
  in.ground_speed_mps = in.on_ground ? 70.0f * (0.5f + 0.5f * std::sin(0.05f * t)) : 0.0f;
  in.w_gust_mps = 8.0f * noise.next();
  return in;
}

// A gentler maneuver: pitch doublet, surge step, a turn and light turbulence.
inline algo::AircraftInput realistic_input(float t, Noise& noise) {
  algo::AircraftInput in;
  const float phase = std::fmod(t, 30.0f);
  const float doublet = phase < 1.5f ? 1.0f : (phase < 3.0f ? -1.0f : 0.0f);
  const float surge_step = phase > 10.0f && phase < 20.0f ? 2.0f : 0.0f;
  in.accel_mps2 << surge_step + 0.3f * std::sin(0.7f * t), 1.0f * std::sin(0.25f * t),
      0.8f * doublet + 0.3f * noise.next();
  in.omega_radps << 0.1f * std::sin(0.5f * t), 0.12f * doublet, 0.05f * std::sin(0.1f * t);
  in.euler_rad << 0.2f * std::sin(0.1f * t), 0.05f + 0.05f * doublet, 0.3f * std::sin(0.02f * t);
  in.w_gust_mps = 2.0f * noise.next();
  return in;
}

}  // namespace mcc::test::nl

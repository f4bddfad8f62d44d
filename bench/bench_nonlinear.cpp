// One NonlinearCueing::step in OPERATE (NFILX/Y/Z/R, STATE4, INTEG4 and the common blocks),
// stepping through a precomputed maneuver: pitch doublets, surge steps, a sway sine, a yaw
// sweep, vertical doublets and turbulence, a touchdown and lift-off; never zeros, never RESET.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"

namespace {

using mcc::algo::AircraftInput;
using mcc::algo::Mode;
using mcc::algo::NonlinearConfig;
using mcc::algo::NonlinearCueing;

constexpr std::size_t kSamples = 4096;  // 65.5 s at 62.5 Hz, cycled

std::array<AircraftInput, kSamples> make_maneuver(float dt) {
  std::array<AircraftInput, kSamples> m{};
  std::uint32_t s = 2005u;
  auto noise = [&s]() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return static_cast<float>(s % 20001u) / 10000.0f - 1.0f;
  };
  float gust = 0.0f;
  for (std::size_t k = 0; k < kSamples; ++k) {
    const float t = static_cast<float>(k) * dt;
    const float phase = std::fmod(t, 16.0f);
    const float doublet = phase < 1.5f ? 1.0f : (phase < 3.0f ? -1.0f : 0.0f);
    const float surge_step = phase > 6.0f && phase < 12.0f ? 2.5f : -0.5f;
    gust = 0.95f * gust + 0.3f * noise();  // coloured vertical gust
    AircraftInput& in = m[k];
    in.accel_mps2 << surge_step + 0.4f * std::sin(0.9f * t), 1.5f * std::sin(0.35f * t),
        1.2f * doublet + 0.4f * noise();
    in.omega_radps << 0.15f * std::sin(0.6f * t), 0.15f * doublet, 0.08f * std::sin(0.2f * t);
    in.euler_rad << 0.2f * std::sin(0.1f * t), 0.05f + 0.06f * doublet, 0.4f * std::sin(0.03f * t);
    in.on_ground = t > 40.0f && t < 50.0f;
    in.ground_speed_mps = in.on_ground ? 60.0f : 0.0f;
    in.w_gust_mps = 3.0f * gust;
  }
  return m;
}

void run_step(benchmark::State& state, int presentations) {
  NonlinearConfig cfg;
  cfg.presentations = presentations;
  NonlinearCueing cue(cfg);
  static const auto maneuver = make_maneuver(cue.dt_s());
  for (int k = 0; k < 5; ++k)
    cue.step(Mode::Reset, AircraftInput{});
  for (int k = 0; k < 100; ++k)
    cue.step(Mode::Hold, maneuver[0]);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = cue.step(Mode::Operate, maneuver[i]);
    benchmark::DoNotOptimize(&c);
    benchmark::ClobberMemory();
    i = (i + 1) % kSamples;
  }
}

void BM_nonlinear_3_step(benchmark::State& state) {
  run_step(state, 3);
}
void BM_nonlinear_all_step(benchmark::State& state) {
  run_step(state, NonlinearConfig::kAllPresentations);
}

}  // namespace

BENCHMARK(BM_nonlinear_3_step);
BENCHMARK(BM_nonlinear_all_step);

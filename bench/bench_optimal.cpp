// One OptimalCueing::step (WASHOPT3 in OPERATE) over a realistic synthetic maneuver:
// surge doublets and sines, sway and heave sines, a vertical gust from a filtered
// pseudo-random sequence, rotation rates with a changing attitude (so LIBA does real trig),
// and ground rolls with lift-offs (fairing, on-ground heave gain, runway roughness).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mcc/algo/common/liba.hpp"
#include "mcc/algo/optimal/ofil3.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/algo/optimal/optimal_params.hpp"

namespace {

using mcc::algo::AircraftInput;
using mcc::algo::Vec3;

std::vector<AircraftInput> make_maneuver(std::size_t n, float dt) {
  std::vector<AircraftInput> v;
  v.reserve(n);
  std::uint32_t seed = 12345u;
  double gust = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * static_cast<double>(dt);
    AircraftInput in;
    const double doublet = std::sin(0.8 * t) > 0.0 ? 1.0 : -1.0;
    in.accel_mps2 = Vec3(static_cast<float>(1.5 * doublet + 0.8 * std::sin(0.3 * t)),
                         static_cast<float>(1.2 * std::sin(0.55 * t + 0.4)),
                         static_cast<float>(0.9 * std::sin(1.7 * t)));
    in.omega_radps = Vec3(static_cast<float>(0.12 * std::sin(0.9 * t)),
                          static_cast<float>(0.08 * std::sin(0.6 * t + 1.0)),
                          static_cast<float>(0.05 * std::sin(0.25 * t)));
    in.euler_rad = Vec3(static_cast<float>(0.3 * std::sin(0.2 * t)),
                        static_cast<float>(0.15 * std::sin(0.13 * t + 0.5)),
                        static_cast<float>(std::fmod(0.05 * t, 6.283185307179586)));
    const double cycle = std::fmod(t, 20.0);
    in.on_ground = cycle < 8.0;
    in.ground_speed_mps = static_cast<float>(in.on_ground ? 8.0 * cycle : 70.0);
    seed = seed * 1664525u + 1013904223u;
    const double white = (static_cast<double>(seed >> 8) / 16777216.0 - 0.5) * 12.0;
    gust += static_cast<double>(dt) * (white - gust);
    in.w_gust_mps = static_cast<float>(gust);
    v.push_back(in);
  }
  return v;
}

void BM_optimal_step_operate(benchmark::State& state) {
  mcc::algo::OptimalCueing cueing;
  const std::vector<AircraftInput> inputs = make_maneuver(4096, cueing.dt_s());
  (void)cueing.step(mcc::algo::Mode::Reset, inputs[0]);
  (void)cueing.step(mcc::algo::Mode::Hold, inputs[0]);
  std::size_t i = 0;
  for (auto _ : state) {
    const mcc::algo::PlatformCommand& out = cueing.step(mcc::algo::Mode::Operate, inputs[i]);
    benchmark::DoNotOptimize(&out);
    benchmark::ClobberMemory();
    i = (i + 1) & 4095u;
  }
}
BENCHMARK(BM_optimal_step_operate);

}  // namespace

// Parts of the step, for profiling: OFIL3 alone and LIBA + GAINOPT3 alone.
void BM_optimal_part_ofil3(benchmark::State& state) {
  mcc::algo::optimal::FilterBank bank;
  const std::vector<AircraftInput> inputs = make_maneuver(4096, 0.016f);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& out = bank.step(inputs[i].accel_mps2, inputs[i].omega_radps, 0.016f);
    benchmark::DoNotOptimize(&out);
    benchmark::ClobberMemory();
    i = (i + 1) & 4095u;
  }
}
BENCHMARK(BM_optimal_part_ofil3);

void BM_optimal_part_liba_gainopt3(benchmark::State& state) {
  const std::vector<AircraftInput> inputs = make_maneuver(4096, 0.016f);
  std::size_t i = 0;
  for (auto _ : state) {
    const mcc::algo::LibaOutput l = mcc::algo::liba(inputs[i]);
    const mcc::algo::ScaledInputs s = mcc::algo::scale_inputs(
        mcc::algo::optimal::kInputScaling, mcc::algo::optimal::kInputScaling.heave_in_air, 10.0f,
        l.accel_inertial_mps2, l.euler_rates_radps);
    benchmark::DoNotOptimize(&s);
    benchmark::ClobberMemory();
    i = (i + 1) & 4095u;
  }
}
BENCHMARK(BM_optimal_part_liba_gainopt3);

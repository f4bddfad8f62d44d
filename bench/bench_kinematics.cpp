// Kinematics timings (issue 3): JACKDRVR leg extensions + the seed braking limiter (`legs`),
// INVPLF warm-started with the analytic Jacobian (`invplf`, iterations per call reported),
// and the whole chain. Each steps through a lift-off-like trajectory at 62.5 Hz on
// langley-vms, not through zeros.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "mcc/algo/kinematics/invplf.hpp"
#include "mcc/algo/kinematics/leg_extensions.hpp"
#include "mcc/algo/kinematics/platform_kinematics.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"

namespace {

using namespace mcc::algo;

constexpr std::size_t kTrajectoryLength = 4096;  // 65.5 s at 62.5 Hz

// Surge, heave and pitch of a takeoff-like run with sway/roll/yaw activity, inside the
// workspace most of the time (the limiter tracks; it brakes now and then at the peaks).
const std::array<PlatformPose, kTrajectoryLength>& trajectory() {
  static const auto traj = [] {
    std::array<PlatformPose, kTrajectoryLength> t{};
    for (std::size_t k = 0; k < kTrajectoryLength; ++k) {
      const float s = 0.016f * static_cast<float>(k);
      PlatformPose& p = t[k];
      p.position_m = Vec3(0.35f * std::sin(0.31f * s), 0.15f * std::sin(0.53f * s + 1.0f),
                          -0.3f * std::sin(0.47f * s) + 0.05f * std::sin(7.0f * s));
      p.euler_rad = Vec3(0.12f * std::sin(0.61f * s + 0.3f), 0.2f * std::sin(0.29f * s + 0.7f),
                         0.1f * std::sin(0.17f * s));
    }
    return t;
  }();
  return traj;
}

void BM_legs_jackdrvr_seed_limiter(benchmark::State& state) {
  const PlatformGeometry g = mcc::boards::geometry_of(mcc::boards::kLangleyVms);
  SeedBrakingLimiter lim(mcc::boards::limiter_params_of(mcc::boards::kLangleyVms));
  const auto& traj = trajectory();
  const PlatformPose limited{};
  std::size_t k = 0;
  for (auto _ : state) {
    const PlatformPose& p = traj[k];
    k = (k + 1) & (kTrajectoryLength - 1);
    const LegVector li = leg_extensions(g, p);
    const LimiterOutput& out = lim.step(li, p, limited);
    benchmark::DoNotOptimize(out.extension_m.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_legs_jackdrvr_seed_limiter);

void BM_invplf_warm_start(benchmark::State& state) {
  const PlatformGeometry g = mcc::boards::geometry_of(mcc::boards::kLangleyVms);
  const auto& traj = trajectory();
  static const auto legs = [&] {
    std::array<LegVector, kTrajectoryLength> l{};
    for (std::size_t k = 0; k < kTrajectoryLength; ++k)
      l[k] = leg_extensions(g, traj[k]);
    return l;
  }();
  Invplf inv(g);
  std::size_t k = 0;
  double iterations = 0.0;
  double failures = 0.0;
  for (auto _ : state) {
    const InvplfResult r = inv.solve(legs[k]);
    k = (k + 1) & (kTrajectoryLength - 1);
    iterations += r.iterations;
    failures += r.ok() ? 0.0 : 1.0;
    benchmark::DoNotOptimize(inv.pose().position_m.data());
    benchmark::ClobberMemory();
  }
  state.counters["iterations_per_call"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["failures"] = failures;
}
BENCHMARK(BM_invplf_warm_start);

void BM_kinematics_chain_legs_limiter_invplf(benchmark::State& state) {
  const PlatformGeometry g = mcc::boards::geometry_of(mcc::boards::kLangleyVms);
  SeedBrakingLimiter lim(mcc::boards::limiter_params_of(mcc::boards::kLangleyVms));
  PlatformKinematics kin(g, lim);
  const auto& traj = trajectory();
  std::size_t k = 0;
  double iterations = 0.0;
  for (auto _ : state) {
    const KinematicsStep& s = kin.step(traj[k]);
    k = (k + 1) & (kTrajectoryLength - 1);
    iterations += s.invplf.iterations;
    benchmark::DoNotOptimize(s.limited.extension_m.data());
    benchmark::ClobberMemory();
  }
  state.counters["invplf_iterations_per_call"] =
      benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_kinematics_chain_legs_limiter_invplf);

}  // namespace

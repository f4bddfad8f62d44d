// Both cueing algorithms on the built-in maneuvers (tools/maneuvers):
//  - behaviour in seconds is preserved at another time step (issue 2: the surge step and the
//    pitch doublet at 62.5 Hz and at 500 Hz differ by less than 5 % of their peak platform
//    excursion), which exercises every per-step constant conversion of discrete_time.hpp;
//  - the Riccati solution P stays finite and alpha within its maximum over a 10-minute run of
//    every built-in maneuver;
//  - the desired platform states stay finite and bounded on every maneuver.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "mcc/algo/nonlinear/nonlinear_params.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/maneuvers/maneuvers.hpp"

namespace {

using mcc::algo::CueingConfig;
using mcc::algo::Mode;
using mcc::algo::MotionCueing;
using mcc::algo::NonlinearConfig;
using mcc::algo::NonlinearCueing;
using mcc::algo::OptimalCueing;
using mcc::algo::PlatformCommand;
using mcc::maneuvers::Sample;

enum class Algo { kOptimal, kNonlinear };

std::unique_ptr<MotionCueing> make(Algo a, float dt) {
  if (a == Algo::kOptimal) {
    CueingConfig c;
    c.dt_s = dt;
    return std::make_unique<OptimalCueing>(c);
  }
  NonlinearConfig c;
  c.dt_s = dt;
  return std::make_unique<NonlinearCueing>(c);
}

// Platform excursion of one step: x, y, z (m) and phi, theta, psi (rad).
using Pose6 = std::array<float, 6>;
Pose6 pose_of(const PlatformCommand& c) {
  return {c.position_m.x(), c.position_m.y(), c.position_m.z(),
          c.euler_rad.x(),  c.euler_rad.y(),  c.euler_rad.z()};
}

std::vector<Pose6> run(Algo a, const std::string& maneuver, float dt) {
  std::vector<Sample> samples;
  EXPECT_TRUE(mcc::maneuvers::generate_maneuver(maneuver, dt, samples)) << maneuver;
  auto cueing = make(a, dt);
  std::vector<Pose6> out;
  out.reserve(samples.size());
  for (const Sample& s : samples)
    out.push_back(pose_of(cueing->step(s.mode, s.input)));
  return out;
}

struct InvarianceCase {
  Algo algo;
  const char* maneuver;
};

class TimestepInvariance : public ::testing::TestWithParam<InvarianceCase> {};

// 62.5 Hz (the listing's DT) against 500 Hz: 0.016 = 8 * 0.002, so every coarse sample k has a
// fine sample 8k at the same time. For every DOF whose peak excursion is significant, the
// largest difference over the whole run must stay below 5 % of that DOF's peak.
TEST_P(TimestepInvariance, SameBehaviourInSecondsAt62_5HzAnd500Hz) {
  const auto [algo, maneuver] = GetParam();
  constexpr float kCoarse = 0.016f;
  constexpr float kFine = 0.002f;
  const std::vector<Pose6> coarse = run(algo, maneuver, kCoarse);
  const std::vector<Pose6> fine = run(algo, maneuver, kFine);
  ASSERT_FALSE(coarse.empty());
  ASSERT_GE(fine.size(), 8 * (coarse.size() - 1) + 1);

  static constexpr std::array<const char*, 6> kNames = {"x", "y", "z", "phi", "theta", "psi"};
  // Significance thresholds: 1 mm and 0.01 deg.
  static constexpr std::array<float, 6> kSignificant = {1e-3f,   1e-3f,   1e-3f,
                                                        1.7e-4f, 1.7e-4f, 1.7e-4f};
  int compared = 0;
  for (std::size_t d = 0; d < 6; ++d) {
    float peak = 0.0f, worst = 0.0f;
    for (std::size_t k = 0; k < coarse.size(); ++k) {
      peak = std::max(peak, std::fabs(coarse[k][d]));
      worst = std::max(worst, std::fabs(coarse[k][d] - fine[8 * k][d]));
    }
    if (peak < kSignificant[d])
      continue;
    ++compared;
    const float ratio = worst / peak;
    RecordProperty(std::string(kNames[d]) + "_peak", std::to_string(peak));
    RecordProperty(std::string(kNames[d]) + "_max_diff_over_peak", std::to_string(ratio));
    std::printf("  %-9s %-14s %-5s peak %.5g  max|diff| %.3g  = %.2f %% of peak\n",
                algo == Algo::kOptimal ? "optimal" : "nonlinear", maneuver, kNames[d],
                static_cast<double>(peak), static_cast<double>(worst),
                100.0 * static_cast<double>(ratio));
    EXPECT_LT(ratio, 0.05f) << kNames[d] << ": peak " << peak << ", max difference " << worst;
  }
  EXPECT_GE(compared, 2) << "the maneuver must move the platform in at least two DOF";
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, TimestepInvariance,
                         ::testing::Values(InvarianceCase{Algo::kOptimal, "surge-step"},
                                           InvarianceCase{Algo::kOptimal, "pitch-doublet"},
                                           InvarianceCase{Algo::kNonlinear, "surge-step"},
                                           InvarianceCase{Algo::kNonlinear, "pitch-doublet"}),
                         [](const auto& param_info) {
                           std::string n =
                               std::string(param_info.param.algo == Algo::kOptimal ? "optimal_"
                                                                                   : "nonlinear_") +
                               param_info.param.maneuver;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// How a maneuver is stretched to a long run.
enum class Extend {
  kRepeatOperate,  // repeat its OPERATE part (harsh: every repetition restarts the excitation)
  kHoldLast,       // hold its last input (the aircraft settles in its final state)
};

// Steps a maneuver, then extends it until `total_s` of platform time have run.
template <typename Fn>
void run_extended(MotionCueing& cueing, const std::vector<Sample>& samples, float dt,
                  double total_s, Extend extend, Fn&& after_step) {
  std::size_t first_operate = 0;
  while (first_operate < samples.size() && samples[first_operate].mode != Mode::Operate)
    ++first_operate;
  ASSERT_LT(first_operate, samples.size());
  const auto steps = static_cast<std::size_t>(total_s / static_cast<double>(dt));
  std::size_t i = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const Sample& s = samples[i];
    cueing.step(s.mode, s.input);
    after_step();
    if (++i == samples.size())
      i = extend == Extend::kRepeatOperate ? first_operate : i - 1;
  }
}

template <typename M>
bool all_finite(const M& m) {
  return m.allFinite();
}

TEST(LongRun, NonlinearRiccatiStaysFiniteAndAlphaBoundedOverTenMinutesOfEveryManeuver) {
  namespace nl = mcc::algo::nonlinear;
  constexpr float dt = 0.016f;
  for (std::string_view name : mcc::maneuvers::maneuver_names()) {
    SCOPED_TRACE(std::string(name));
    std::vector<Sample> samples;
    ASSERT_TRUE(mcc::maneuvers::generate_maneuver(name, dt, samples));
    for (int presentations : {3, NonlinearConfig::kAllPresentations}) {
      NonlinearConfig cfg;
      cfg.presentations = presentations;
      NonlinearCueing cueing(cfg);
      bool finite = true;
      float max_alpha_ratio = 0.0f;
      run_extended(cueing, samples, dt, 600.0, Extend::kRepeatOperate, [&] {
        finite = finite && all_finite(cueing.surge_network().solution()) &&
                 all_finite(cueing.sway_network().solution()) &&
                 all_finite(cueing.heave_network().solution()) &&
                 all_finite(cueing.yaw_network().solution()) &&
                 cueing.command().position_m.allFinite() && cueing.command().euler_rad.allFinite();
        const auto& a = cueing.alpha();
        max_alpha_ratio =
            std::max({max_alpha_ratio, a.surge / nl::kSurgeRiccati.alpha_max,
                      a.sway / nl::kSwayRiccati.alpha_max, a.heave / nl::kHeaveRiccati.alpha_max,
                      a.yaw / nl::kYawRiccati.alpha_max});
      });
      EXPECT_TRUE(finite) << "presentations " << presentations;
      EXPECT_LE(max_alpha_ratio, 1.0f) << "presentations " << presentations;
      std::printf("  %-20s presentations %-10d max alpha/alpha_max %.3f\n",
                  std::string(name).c_str(), presentations, static_cast<double>(max_alpha_ratio));
    }
  }
}

TEST(LongRun, BothAlgorithmsKeepTheDesiredStatesFiniteAndBoundedOnEveryManeuver) {
  constexpr float dt = 0.016f;
  for (Algo algo : {Algo::kOptimal, Algo::kNonlinear}) {
    for (std::string_view name : mcc::maneuvers::maneuver_names()) {
      SCOPED_TRACE(std::string(name));
      std::vector<Sample> samples;
      ASSERT_TRUE(mcc::maneuvers::generate_maneuver(name, dt, samples));
      auto cueing = make(algo, dt);
      float peak_pos = 0.0f, peak_ang = 0.0f;
      bool finite = true;
      run_extended(*cueing, samples, dt, 600.0, Extend::kHoldLast, [&] {
        const PlatformCommand& c = cueing->command();
        finite = finite && c.position_m.allFinite() && c.velocity_mps.allFinite() &&
                 c.accel_mps2.allFinite() && c.euler_rad.allFinite() &&
                 c.euler_rate_radps.allFinite();
        peak_pos = std::max(peak_pos, c.position_m.cwiseAbs().maxCoeff());
        peak_ang = std::max(peak_ang, c.euler_rad.cwiseAbs().maxCoeff());
      });
      EXPECT_TRUE(finite);
      // Neither algorithm washes out a sustained aircraft attitude (the rotational filters pass
      // Euler rates at DC), so repeating a climb-out would ratchet the tilt up: the maneuver is
      // held in its final state instead. Desired states then stay within metres / a radian.
      EXPECT_LT(peak_pos, 5.0f);
      EXPECT_LT(peak_ang, 1.0f);
      std::printf("  %-9s %-20s peak |pos| %.3f m  peak |angle| %.3f rad\n",
                  algo == Algo::kOptimal ? "optimal" : "nonlinear", std::string(name).c_str(),
                  static_cast<double>(peak_pos), static_cast<double>(peak_ang));
    }
  }
}

}  // namespace

// NEWOPT4 sequencing: rest, presentations, long aggressive runs, determinism, RESET, the
// runway-roughness time and the time-step conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "mcc/algo/common/discrete_time.hpp"
#include "mcc/algo/common/reset_drive.hpp"
#include "mcc/algo/common/seed_common_params.hpp"
#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "synthetic_inputs.hpp"

namespace {

using mcc::algo::AircraftInput;
using mcc::algo::Mode;
using mcc::algo::NonlinearConfig;
using mcc::algo::NonlinearCueing;
using mcc::algo::PlatformCommand;
namespace nl = mcc::algo::nonlinear;

std::vector<float> flatten(const PlatformCommand& c) {
  std::vector<float> v;
  for (const auto* x :
       {&c.position_m, &c.velocity_mps, &c.accel_mps2, &c.euler_rad, &c.euler_rate_radps}) {
    for (int i = 0; i < 3; ++i)
      v.push_back((*x)(i));
  }
  return v;
}

bool all_zero(const PlatformCommand& c) {
  for (float x : flatten(c)) {
    if (x != 0.0f)
      return false;
  }
  return true;
}

NonlinearConfig config(int presentations, float dt = mcc::algo::seed::kTimeStepS) {
  NonlinearConfig cfg;
  cfg.presentations = presentations;
  cfg.dt_s = dt;
  return cfg;
}

TEST(NonlinearCueing, RestInNeutralOut) {
  for (int presentations : {3, NonlinearConfig::kAllPresentations}) {
    NonlinearCueing cue(config(presentations));
    const AircraftInput rest;
    for (int k = 0; k < 10; ++k)
      EXPECT_TRUE(all_zero(cue.step(Mode::Reset, rest)));
    for (int k = 0; k < 200; ++k)
      EXPECT_TRUE(all_zero(cue.step(Mode::Hold, rest)));
    for (int k = 0; k < 2000; ++k) {
      const PlatformCommand& c = cue.step(Mode::Operate, rest);
      ASSERT_TRUE(all_zero(c)) << "step " << k;
    }
    EXPECT_EQ(cue.alpha().surge, 0.0f);
    EXPECT_EQ(cue.alpha().yaw, 0.0f);
    EXPECT_TRUE(cue.surge_filter().state().isZero(0.0f));
  }
}

TEST(NonlinearCueing, PresentationsClampPerChannel) {
  auto p = [](int n) { return NonlinearCueing(config(n)).presentations(); };
  const auto d = NonlinearCueing().presentations();
  EXPECT_EQ(d.surge, 3);
  EXPECT_EQ(d.sway, 3);
  EXPECT_EQ(d.heave, 3);
  EXPECT_EQ(d.yaw, 3);
  const auto all = p(NonlinearConfig::kAllPresentations);
  EXPECT_EQ(all.surge, 11);
  EXPECT_EQ(all.sway, 11);
  EXPECT_EQ(all.heave, 6);
  EXPECT_EQ(all.yaw, 5);
  const auto seven = p(7);
  EXPECT_EQ(seven.surge, 7);
  EXPECT_EQ(seven.heave, 6);
  EXPECT_EQ(seven.yaw, 5);
  const auto big = p(12);
  EXPECT_EQ(big.surge, 11);
  EXPECT_TRUE(mcc::algo::is_valid(config(1)));
  EXPECT_TRUE(mcc::algo::is_valid(config(NonlinearConfig::kAllPresentations)));
  EXPECT_FALSE(mcc::algo::is_valid(config(0)));
  EXPECT_FALSE(mcc::algo::is_valid(config(-3)));
  EXPECT_FALSE(mcc::algo::is_valid(config(3, 0.0f)));
  EXPECT_EQ(p(0).surge, 1);  // used as 1 if given anyway
}

// Runs RESET, HOLD, then n OPERATE steps of the realistic maneuver; returns the commands.
std::vector<std::vector<float>> run(NonlinearCueing& cue, int operate_steps) {
  mcc::test::nl::Noise noise(7u);
  std::vector<std::vector<float>> out;
  const float dt = cue.dt_s();
  for (int k = 0; k < 5; ++k)
    cue.step(Mode::Reset, AircraftInput{});
  for (int k = 0; k < 100; ++k)
    out.push_back(flatten(cue.step(Mode::Hold, mcc::test::nl::realistic_input(0.0f, noise))));
  for (int k = 0; k < operate_steps; ++k) {
    const float t = static_cast<float>(k) * dt;
    out.push_back(flatten(cue.step(Mode::Operate, mcc::test::nl::realistic_input(t, noise))));
  }
  return out;
}

TEST(NonlinearCueing, AllPresentationsEqualsTheChannelOrderAndDiffersFromThree) {
  NonlinearCueing all(config(NonlinearConfig::kAllPresentations));
  NonlinearCueing eleven(config(11));
  NonlinearCueing three(config(3));
  const auto a = run(all, 3000), e = run(eleven, 3000), t = run(three, 3000);
  EXPECT_EQ(a, e);  // bit-identical
  EXPECT_NE(a, t);
}

TEST(NonlinearCueing, DeterministicBitIdentical) {
  NonlinearCueing c1, c2;
  const auto a = run(c1, 5000), b = run(c2, 5000);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(std::memcmp(a[k].data(), b[k].data(), a[k].size() * sizeof(float)), 0) << k;
  }
  const auto& p1 = c1.surge_network().solution();
  const auto& p2 = c2.surge_network().solution();
  EXPECT_EQ(std::memcmp(p1.data(), p2.data(), sizeof(float) * 144), 0);
}

// Ten minutes of inputs beyond every limit: P stays finite, alpha never exceeds its maximum
// (and reaches it, so the clamp is exercised), the padding of P stays exactly zero.
TEST(NonlinearCueing, LongAggressiveRunKeepsPFiniteAndAlphaBounded) {
  for (int presentations : {3, NonlinearConfig::kAllPresentations}) {
    NonlinearCueing cue(config(presentations));
    mcc::test::nl::Noise noise(99u);
    for (int k = 0; k < 5; ++k)
      cue.step(Mode::Reset, AircraftInput{});
    for (int k = 0; k < 200; ++k)
      cue.step(Mode::Hold, AircraftInput{});
    const int steps = static_cast<int>(600.0f / cue.dt_s());
    NonlinearCueing::Alphas peak;
    for (int k = 0; k < steps; ++k) {
      const float t = static_cast<float>(k) * cue.dt_s();
      const auto& c = cue.step(Mode::Operate, mcc::test::nl::aggressive_input(t, noise));
      const auto& a = cue.alpha();
      ASSERT_LE(a.surge, nl::kSurgeRiccati.alpha_max);
      ASSERT_LE(a.sway, nl::kSwayRiccati.alpha_max);
      ASSERT_LE(a.heave, nl::kHeaveRiccati.alpha_max);
      ASSERT_LE(a.yaw, nl::kYawRiccati.alpha_max);
      peak.surge = std::max(peak.surge, a.surge);
      peak.sway = std::max(peak.sway, a.sway);
      peak.heave = std::max(peak.heave, a.heave);
      peak.yaw = std::max(peak.yaw, a.yaw);
      if (k % 500 == 0) {
        ASSERT_TRUE(cue.surge_network().solution().allFinite()) << k;
        ASSERT_TRUE(cue.sway_network().solution().allFinite()) << k;
        ASSERT_TRUE(cue.heave_network().solution().allFinite()) << k;
        ASSERT_TRUE(cue.yaw_network().solution().allFinite()) << k;
      }
      for (float x : flatten(c))
        ASSERT_TRUE(std::isfinite(x)) << k;
    }
    std::printf(
        "[ figures ] %d presentations: peak alpha surge %.3f sway %.3f heave %.3f yaw %.3f\n",
        cue.presentations().surge, static_cast<double>(peak.surge), static_cast<double>(peak.sway),
        static_cast<double>(peak.heave), static_cast<double>(peak.yaw));
    EXPECT_EQ(peak.yaw, nl::kYawRiccati.alpha_max);  // the clamp was active
    const auto& px = cue.surge_network().solution();
    for (int i = 0; i < 12; ++i) {
      EXPECT_EQ(px(11, i), 0.0f);
      EXPECT_EQ(px(i, 11), 0.0f);
    }
  }
}

// RESET reloads P from the P*VEC data and zeroes the filter states.
TEST(NonlinearCueing, ResetReloadsPAndZeroesStates) {
  NonlinearCueing cue;
  run(cue, 2000);
  ASSERT_NE(cue.surge_network().solution(), cue.surge_network().initial_solution());
  cue.step(Mode::Reset, AircraftInput{});
  EXPECT_EQ(cue.surge_network().solution(), cue.surge_network().initial_solution());
  EXPECT_EQ(cue.heave_network().solution(), cue.heave_network().initial_solution());
  EXPECT_TRUE(cue.surge_filter().state().isZero(0.0f));
  EXPECT_TRUE(cue.yaw_filter().state().isZero(0.0f));
  EXPECT_EQ(cue.runway_time_s(), 0.0f);
}

// RESETC2's FLAG2 branch: the drive starts from the requested pose, once.
TEST(NonlinearCueing, ResetFromPoseStartsTheDriveFromThePose) {
  NonlinearCueing cue;
  mcc::algo::PlatformPose pose;
  pose.position_m << 0.3f, -0.2f, 0.1f;
  pose.euler_rad << 0.05f, -0.04f, 0.1f;
  cue.reset_from_pose(pose);
  PlatformCommand expected;
  expected.position_m = pose.position_m;
  expected.euler_rad = pose.euler_rad;
  mcc::algo::reset_drive_step(mcc::algo::seed::kResetDrive, expected, cue.dt_s());
  EXPECT_EQ(flatten(cue.step(Mode::Reset, AircraftInput{})), flatten(expected));
  mcc::algo::reset_drive_step(mcc::algo::seed::kResetDrive, expected, cue.dt_s());
  EXPECT_EQ(flatten(cue.step(Mode::Reset, AircraftInput{})), flatten(expected));  // one-shot
}

// T is zeroed in RESET, used by INTEG4 and advanced after it: on the ground at rest the first
// OPERATE step has no roughness (sin 0), the second has XKA*sin((WB + XKG*VGSPD)*DT).
TEST(NonlinearCueing, RunwayRoughnessUsesTZeroOnTheFirstOperateStep) {
  NonlinearCueing cue;
  AircraftInput ground;
  ground.on_ground = true;
  ground.ground_speed_mps = 20.0f;
  mcc::algo::TouchdownFairing fairing(mcc::algo::seed::kFairingFactor);
  for (int k = 0; k < 3; ++k) {
    cue.step(Mode::Reset, ground);
    fairing.step(true);
  }
  EXPECT_EQ(cue.runway_time_s(), 0.0f);
  const float z1 = cue.step(Mode::Operate, ground).position_m.z();
  const float w1 = fairing.step(true);
  EXPECT_EQ(z1, 0.0f);
  EXPECT_EQ(cue.runway_time_s(), cue.dt_s());
  const float z2 = cue.step(Mode::Operate, ground).position_m.z();
  const float w2 = fairing.step(true);
  (void)w1;
  const auto& rr = mcc::algo::seed::kRunwayRoughness;
  const float expected = mcc::algo::roughness_offset_m(rr, mcc::algo::roughness_amplitude(rr, w2),
                                                       ground.ground_speed_mps, cue.dt_s());
  EXPECT_NE(z2, 0.0f);
  EXPECT_FLOAT_EQ(z2, expected);
}

TEST(NonlinearCueing, PerStepConstantsAtTheSeedStepAreTheListingValues) {
  NonlinearCueing cue;
  EXPECT_EQ(cue.surge_network().learning_rate(), 4.0E-6f);  // MUX
  EXPECT_EQ(cue.sway_network().learning_rate(), 4.0E-6f);   // MUY
  EXPECT_EQ(cue.heave_network().learning_rate(), 1.0E-7f);  // MUZ
  EXPECT_EQ(cue.yaw_network().learning_rate(), 2.0E-6f);    // MUR
  EXPECT_EQ(cue.tilt_feedback_per_step(), 0.005f);
  EXPECT_EQ(cue.fairing_factor(), mcc::algo::seed::kFairingFactor);
  NonlinearCueing fast(config(3, 0.002f));
  EXPECT_NEAR(fast.surge_network().learning_rate(), 0.5E-6f, 1e-12f);  // MU scales with DT
  EXPECT_LT(fast.tilt_feedback_per_step(), 0.005f);
}

// The same maneuver at 62.5 Hz and at 500 Hz: the desired platform states agree within 5 %
// of their peak excursion (behaviour in seconds is preserved by the conversions).
double rate_difference(Mode, int axis_kind, const char* name) {
  auto input_at = [axis_kind](float t) {
    AircraftInput in;
    if (axis_kind == 0) {  // surge step 2 m/s^2 for 10 s
      in.accel_mps2.x() = t < 10.0f ? 2.0f : 0.0f;
    } else {  // pitch doublet +-0.2 rad/s, 1 s each
      in.omega_radps.y() = t < 1.0f ? 0.2f : (t < 2.0f ? -0.2f : 0.0f);
    }
    return in;
  };
  auto simulate = [&](float dt) {
    NonlinearCueing cue(config(3, dt));
    cue.step(Mode::Reset, AircraftInput{});
    std::vector<std::vector<float>> samples;  // every 16 ms
    const int per_sample = static_cast<int>(std::lround(0.016 / static_cast<double>(dt)));
    const int steps = static_cast<int>(20.0f / dt);
    for (int k = 0; k < steps; ++k) {
      const auto& c = cue.step(Mode::Operate, input_at(static_cast<float>(k) * dt));
      if ((k + 1) % per_sample == 0)
        samples.push_back(flatten(c));
    }
    return samples;
  };
  const auto slow = simulate(0.016f), fast = simulate(0.002f);
  // Position X, Y, Z (0..2) and angles (9..11).
  const int channels[] = {0, 1, 2, 9, 10, 11};
  double worst = 0.0;
  for (int ch : channels) {
    double peak = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < slow.size(); ++k) {
      peak = std::max(peak, std::abs(static_cast<double>(slow[k][static_cast<std::size_t>(ch)])));
      diff = std::max(diff, std::abs(static_cast<double>(slow[k][static_cast<std::size_t>(ch)] -
                                                         fast[k][static_cast<std::size_t>(ch)])));
    }
    if (peak > 1e-3) {
      std::printf("[ figures ] %s, channel %d: peak %.4f, max |62.5 Hz - 500 Hz| = %.2f %%\n", name,
                  ch, peak, 100.0 * diff / peak);
      worst = std::max(worst, diff / peak);
    }
  }
  return worst;
}

TEST(NonlinearCueing, SeedStepAnd500HzAgreeWithin5Percent) {
  EXPECT_LT(rate_difference(Mode::Operate, 0, "surge step"), 0.05);
  EXPECT_LT(rate_difference(Mode::Operate, 1, "pitch doublet"), 0.05);
}

}  // namespace

// WASHOPT3 (listing 8.18) and INTEG3 (listing 8.3): the optimal algorithm end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "maneuver.hpp"
#include "mcc/algo/common/discrete_time.hpp"
#include "mcc/algo/common/input_scaling.hpp"
#include "mcc/algo/common/seed_common_params.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/algo/optimal/optimal_params.hpp"

namespace mcc::algo {
namespace {

constexpr float kDt = 0.016f;
constexpr double kG = 9.806178;  // WINIT2 G

int steps(double seconds, float dt = kDt) {
  return static_cast<int>(std::lround(seconds / static_cast<double>(dt)));
}

void run(OptimalCueing& c, Mode m, const AircraftInput& in, int n) {
  for (int k = 0; k < n; ++k)
    (void)c.step(m, in);
}

AircraftInput surge(float ax) {
  AircraftInput in;
  in.accel_mps2.x() = ax;
  return in;
}

bool all_zero(const PlatformCommand& c) {
  const Vec3* v[] = {&c.position_m, &c.velocity_mps, &c.accel_mps2, &c.euler_rad,
                     &c.euler_rate_radps};
  for (const Vec3* p : v)
    for (int i = 0; i < 3; ++i)
      if ((*p)(i) != 0.0f)
        return false;
  return true;
}

// Rest in, neutral out: RESET -> HOLD -> OPERATE with zero input gives exactly zero.
TEST(OptimalCueing, RestInNeutralOut) {
  OptimalCueing c;
  const AircraftInput rest;
  for (Mode m : {Mode::Reset, Mode::Hold, Mode::Operate}) {
    for (int k = 0; k < steps(20.0); ++k) {
      const PlatformCommand& out = c.step(m, rest);
      ASSERT_TRUE(all_zero(out)) << "mode " << static_cast<int>(m) << " step " << k;
    }
  }
}

// Listing behaviour (documented): standing still on the ground, the runway roughness still
// runs at WB = 30 rad/s with the faired amplitude XKAS = 0.27 mm; nothing else moves.
TEST(OptimalCueing, OnGroundAtRestOnlyTheRunwayRoughnessMoves) {
  OptimalCueing c;
  AircraftInput rest;
  rest.on_ground = true;
  run(c, Mode::Reset, rest, steps(5.0));
  run(c, Mode::Hold, rest, steps(2.0));
  float zmax = 0.0f;
  for (int k = 0; k < steps(10.0); ++k) {
    const PlatformCommand& out = c.step(Mode::Operate, rest);
    zmax = std::max(zmax, std::abs(out.position_m.z()));
    EXPECT_EQ(out.position_m.x(), 0.0f);
    EXPECT_EQ(out.euler_rad.y(), 0.0f);
  }
  EXPECT_NEAR(zmax, seed::kRunwayRoughness.amplitude_on_ground_m, 1e-6f);
}

// The tilt channel never exceeds BDLIM = 5 deg/s (0.0873 rad/s) under a large surge step,
// and the limit is actually reached.
TEST(OptimalCueing, TiltRateNeverExceedsBdlimUnderLargeSurgeStep) {
  OptimalCueing c;
  run(c, Mode::Reset, {}, steps(2.0));
  run(c, Mode::Hold, {}, steps(2.0));
  const AircraftInput in = surge(8.0f);  // 0.8 g: A2N(1) = 2.54 m/s^2 after GAINOPT3
  float max_rate = 0.0f, max_desired_rate = 0.0f;
  for (int k = 0; k < steps(30.0); ++k) {
    const PlatformCommand& out = c.step(Mode::Operate, in);
    max_rate = std::max(max_rate, std::abs(c.tilt().limited_rate(1)));
    max_desired_rate = std::max(max_desired_rate, std::abs(c.tilt().rate(1)));
    // THED = BSDTL(2) + BSDR(2), and BSDR(2) = 0 with no pitch rate input.
    ASSERT_LE(std::abs(out.euler_rate_radps.y()), seed::kTiltLimit.rate_limit_radps * 1.00001f);
  }
  std::printf(
      "surge step 8 m/s^2: max |BSDTL(2)| = %.6f rad/s (BDLIM %.4f), max desired |BSDT(2)| = %.4f "
      "rad/s\n",
      static_cast<double>(max_rate), static_cast<double>(seed::kTiltLimit.rate_limit_radps),
      static_cast<double>(max_desired_rate));
  EXPECT_LE(max_rate, seed::kTiltLimit.rate_limit_radps * 1.00001f);
  EXPECT_GT(max_rate, 0.99f * seed::kTiltLimit.rate_limit_radps);  // the limit was active
  // The unlimited desired tilt rate BSDT(2) was faster than the limit.
  EXPECT_GT(max_desired_rate, 2.0f * seed::kTiltLimit.rate_limit_radps);
}

// Eq. (3.5): while the rate limit holds the tilt back, the translation keeps the pilot's
// head (RRS = (0, 0, RRS(3)) in Fr_S, above the centroid) where the desired, unlimited tilt
// would have put it. Head position from L_SI of the tilt (Eq. 2.1), in double; Eq. (3.5) is
// its small-angle form, so the two agree to a few percent of the compensating offset (a sign
// slip would be off by twice the offset).
TEST(OptimalCueing, Eq35KeepsThePilotsHeadWhereTheUnlimitedTiltPutsIt) {
  const double rz = static_cast<double>(seed::kPilotHeadZ_m);
  for (int axis = 0; axis < 2; ++axis) {  // 0: surge step -> pitch tilt, 1: sway -> roll tilt
    OptimalCueing c;
    run(c, Mode::Reset, {}, 2);
    run(c, Mode::Hold, {}, 2);
    AircraftInput in;
    in.accel_mps2(axis) = 6.0f;
    double worst = 0.0, max_offset = 0.0;
    for (int k = 0; k < steps(20.0); ++k) {
      const PlatformCommand& out = c.step(Mode::Operate, in);
      const TiltState& t = c.tilt();
      // Pitch tilt theta moves a point (0,0,z) to x = z sin(theta); roll phi to y = -z sin(phi).
      const int tilt_axis = axis == 0 ? 1 : 0;
      const double sign = axis == 0 ? 1.0 : -1.0;
      const double head_limited =
          static_cast<double>(out.position_m(axis)) +
          sign * rz * std::sin(static_cast<double>(t.limited_angle(tilt_axis)));
      const double head_desired = static_cast<double>(c.integrator().displacement(axis)) +
                                  sign * rz * std::sin(static_cast<double>(t.angle(tilt_axis)));
      worst = std::max(worst, std::abs(head_limited - head_desired));
      max_offset =
          std::max(max_offset, std::abs(static_cast<double>(out.position_m(axis)) -
                                        static_cast<double>(c.integrator().displacement(axis))));
    }
    std::printf("Eq. 3.5 axis %d: max tilt-compensating offset %.4f m, head mismatch %.2g m\n",
                axis, max_offset, worst);
    EXPECT_GT(max_offset, 0.02);  // the rate limit was active and compensated
    // Eq. (3.5) is the small-angle form (angle for sin): that is all that remains.
    EXPECT_LT(worst, 0.05 * max_offset);
  }
}

// A sustained surge step: the platform moves forward and washes back toward neutral, while
// the tilt holds the sustained cue. The steady tilt is the coded tilt filter's DC gain
// b1/a0 = P2N1/P1D0 times the scaled input A2N(1) of GAINOPT3.
TEST(OptimalCueing, SustainedSurgeStepWashesOutWhileTiltHoldsTheCue) {
  OptimalCueing c;
  run(c, Mode::Reset, {}, steps(2.0));
  run(c, Mode::Hold, {}, steps(2.0));
  const float ax = 2.0f;
  const AircraftInput in = surge(ax);
  float x_peak = 0.0f;
  for (int k = 0; k < steps(60.0); ++k) {
    const PlatformCommand& out = c.step(Mode::Operate, in);
    x_peak = std::max(x_peak, std::abs(out.position_m.x()));
  }
  const PlatformCommand& out = c.command();
  const CubicGain& g = optimal::kInputScaling.surge;
  const double a2n = static_cast<double>(g.on_magnitude(ax));
  const double tilt_dc = a2n * static_cast<double>(optimal::kSurgeToPitchTiltFilter.num[5]) /
                         static_cast<double>(optimal::kPitchSurgeDen[5]);
  const double tilt_end = static_cast<double>(out.euler_rad.y());
  std::printf(
      "surge step 2 m/s^2 (A2N = %.4f), 60 s: peak |x| = %.4f m, x(60 s) = %.4f m, "
      "theta(60 s) = %.5f rad (filter DC %.5f, a/g = %.5f, A2N/g = %.5f)\n",
      a2n, static_cast<double>(x_peak), static_cast<double>(out.position_m.x()), tilt_end, tilt_dc,
      static_cast<double>(ax) / kG, a2n / kG);
  EXPECT_GT(x_peak, 0.05f);                                          // the platform did move
  EXPECT_LT(std::abs(out.position_m.x()), 0.1f * x_peak);            // ... and washed back
  EXPECT_NEAR(tilt_end, tilt_dc, 0.01 * tilt_dc);                    // tilt holds the sustained cue
  EXPECT_GT(tilt_end, 0.0);                                          // nose up for forward accel
  EXPECT_NEAR(c.tilt().limited_angle(1), c.tilt().angle(1), 1e-4f);  // limiter caught up
}

// Listing behaviour (documented): OFIL3 runs in HOLD but INTEG3 only in OPERATE. A surge
// input held through HOLD charges the filters; when OPERATE starts, the remaining transient
// is integrated from rest, so the platform ends with a residual velocity (a slow drift),
// while the same step applied at the start of OPERATE washes out. By linearity the residual
// velocity is minus the velocity the step would have produced after the HOLD time.
TEST(OptimalCueing, InputHeldThroughHoldLeavesASlowDrift) {
  const AircraftInput in = surge(1.0f);
  const double hold_s = 3.0;
  OptimalCueing held, fresh;
  run(held, Mode::Reset, {}, steps(2.0));
  run(held, Mode::Hold, in, steps(hold_s));
  run(fresh, Mode::Reset, {}, steps(2.0));
  run(fresh, Mode::Hold, {}, steps(2.0));
  float v_fresh_at_hold = 0.0f;
  for (int k = 0; k < steps(200.0); ++k) {
    (void)held.step(Mode::Operate, in);
    (void)fresh.step(Mode::Operate, in);
    if (k + 1 == steps(hold_s))
      v_fresh_at_hold = fresh.command().velocity_mps.x();
  }
  const float v_held = held.command().velocity_mps.x();
  const float v_fresh = fresh.command().velocity_mps.x();
  std::printf(
      "held through 3 s HOLD: XD(200 s) = %.5f m/s, x(200 s) = %.3f m; fresh step: "
      "XD(200 s) = %.2g m/s; -XD_fresh(3 s) = %.5f m/s\n",
      static_cast<double>(v_held), static_cast<double>(held.command().position_m.x()),
      static_cast<double>(v_fresh), static_cast<double>(-v_fresh_at_hold));
  EXPECT_LT(std::abs(v_fresh), 1e-3f);
  EXPECT_GT(std::abs(v_held), 100.0f * std::abs(v_fresh));
  EXPECT_NEAR(v_held, -v_fresh_at_hold, 0.05f * std::abs(v_fresh_at_hold));
}

// RESET re-initialises: after a maneuver, RESET drives to neutral and a zero-input
// HOLD/OPERATE then stays exactly at neutral (filters, integrators, tilt all zeroed).
TEST(OptimalCueing, ResetReinitialisesAfterAManeuver) {
  OptimalCueing c;
  test::SyntheticManeuver m(kDt);
  run(c, Mode::Reset, {}, 1);
  run(c, Mode::Hold, {}, 10);
  for (int k = 0; k < steps(30.0); ++k)
    (void)c.step(Mode::Operate, m.next());
  ASSERT_FALSE(all_zero(c.command()));
  run(c, Mode::Reset, {}, steps(40.0));
  EXPECT_LT(c.command().position_m.norm(), 1e-3f);
  EXPECT_LT(c.command().euler_rad.norm(), 1e-3f);
  EXPECT_EQ(c.runway_time_s(), 0.0f);
  // From here the integrators start at the RESET states: with zero input the platform only
  // continues the (tiny) RESET motion: nothing is injected by stale filter states.
  const PlatformCommand before = c.command();
  run(c, Mode::Hold, {}, 5);
  EXPECT_EQ(c.filter_outputs().accel_mps2, Vec3::Zero());
  EXPECT_EQ(c.filter_outputs().tilt_rate_radps, Vec2::Zero());
  EXPECT_EQ(c.command().position_m, before.position_m);
}

// RESETC2's FLAG2 branch: the drive to neutral starts from the braked pose.
TEST(OptimalCueing, ResetFromPoseStartsTheDriveFromThatPose) {
  OptimalCueing c;
  PlatformPose pose;
  pose.position_m = Vec3(0.3f, -0.2f, 0.1f);
  pose.euler_rad = Vec3(0.05f, -0.1f, 0.02f);
  c.reset_from_pose(pose);
  const PlatformCommand& out = c.step(Mode::Reset, {});
  // One RESETC2 step from rest at the pose: XD = clamp(-X*H), X = X + XD*H.
  const float h = kDt;
  const float xdd = std::max(-seed::kResetDrive.translational_accel_limit_mps2, -0.3f);
  EXPECT_EQ(out.position_m.x(), 0.3f + (xdd * h) * h);
  EXPECT_LT(out.position_m.y(), 0.0f);
  EXPECT_NEAR(out.euler_rad.y(), -0.1f, 1e-4f);
  // One-shot: the next RESET step continues from the driven state.
  const float x1 = out.position_m.x();
  (void)c.step(Mode::Reset, {});
  EXPECT_LT(c.command().position_m.x(), x1);
}

// Runway-roughness time: zeroed in RESET, used by INTEG3, advanced by DT after each OPERATE
// step (the first OPERATE step uses T = 0).
TEST(OptimalCueing, RunwayTimeAdvancesAfterEachOperateStep) {
  OptimalCueing c;
  AircraftInput in;
  in.on_ground = true;
  run(c, Mode::Reset, in, 3);
  EXPECT_EQ(c.runway_time_s(), 0.0f);
  run(c, Mode::Hold, in, 3);
  EXPECT_EQ(c.runway_time_s(), 0.0f);
  (void)c.step(Mode::Operate, in);
  EXPECT_EQ(c.integrator().displacement.z(), c.command().position_m.z());  // sin(0) = 0
  EXPECT_EQ(c.runway_time_s(), kDt);
  (void)c.step(Mode::Operate, in);
  EXPECT_NE(c.command().position_m.z(), c.integrator().displacement.z());
}

// Determinism: two instances fed the same realistic input give bit-identical output.
TEST(OptimalCueing, TwoInstancesAreBitIdentical) {
  OptimalCueing a, b;
  test::SyntheticManeuver ma(kDt), mb(kDt);
  run(a, Mode::Reset, {}, 10);
  run(b, Mode::Reset, {}, 10);
  run(a, Mode::Hold, {}, 100);
  run(b, Mode::Hold, {}, 100);
  for (int k = 0; k < 20000; ++k) {
    const PlatformCommand& oa = a.step(Mode::Operate, ma.next());
    const PlatformCommand& ob = b.step(Mode::Operate, mb.next());
    ASSERT_EQ(std::memcmp(&oa, &ob, sizeof(PlatformCommand)), 0) << "step " << k;
    ASSERT_TRUE(std::isfinite(oa.position_m.x()));
  }
}

// At another DT the per-step constants are converted (tilt feedback, EA); at 0.016 s they
// are exactly the listing's.
TEST(OptimalCueing, PerStepConstantsConvertedForTheTimeStep) {
  const OptimalCueing seed_rate;
  EXPECT_EQ(seed_rate.tilt_feedback_per_step(), 0.005f);
  EXPECT_EQ(seed_rate.fairing_factor(), 0.939413f);
  const OptimalCueing fast(CueingConfig{0.002f, seed::kPilotHeadZ_m});
  EXPECT_EQ(fast.tilt_feedback_per_step(), tilt_feedback_at(0.005f, 0.002f));
  EXPECT_EQ(fast.fairing_factor(), fairing_factor_at(0.939413f, 0.002f));
  EXPECT_LT(fast.tilt_feedback_per_step(), 0.005f);
}

// Behaviour in seconds is kept across time steps: the surge step and a pitch doublet at
// 62.5 Hz and at 500 Hz differ by less than 5 % of the peak platform excursion.
double max_excursion_difference(const AircraftInput& a, const AircraftInput& b, double switch_s,
                                double total_s, int axis, bool angle, double* peak) {
  OptimalCueing slow(CueingConfig{0.016f, seed::kPilotHeadZ_m});
  OptimalCueing fast(CueingConfig{0.002f, seed::kPilotHeadZ_m});
  run(slow, Mode::Reset, {}, 1);
  run(fast, Mode::Reset, {}, 1);
  run(slow, Mode::Hold, {}, 1);
  run(fast, Mode::Hold, {}, 1);
  double diff = 0.0;
  *peak = 0.0;
  const int n = steps(total_s);
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * 0.016;
    const AircraftInput& in = t < switch_s ? a : b;
    (void)slow.step(Mode::Operate, in);
    for (int j = 0; j < 8; ++j)
      (void)fast.step(Mode::Operate, in);
    const auto val = [&](const OptimalCueing& c) {
      return static_cast<double>(angle ? c.command().euler_rad(axis)
                                       : c.command().position_m(axis));
    };
    diff = std::max(diff, std::abs(val(slow) - val(fast)));
    *peak = std::max(*peak, std::abs(val(slow)));
  }
  return diff;
}

TEST(OptimalCueing, SurgeStepAndPitchDoubletAgreeAt62p5And500Hz) {
  double peak_x = 0.0, peak_theta = 0.0;
  const double dx =
      max_excursion_difference(surge(3.0f), surge(3.0f), 1.0, 30.0, 0, false, &peak_x);
  AircraftInput up, down;
  up.omega_radps.y() = 0.1f;
  down.omega_radps.y() = -0.1f;
  // Doublet: +0.1 rad/s for 1 s, -0.1 for 1 s, then zero (third phase via a second call).
  OptimalCueing slow(CueingConfig{0.016f, seed::kPilotHeadZ_m});
  OptimalCueing fast(CueingConfig{0.002f, seed::kPilotHeadZ_m});
  double dtheta = 0.0;
  for (int k = 0; k < steps(20.0); ++k) {
    const double t = static_cast<double>(k) * 0.016;
    const AircraftInput in = t < 1.0 ? up : (t < 2.0 ? down : AircraftInput{});
    (void)slow.step(Mode::Operate, in);
    for (int j = 0; j < 8; ++j)
      (void)fast.step(Mode::Operate, in);
    dtheta = std::max(dtheta, static_cast<double>(std::abs(slow.command().euler_rad.y() -
                                                           fast.command().euler_rad.y())));
    peak_theta = std::max(peak_theta, static_cast<double>(std::abs(slow.command().euler_rad.y())));
  }
  std::printf(
      "62.5 vs 500 Hz: surge step max |dx| = %.3g m of peak %.4f m (%.2f %%); pitch "
      "doublet max |dtheta| = %.3g rad of peak %.4f rad (%.2f %%)\n",
      dx, peak_x, 100.0 * dx / peak_x, dtheta, peak_theta, 100.0 * dtheta / peak_theta);
  EXPECT_LT(dx, 0.05 * peak_x);
  EXPECT_LT(dtheta, 0.05 * peak_theta);
}

}  // namespace
}  // namespace mcc::algo

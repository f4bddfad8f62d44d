// RESETC2 (listing 8.14) and WTRIM3 (listing 8.21).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mcc/algo/common/reset_drive.hpp"
#include "mcc/algo/common/seed_common_params.hpp"
#include "mcc/algo/common/tilt_trim.hpp"

namespace mcc::algo {
namespace {

constexpr float kH = 0.016f;

// RESETC2 from 0.5 m in x, y, z and 0.2 rad in phi, theta, psi: every step respects the
// acceleration and velocity limits, the drive never overshoots (overdamped) and reaches
// neutral.
TEST(ResetDrive, RespectsLimitsAndReachesNeutral) {
  const ResetDriveParams& p = seed::kResetDrive;
  EXPECT_EQ(p.translational_accel_limit_mps2, 0.294f);    // T_ACCLIM
  EXPECT_EQ(p.translational_velocity_limit_mps, 0.610f);  // T_VELLIM
  EXPECT_EQ(p.angular_accel_limit_radps2, 0.03491f);      // A_ACCLIM
  EXPECT_EQ(p.angular_velocity_limit_radps, 0.2617f);     // A_VELLIM
  EXPECT_EQ(p.two_zeta_omega_radps, 3.0f);                // TWOZOMGN
  PlatformCommand c;
  c.position_m = Vec3(0.5f, 0.5f, 0.5f);
  c.euler_rad = Vec3(0.2f, 0.2f, 0.2f);
  double t_trans = -1.0, t_ang = -1.0;
  const float eps = 1e-6f;
  for (int k = 1; k <= static_cast<int>(60.0 / static_cast<double>(kH)); ++k) {
    const Vec3 rate_before = c.euler_rate_radps;
    reset_drive_step(p, c, kH);
    const double t = static_cast<double>(k) * static_cast<double>(kH);
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::abs(c.accel_mps2(i)), p.translational_accel_limit_mps2 + eps);
      ASSERT_LE(std::abs(c.velocity_mps(i)), p.translational_velocity_limit_mps + eps);
      ASSERT_LE(std::abs(c.euler_rate_radps(i)), p.angular_velocity_limit_radps + eps);
      ASSERT_LE(std::abs(c.euler_rate_radps(i) - rate_before(i)) / kH,
                p.angular_accel_limit_radps2 * 1.0001f);
      ASSERT_GE(c.position_m(i), 0.0f);  // no overshoot
      ASSERT_GE(c.euler_rad(i), 0.0f);
    }
    if (t_trans < 0 && c.position_m.cwiseAbs().maxCoeff() < 0.005f)
      t_trans = t;
    if (t_ang < 0 && c.euler_rad.cwiseAbs().maxCoeff() < 0.002f)
      t_ang = t;
  }
  std::printf(
      "RESETC2 from 0.5 m / 0.2 rad: within 1 %% (5 mm / 2 mrad) after %.2f s (x) and "
      "%.2f s (angles); after 60 s |x| = %.2g m, |phi| = %.2g rad\n",
      t_trans, t_ang, static_cast<double>(c.position_m.x()), static_cast<double>(c.euler_rad.x()));
  EXPECT_GT(t_trans, 0.0);
  EXPECT_GT(t_ang, 0.0);
  EXPECT_LT(t_trans, 20.0);
  EXPECT_LT(t_ang, 20.0);
  EXPECT_LT(c.position_m.norm(), 1e-4f);
  EXPECT_LT(c.euler_rad.norm(), 1e-4f);
}

// WTRIM3 in HOLD with a steady body acceleration: the washout filter b1 s/(s+a0) integrated
// gives the tilt b1/a0 * a (pitch from a_x with T2N1/T2D0, roll from a_y with T1N1/T1D0).
TEST(TiltTrim, ConvergesToTheSteadyTiltItImplies) {
  const TiltTrimParams& p = seed::kTiltTrim;
  TiltTrim trim;
  TiltState tilt;
  PlatformCommand cmd;
  const Vec3 acc(1.5f, -0.8f, 0.0f);
  for (int k = 0; k < static_cast<int>(40.0 / static_cast<double>(kH)); ++k) {
    trim.step(p, acc, tilt, cmd, kH);
  }
  const double theta =
      static_cast<double>(p.pitch_gain) / static_cast<double>(p.pitch_pole_radps) * 1.5;
  const double phi =
      static_cast<double>(p.roll_gain) / static_cast<double>(p.roll_pole_radps) * -0.8;
  std::printf("WTRIM3 after 40 s: theta %.5f (b1/a0*ax = %.5f), phi %.5f (%.5f) rad\n",
              static_cast<double>(cmd.euler_rad.y()), theta, static_cast<double>(cmd.euler_rad.x()),
              phi);
  EXPECT_NEAR(static_cast<double>(cmd.euler_rad.y()), theta, 1e-3 * std::abs(theta));
  EXPECT_NEAR(static_cast<double>(cmd.euler_rad.x()), phi, 1e-3 * std::abs(phi));
  EXPECT_GT(cmd.euler_rad.y(), 0.0f);  // forward acceleration: nose up
  EXPECT_GT(cmd.euler_rad.x(), 0.0f);  // leftward acceleration: right wing down (T1N1 < 0)
  EXPECT_NEAR(cmd.euler_rate_radps.y(), 0.0f, 1e-6f);
  EXPECT_EQ(tilt.limited_angle_old, tilt.angle_old);  // BETASTLO = BETASTO
  trim.reset();
  TiltState fresh;
  PlatformCommand c2;
  trim.step(p, Vec3::Zero(), fresh, c2, kH);
  EXPECT_EQ(c2.euler_rad.y(), 0.0f);
}

}  // namespace
}  // namespace mcc::algo

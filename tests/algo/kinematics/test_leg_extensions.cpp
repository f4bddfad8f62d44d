// JACKDRVR leg kinematics (listing 8.6, Eq. 2.6-2.7) against the geometry of Section 2.5.
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics_test_support.hpp"
#include "mcc/algo/kinematics/leg_extensions.hpp"

namespace mcc::algo {
namespace {

using test::langley_geometry;

TEST(LegExtensions, ZeroPoseOnLangleyVmsWithinRoundingOfLeneut) {
  // LENEUT = 3.2649 is rounded: the bearings are 3.2650176 m apart, so the zero pose gives
  // +1.18e-4 m on every leg, inside the 2e-4 m the rounding allows.
  const LegVector li = leg_extensions(langley_geometry(), PlatformPose{});
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(li(j), 0.0f, 2e-4f) << "leg " << j + 1;
    EXPECT_GT(li(j), 1.0e-4f) << "leg " << j + 1 << ": the rounding of LENEUT is not visible";
  }
}

TEST(LegExtensions, ZeroPoseWithExactNeutralLengthIsZero) {
  PlatformGeometry g = langley_geometry();
  g.neutral_length_m = 3.2650176f;  // the bearing distance of the listing's geometry
  const LegVector li = leg_extensions(g, PlatformPose{});
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(li(j), 0.0f, 1e-6f) << "leg " << j + 1;
}

TEST(LegExtensions, MatchesDoublePrecisionEq26WithElementaryRotations) {
  const PlatformGeometry g = langley_geometry();
  test::WorkspaceSampler sampler(20240601u);
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const PlatformPose p = sampler.next(g);
    const LegVector li = leg_extensions(g, p);
    const test::Legs6d ref = test::reference_legs(g, p);
    for (int j = 0; j < 6; ++j) {
      worst =
          std::max(worst, std::abs(static_cast<double>(li(j)) - ref[static_cast<std::size_t>(j)]));
    }
  }
  EXPECT_LT(worst, 4e-6) << "float JACKDRVR vs double Eq. 2.6";
}

TEST(LegExtensions, TransposedRotationWouldBeCaught) {
  // The reference is sensitive to the convention: with L_SI^T in place of L_SI the legs
  // differ by centimetres at 0.2 rad, far beyond the tolerance above.
  const PlatformGeometry g = langley_geometry();
  PlatformPose p;
  p.euler_rad = Vec3(0.2f, 0.15f, 0.1f);
  const test::Legs6d ref = test::reference_legs(g, p);
  const test::Mat3d lt = test::body_to_inertial_d(0.2, 0.15, 0.1).transpose();
  double max_diff = 0.0;
  for (int j = 0; j < 6; ++j) {
    const test::Vec3d a = g.upper_bearings_s_m.col(j).cast<double>();
    const test::Vec3d b = g.lower_bearings_i_m.col(j).cast<double>();
    const double wrong = (lt * a - b).norm() - static_cast<double>(g.neutral_length_m);
    max_diff = std::max(max_diff, std::abs(wrong - ref[static_cast<std::size_t>(j)]));
  }
  EXPECT_GT(max_diff, 1e-2);
}

TEST(LegExtensions, PhysicalSignsOfTheFrames) {
  // Fr_I z points down and the lower bearings are below the platform (z = +2.58 m).
  const PlatformGeometry g = langley_geometry();
  const LegVector li0 = leg_extensions(g, PlatformPose{});
  PlatformPose down;
  down.position_m = Vec3(0.0f, 0.0f, 0.1f);  // platform 0.1 m lower: every leg shorter
  const LegVector lz = leg_extensions(g, down) - li0;
  for (int j = 0; j < 6; ++j)
    EXPECT_LT(lz(j), -0.05f) << "leg " << j + 1;

  // Positive roll (right wing down): the +y side goes down, so legs 5 and 6 (upper bearings
  // at y = +1.79, +1.87 m) shorten and legs 3 and 4 (y < 0) lengthen.
  PlatformPose roll;
  roll.euler_rad = Vec3(0.05f, 0.0f, 0.0f);
  const LegVector lr = leg_extensions(g, roll) - li0;
  EXPECT_LT(lr(4), -0.03f);
  EXPECT_LT(lr(5), -0.03f);
  EXPECT_GT(lr(2), 0.03f);
  EXPECT_GT(lr(3), 0.03f);

  // Positive pitch (nose up): the front (x = +2.11 m, legs 1 and 2) rises, its legs lengthen.
  PlatformPose pitch;
  pitch.euler_rad = Vec3(0.0f, 0.05f, 0.0f);
  const LegVector lp = leg_extensions(g, pitch) - li0;
  EXPECT_GT(lp(0), 0.05f);
  EXPECT_GT(lp(1), 0.05f);
}

TEST(LegExtensions, PoseOfCommandTakesPositionAndAttitude) {
  PlatformCommand c;
  c.position_m = Vec3(0.1f, -0.2f, 0.3f);
  c.euler_rad = Vec3(0.01f, 0.02f, 0.03f);
  c.velocity_mps = Vec3(9.0f, 9.0f, 9.0f);
  const PlatformPose p = pose_of(c);
  EXPECT_EQ(p.position_m, c.position_m);
  EXPECT_EQ(p.euler_rad, c.euler_rad);
}

}  // namespace
}  // namespace mcc::algo

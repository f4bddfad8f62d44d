// INVPLF (listing 8.5): Newton-Raphson from leg extensions back to the pose.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "kinematics_test_support.hpp"
#include "mcc/algo/kinematics/invplf.hpp"
#include "mcc/algo/kinematics/leg_extensions.hpp"

namespace mcc::algo {
namespace {

using test::langley_geometry;

constexpr float kDegToRad = 1.0f / 57.296f;  // the listing's 57.296

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// F_j = |L A_j + R - B_j|^2 - (RLI_j + LENEUT)^2 in double, written from Eq. (2.6) only.
double residual_d(const PlatformGeometry& g, const double q[6], const LegVector& rli, int j) {
  // q = (X, Y, Z, PSI, THETA, PHI), the listing's unknown order.
  const test::Mat3d l = test::body_to_inertial_d(q[5], q[4], q[3]);
  const test::Vec3d a = g.upper_bearings_s_m.col(j).cast<double>();
  const test::Vec3d b = g.lower_bearings_i_m.col(j).cast<double>();
  const test::Vec3d leg = l * a + test::Vec3d(q[0], q[1], q[2]) - b;
  const double raml = static_cast<double>(rli(j)) + static_cast<double>(g.neutral_length_m);
  return leg.squaredNorm() - raml * raml;
}

void expect_jacobian_matches_finite_differences(const PlatformGeometry& g, unsigned seed) {
  test::WorkspaceSampler sampler(seed);
  for (int n = 0; n < 200; ++n) {
    const PlatformPose p = sampler.next(langley_geometry());
    const LegVector rli = leg_extensions(g, p) + LegVector::Constant(0.01f);
    const InvplfSystem sys = invplf_system(g, p, rli);
    const double q0[6] = {p.position_m.x(), p.position_m.y(), p.position_m.z(),
                          p.euler_rad.z(),  p.euler_rad.y(),  p.euler_rad.x()};
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(sys.residual_m2(j), residual_d(g, q0, rli, j), 2e-5) << "F, leg " << j + 1;
      for (int k = 0; k < 6; ++k) {
        constexpr double h = 1e-6;
        double qp[6], qm[6];
        for (int i = 0; i < 6; ++i)
          qp[i] = qm[i] = q0[i];
        qp[k] += h;
        qm[k] -= h;
        const double fd = (residual_d(g, qp, rli, j) - residual_d(g, qm, rli, j)) / (2.0 * h);
        EXPECT_NEAR(sys.jacobian(j, k), fd, 2e-5 * (1.0 + std::abs(fd)))
            << "dF" << j + 1 << "/dq" << k + 1;
      }
    }
  }
}

TEST(Invplf, AnalyticJacobianMatchesFiniteDifferencesOnLangleyVms) {
  expect_jacobian_matches_finite_differences(langley_geometry(), 7u);
}

TEST(Invplf, AnalyticJacobianMatchesFiniteDifferencesWithRaisedUpperBearings) {
  // Langley's upper bearings all have z = 0, which hides the ZM terms (and the printed sign
  // of A(3,2) inside PFP's YM terms is only visible through phi): give them z != 0.
  PlatformGeometry g = langley_geometry();
  for (int j = 0; j < 6; ++j)
    g.upper_bearings_s_m(2, j) = 0.1f * static_cast<float>(j - 2);
  expect_jacobian_matches_finite_differences(g, 8u);
}

TEST(Invplf, RoundTripWithTightenedTolerancesOver1000WorkspacePoses) {
  const PlatformGeometry g = langley_geometry();
  InvplfParams tight;
  tight.position_tolerance_m = 1e-5f;
  tight.angle_tolerance_rad = 1e-5f;
  Invplf inv(g, tight);
  test::WorkspaceSampler sampler(12345u);
  double worst_pos = 0.0, worst_ang = 0.0;
  int max_it = 0;
  for (int n = 0; n < 1000; ++n) {
    const PlatformPose p = sampler.next(g);
    inv.reset();  // cold start from neutral every time
    const InvplfResult r = inv.solve(leg_extensions(g, p));
    ASSERT_TRUE(r.ok()) << "pose " << n;
    max_it = std::max(max_it, r.iterations);
    worst_pos =
        std::max(worst_pos,
                 static_cast<double>((inv.pose().position_m - p.position_m).cwiseAbs().maxCoeff()));
    worst_ang = std::max(
        worst_ang, static_cast<double>((inv.pose().euler_rad - p.euler_rad).cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst_pos, 1e-4);
  EXPECT_LT(worst_ang, 1e-4);
  EXPECT_LE(max_it, 10);
  RecordProperty("worst_position_error_m", sci(worst_pos));
  RecordProperty("worst_angle_error_rad", sci(worst_ang));
  RecordProperty("max_iterations", max_it);
}

TEST(Invplf, ColdStartWithSeedTolerancesIsWithinThem) {
  const PlatformGeometry g = langley_geometry();
  Invplf inv(g);  // ZLIM1 = 0.01 m, ZLIM2 = 0.1 deg, 50 iterations
  EXPECT_FLOAT_EQ(inv.params().position_tolerance_m, 0.01f);
  EXPECT_FLOAT_EQ(inv.params().angle_tolerance_rad, 0.1f * kDegToRad);
  EXPECT_EQ(inv.params().max_iterations, 50);
  test::WorkspaceSampler sampler(999u);
  for (int n = 0; n < 1000; ++n) {
    const PlatformPose p = sampler.next(g);
    inv.reset();
    ASSERT_TRUE(inv.solve(leg_extensions(g, p)).ok());
    EXPECT_LT((inv.pose().position_m - p.position_m).cwiseAbs().maxCoeff(), 0.01f);
    EXPECT_LT((inv.pose().euler_rad - p.euler_rad).cwiseAbs().maxCoeff(), 0.1f * kDegToRad);
  }
}

TEST(Invplf, WarmStartFollowsASmoothTrajectoryInOneOrTwoIterations) {
  const PlatformGeometry g = langley_geometry();
  Invplf inv(g);
  int total = 0, max_it = 0;
  constexpr int kSteps = 2000;
  for (int k = 0; k < kSteps; ++k) {
    const float t = 0.016f * static_cast<float>(k);
    PlatformPose p;
    p.position_m =
        Vec3(0.3f * std::sin(0.7f * t), 0.2f * std::sin(1.1f * t), 0.25f * std::sin(1.9f * t));
    p.euler_rad =
        Vec3(0.15f * std::sin(1.3f * t), 0.2f * std::sin(0.9f * t), 0.1f * std::sin(0.5f * t));
    const InvplfResult r = inv.solve(leg_extensions(g, p));
    ASSERT_TRUE(r.ok());
    total += r.iterations;
    max_it = std::max(max_it, r.iterations);
    EXPECT_LT((inv.pose().position_m - p.position_m).cwiseAbs().maxCoeff(), 0.01f);
  }
  EXPECT_LE(max_it, 2);
  RecordProperty("mean_iterations", std::to_string(static_cast<double>(total) / kSteps));
}

TEST(Invplf, SingularJacobianReturnsErrorAndKeepsTheLastGoodPose) {
  // All upper bearings at the centroid: rotations do not change any leg, J has three zero
  // columns (SIMQ's KS = 1 case).
  PlatformGeometry g = langley_geometry();
  g.upper_bearings_s_m.setZero();
  g.neutral_length_m = 2.9f;
  Invplf inv(g);
  PlatformPose start;
  start.position_m = Vec3(0.01f, 0.02f, 0.03f);
  inv.reset(start);
  const InvplfResult r = inv.solve(LegVector::Constant(0.05f));
  EXPECT_EQ(r.status, InvplfStatus::Singular);
  EXPECT_EQ(inv.pose().position_m, start.position_m);
  EXPECT_TRUE(inv.pose().euler_rad.allFinite());
}

TEST(Invplf, NonConvergenceReturnsErrorAndKeepsTheLastGoodPose) {
  const PlatformGeometry g = langley_geometry();
  InvplfParams one;
  one.max_iterations = 1;
  Invplf inv(g, one);
  PlatformPose far;
  far.position_m = Vec3(0.3f, -0.3f, 0.3f);
  far.euler_rad = Vec3(0.3f, -0.3f, 0.3f);
  const InvplfResult r = inv.solve(leg_extensions(g, far));
  EXPECT_EQ(r.status, InvplfStatus::NotConverged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(inv.pose().position_m, Vec3::Zero());
  EXPECT_EQ(inv.pose().euler_rad, Vec3::Zero());
}

TEST(Invplf, NonFiniteInputIsRejected) {
  Invplf inv(langley_geometry());
  LegVector rli = LegVector::Zero();
  rli(3) = std::nanf("");
  EXPECT_EQ(inv.solve(rli).status, InvplfStatus::InvalidInput);
  EXPECT_TRUE(inv.pose().position_m.allFinite());
}

TEST(Invplf, NeverReturnsNaNOnArbitraryLegs) {
  // Unreachable or wild leg sets: the status may be any error, the pose stays finite.
  Invplf inv(langley_geometry());
  std::mt19937 rng(4242u);
  std::uniform_real_distribution<float> wild(-3.0f, 3.0f);
  int errors = 0;
  for (int n = 0; n < 2000; ++n) {
    LegVector rli;
    for (int j = 0; j < 6; ++j)
      rli(j) = wild(rng);
    if (!inv.solve(rli).ok())
      ++errors;
    ASSERT_TRUE(inv.pose().position_m.allFinite());
    ASSERT_TRUE(inv.pose().euler_rad.allFinite());
  }
  EXPECT_GT(errors, 0) << "wild legs should hit the error paths";
}

TEST(Invplf, Solve6MatchesAKnownSystemAndFlagsSingularity) {
  Mat6 a;
  // clang-format off
  a << 4, 1, 0, 0, 0, 2,
       1, 5, 1, 0, 0, 0,
       0, 1, 6, 1, 0, 0,
       0, 0, 1, 7, 1, 0,
       0, 0, 0, 1, 8, 1,
       2, 0, 0, 0, 1, 9;
  // clang-format on
  const Vec6 x(1, -2, 3, -4, 5, -6);
  Vec6 b = a * x;
  Mat6 work = a;
  ASSERT_TRUE(solve6_partial_pivot(work, b, 1e-5f));
  EXPECT_LT((b - x).cwiseAbs().maxCoeff(), 1e-5f);

  Mat6 singular = a;
  singular.row(5) = singular.row(0) + singular.row(1);
  Vec6 c = Vec6::Ones();
  EXPECT_FALSE(solve6_partial_pivot(singular, c, 1e-5f));
}

}  // namespace
}  // namespace mcc::algo

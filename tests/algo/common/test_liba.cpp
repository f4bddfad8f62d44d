// LIBA (listing 8.7): Eq. (2.1) L_SI and Eq. (2.2) T_s.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <Eigen/LU>

#include "mcc/algo/common/liba.hpp"

namespace mcc::algo {
namespace {

using M3 = std::array<std::array<double, 3>, 3>;

M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] +=
            a[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] *
            b[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
  return c;
}
// Elementary right-handed rotations (active), in double.
M3 rx(double a) {
  return {{{1, 0, 0}, {0, std::cos(a), -std::sin(a)}, {0, std::sin(a), std::cos(a)}}};
}
M3 ry(double a) {
  return {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
}
M3 rz(double a) {
  return {{{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}}};
}
// Fr_S -> Fr_I for the Euler sequence psi, theta, phi: Rz(psi) Ry(theta) Rx(phi).
M3 l_si_reference(double phi, double theta, double psi) {
  return mul(rz(psi), mul(ry(theta), rx(phi)));
}

const std::array<std::array<double, 3>, 6> kAngles{{{0.0, 0.0, 0.0},
                                                    {0.3, -0.2, 1.1},
                                                    {-1.2, 0.7, -2.5},
                                                    {2.9, -1.3, 0.4},
                                                    {0.05, 0.01, 3.1},
                                                    {-0.6, 1.4, -0.9}}};

Vec3 f3(const std::array<double, 3>& a) {
  return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}

TEST(Liba, LsiIsOrthonormalAndEqualsElementaryRotations) {
  for (const auto& ang : kAngles) {
    const Mat3 l = body_to_inertial(f3(ang));
    const Mat3 llt = l * l.transpose();
    EXPECT_LT((llt - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-6f);
    EXPECT_NEAR(l.determinant(), 1.0f, 1e-6f);
    const M3 ref =
        l_si_reference(static_cast<double>(f3(ang).x()), static_cast<double>(f3(ang).y()),
                       static_cast<double>(f3(ang).z()));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(static_cast<double>(l(i, j)),
                    ref[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)], 1e-6)
            << i << "," << j;
  }
}

TEST(Liba, LibaAppliesLsiAndTs) {
  AircraftInput in;
  in.accel_mps2 = Vec3(1.5f, -0.7f, 2.2f);
  in.omega_radps = Vec3(0.1f, -0.25f, 0.4f);
  for (const auto& ang : kAngles) {
    in.euler_rad = f3(ang);
    const LibaOutput o = liba(in);
    const Vec3 a = body_to_inertial(in.euler_rad) * in.accel_mps2;
    const Vec3 r = body_rates_to_euler_rates(in.euler_rad) * in.omega_radps;
    EXPECT_LT((o.accel_inertial_mps2 - a).cwiseAbs().maxCoeff(), 2e-6f);
    EXPECT_LT((o.euler_rates_radps - r).cwiseAbs().maxCoeff(), 2e-5f);
  }
}

// Eq. (2.2) against kinematics: for a frame whose Euler angles follow beta(t), the body
// angular velocity from the skew matrix L_SI^T dL_SI/dt (central differences in double),
// mapped by T_s, gives back d(beta)/dt.
TEST(Liba, TsMapsBodyRatesOfARotatingFrameToEulerRates) {
  auto beta = [](double t) {
    return std::array<double, 3>{0.4 * std::sin(0.7 * t), 0.3 * std::cos(0.5 * t) - 0.1, 0.9 * t};
  };
  auto beta_dot = [](double t) {
    return std::array<double, 3>{0.28 * std::cos(0.7 * t), -0.15 * std::sin(0.5 * t), 0.9};
  };
  const double h = 1e-5;
  for (double t : {0.0, 0.8, 2.1, 3.7, 5.2}) {
    const auto b0 = beta(t - h), b1 = beta(t + h), b = beta(t);
    const M3 l0 = l_si_reference(b0[0], b0[1], b0[2]);
    const M3 l1 = l_si_reference(b1[0], b1[1], b1[2]);
    const M3 l = l_si_reference(b[0], b[1], b[2]);
    M3 ldot{}, lt{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        ldot[i][j] = (l1[i][j] - l0[i][j]) / (2.0 * h);
        lt[i][j] = l[j][i];
      }
    const M3 w = mul(lt, ldot);  // [omega]x in body axes
    const Vec3 omega(static_cast<float>(w[2][1]), static_cast<float>(w[0][2]),
                     static_cast<float>(w[1][0]));
    const Vec3 rates = body_rates_to_euler_rates(f3(b)) * omega;
    const auto bd = beta_dot(t);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(static_cast<double>(rates(i)), bd[static_cast<std::size_t>(i)], 1e-5)
          << "t " << t << " axis " << i;
  }
}

// Eq. (2.2) element by element, typed in from the paper (double).
TEST(Liba, TsEqualsEq22) {
  for (const auto& ang : kAngles) {
    const Vec3 e = f3(ang);
    const double phi = static_cast<double>(e.x()), th = static_cast<double>(e.y());
    const M3 ref{{{1.0, std::sin(phi) * std::tan(th), std::cos(phi) * std::tan(th)},
                  {0.0, std::cos(phi), -std::sin(phi)},
                  {0.0, std::sin(phi) / std::cos(th), std::cos(phi) / std::cos(th)}}};
    const Mat3 t = body_rates_to_euler_rates(e);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double r = ref[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        EXPECT_NEAR(static_cast<double>(t(i, j)), r, 1e-6 * std::max(1.0, std::abs(r)));
      }
  }
}

}  // namespace
}  // namespace mcc::algo

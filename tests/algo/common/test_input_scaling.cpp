// Nonlinear input scaling (Section 2.4, Eq. 2.3, GAINOPT3/4): Table 5.2, Figure 2.5 and the
// shared limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "mcc/algo/common/input_scaling.hpp"

namespace mcc::algo {
namespace {

// Table 5.2 as printed: name, S0, S1, XMAX, YMAX, c1, c2, c3.
struct Row {
  const char* name;
  double s0, s1, xmax, ymax;
  const char* c[3];
};
// clang-format off
const Row kTable52[] = {
    {"NP1", 0.26, 0, 1, 0.1, {"0.26", "-0.22", "0.06"}},
    {"NP2", 0.28, 0, 1, 0.1, {"0.28", "-0.26", "0.08"}},
    {"NP3", 0.3, 0, 1, 0.1, {"0.3", "-0.3", "0.1"}},
    {"NP4", 0.32, 0, 1, 0.1, {"0.32", "-0.34", "0.12"}},
    {"NP5", 0.34, 0, 1, 0.1, {"0.34", "-0.38", "0.14"}},
    {"NQ1", 0.3, 0.1, 1, 0.1, {"0.3", "-0.4", "0.2"}},
    {"NQ2", 0.4, 0.1, 1, 0.14, {"0.4", "-0.48", "0.22"}},
    {"NQ3", 0.4, 0.1, 1, 0.18, {"0.4", "-0.36", "0.14"}},
    {"NQ4", 0.5, 0.1, 1, 0.18, {"0.5", "-0.56", "0.24"}},
    {"NQ5", 0.5, 0.1, 1, 0.21, {"0.5", "-0.47", "0.18"}},
    {"NX1", 0.5, 0.1, 10, 2, {"0.5", "-0.05", "0.002"}},
    {"NX2", 0.5, 0.1, 10, 2.5, {"0.5", "-0.035", "0.001"}},
    {"NX3", 0.6, 0.1, 10, 2.5, {"0.6", "-0.055", "0.002"}},
    {"NX4", 0.7, 0.1, 10, 2.5, {"0.7", "-0.075", "0.003"}},
    {"NX5", 0.7, 0.1, 10, 3, {"0.7", "-0.06", "0.002"}},
    {"NY1", 0.3, 0, 10, 1.2, {"0.3", "-0.024", "0.0006"}},
    {"NY2", 0.4, 0, 10, 1.2, {"0.4", "-0.044", "0.0016"}},
    {"NY3", 0.4, 0, 10, 1.5, {"0.4", "-0.035", "0.001"}},
    {"NY4", 0.5, 0, 10, 1.5, {"0.5", "-0.055", "0.002"}},
    {"NY5", 0.5, 0, 10, 1.8, {"0.5", "-0.046", "0.0014"}},
    {"NZ1", 0.6, 0.1, 10, 1.6, {"0.6", "-0.082", "0.0038"}},
    {"NZ2", 0.6, 0.1, 10, 2, {"0.6", "-0.07", "0.003"}},
    {"NZ3", 0.7, 0.1, 10, 2, {"0.7", "-0.09", "0.004"}},
    {"NZ4", 0.7, 0.1, 10, 2.4, {"0.7", "-0.078", "0.0032"}},
    {"NZ5", 0.8, 0.1, 10, 2.4, {"0.8", "-0.098", "0.0042"}},
    {"NL1", 1.6, 0, 20, 20, {"1.6", "-0.010", "-0.0010"}},
    {"NL2", 1.8, 0, 20, 20, {"1.8", "-0.030", "-0.0005"}},
    {"NL3", 2, 0, 20, 20, {"2", "-0.050", "0.0000"}},
    {"NL4", 2.2, 0, 20, 20, {"2.2", "-0.070", "0.0005"}},
    {"NL5", 2.4, 0, 20, 20, {"2.4", "-0.090", "0.0010"}},
};
// clang-format on

// Half a unit of the last printed digit.
double half_last_digit(const char* printed) {
  const char* dot = std::strchr(printed, '.');
  const int decimals = dot ? static_cast<int>(std::strlen(dot + 1)) : 0;
  return 0.5 * std::pow(10.0, -decimals);
}

TEST(InputScaling, Eq23ReproducesEveryRowOfTable52) {
  int rows = 0;
  for (const Row& r : kTable52) {
    const CubicGainDesign d = design_cubic_gain(r.s0, r.s1, r.xmax, r.ymax);
    const double c[3] = {d.c1, d.c2, d.c3};
    for (int i = 0; i < 3; ++i) {
      const double printed = std::strtod(r.c[i], nullptr);
      EXPECT_LE(std::abs(c[i] - printed), half_last_digit(r.c[i]) + 1e-12)
          << r.name << " c" << (i + 1) << " = " << c[i] << ", printed " << r.c[i];
    }
    ++rows;
  }
  EXPECT_EQ(rows, 30);
}

// Figure 2.5: xmax 10, ymax 6, s0 1, s1 0.1 meets its four conditions.
TEST(InputScaling, Figure25ExampleHitsItsFourConditions) {
  const CubicGainDesign d = design_cubic_gain(1.0, 0.1, 10.0, 6.0);
  auto y = [&](double x) { return d.c1 * x + d.c2 * x * x + d.c3 * x * x * x; };
  auto dy = [&](double x) { return d.c1 + 2.0 * d.c2 * x + 3.0 * d.c3 * x * x; };
  EXPECT_EQ(y(0.0), 0.0);             // (1)
  EXPECT_NEAR(y(10.0), 6.0, 1e-12);   // (2)
  EXPECT_NEAR(dy(0.0), 1.0, 1e-12);   // (3)
  EXPECT_NEAR(dy(10.0), 0.1, 1e-12);  // (4)
  // The float CubicGain agrees with the design.
  const CubicGain g{static_cast<float>(d.c1), static_cast<float>(d.c2), static_cast<float>(d.c3)};
  EXPECT_NEAR(g.on_magnitude(10.0f), 6.0f, 1e-5f);
}

InputScalingGains identity_gains() {
  InputScalingGains g;
  g.surge = g.sway = g.heave_in_air = g.heave_on_ground = g.roll = g.pitch = g.yaw = {1, 0, 0};
  g.accel_limit_in_air_mps2 = 10.0f;
  g.accel_limit_on_ground_mps2 = 20.0f;
  g.rate_limit_radps = 1.0f;
  return g;
}

// GAINOPT: if the largest magnitude exceeds the limit, all three are scaled by the same
// ratio, so the direction of the vector is kept and the largest component equals the limit.
TEST(InputScaling, SharedLimitKeepsDirection) {
  const InputScalingGains g = identity_gains();
  const Vec3 a(30.0f, -15.0f, 6.0f), w(-0.5f, 2.0f, 1.0f);
  const ScaledInputs s = scale_inputs(g, g.heave_in_air, 10.0f, a, w);
  EXPECT_NEAR(s.accel_mps2.normalized().dot(a.normalized()), 1.0f, 1e-6f);
  EXPECT_NEAR(s.accel_mps2.cwiseAbs().maxCoeff(), 10.0f, 1e-5f);
  EXPECT_LT(s.accel_mps2.x(), 10.0f + 1e-5f);
  EXPECT_LT(s.accel_mps2.y(), 0.0f);
  EXPECT_NEAR(s.rates_radps.normalized().dot(w.normalized()), 1.0f, 1e-6f);
  EXPECT_NEAR(s.rates_radps.cwiseAbs().maxCoeff(), 1.0f, 1e-6f);
  // Below the limits nothing is scaled.
  const Vec3 small(3.0f, -2.0f, 1.0f);
  const ScaledInputs u = scale_inputs(g, g.heave_in_air, 10.0f, small, 0.1f * w);
  EXPECT_EQ(u.accel_mps2, small);
  EXPECT_EQ(u.rates_radps, 0.1f * w);
}

// The cubic is applied to the magnitude and takes the sign of the input (SIGN(1., X)).
TEST(InputScaling, CubicIsOddInTheInput) {
  InputScalingGains g = identity_gains();
  g.surge = {0.6f, -0.055f, 0.002f};
  const ScaledInputs p = scale_inputs(g, g.heave_in_air, 10.0f, Vec3(4.0f, 0, 0), Vec3::Zero());
  const ScaledInputs n = scale_inputs(g, g.heave_in_air, 10.0f, Vec3(-4.0f, 0, 0), Vec3::Zero());
  EXPECT_EQ(p.accel_mps2.x(), -n.accel_mps2.x());
  EXPECT_NEAR(p.accel_mps2.x(), 0.6f * 4.0f - 0.055f * 16.0f + 0.002f * 64.0f, 1e-6f);
}

}  // namespace
}  // namespace mcc::algo

// WINIT2 data of the optimal algorithm against the paper: Table 5.1 and the structure of the
// W(s) filters that Section 3.1 describes.
#include <gtest/gtest.h>

#include <cmath>

#include "mcc/algo/optimal/optimal_params.hpp"

namespace mcc::algo::optimal {
namespace {

void expect_gain(const CubicGain& g, double c1, double c2, double c3, const char* dof) {
  EXPECT_EQ(g.c1, static_cast<float>(c1)) << dof;
  EXPECT_EQ(g.c2, static_cast<float>(c2)) << dof;
  EXPECT_EQ(g.c3, static_cast<float>(c3)) << dof;
}

// Table 5.1, "Optimal Algorithm" column, typed in from the paper.
TEST(OptimalParams, Table51OptimalColumnEqualsCodedGains) {
  expect_gain(kInputScaling.surge, 0.6, -0.055, 0.002, "Surge (X) GX3");
  expect_gain(kInputScaling.sway, 0.5, -0.055, 0.002, "Sway (Y) GY3");
  expect_gain(kInputScaling.heave_in_air, 0.6, -0.082, 0.0038, "In-Air (Z) GZ30");
  expect_gain(kInputScaling.heave_on_ground, 1.3, -0.0375, 0.0003, "On-Ground (Z) GZ3S");
  expect_gain(kInputScaling.roll, 0.3, -0.3, 0.1, "Roll (p) GP3");
  expect_gain(kInputScaling.pitch, 0.4, -0.54, 0.26, "Pitch (q) GQ3");
  expect_gain(kInputScaling.yaw, 1.1, -1.46, 0.64, "Yaw (r) GR3");
  // WINIT2: AMX30 = 10, AMX3S = 20, BMX3 = 1; Section 2.6: K_G = 0.8.
  EXPECT_EQ(kInputScaling.accel_limit_in_air_mps2, 10.0f);
  EXPECT_EQ(kInputScaling.accel_limit_on_ground_mps2, 20.0f);
  EXPECT_EQ(kInputScaling.rate_limit_radps, 1.0f);
  EXPECT_EQ(kTurbulence.gain, 0.8f);
}

// The roll/sway and pitch/surge channels are the same design mirrored (WINIT2 prints them to
// four decimals): equal denominators and rotational filters (to the last printed digit),
// equal translational filters, and tilt filters of opposite sign (a rightward acceleration
// rolls left, a forward one pitches up). A slip in one copy breaks this.
TEST(OptimalParams, RollSwayAndPitchSurgeChannelsMirrorEachOther) {
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(kRollSwayDen[i], kPitchSurgeDen[i]) << i;
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_NEAR(kRollRateFilter.num[i], kPitchRateFilter.num[i], 1.5e-4f) << i;
    EXPECT_EQ(kSwayAccelFilter.num[i], kSurgeAccelFilter.num[i]) << i;
    EXPECT_EQ(kSwayToRollTiltFilter.num[i], -kSurgeToPitchTiltFilter.num[i]) << i;
  }
}

// Section 3.1 / Figure 3.1 properties of the designed filters:
//  - the translational filters W22 have an s^3 factor, so the platform displacement (ASI/s^2)
//    washes out to zero under a sustained acceleration;
//  - the tilt filters have b0 = 0, so the tilt angle (BSDT/s) settles to b1/a0 per m/s^2,
//    positive in pitch for a forward acceleration, negative in roll for a rightward one;
//  - the rotational filters have unit high-frequency gain (b_n = 1 to the printed digits)
//    and the yaw filter an s^2 factor (yaw angle washes out);
//  - the heave filter has an s^3 factor (heave displacement washes out);
//  - every denominator is stable (positive coefficients, Routh for the 4th order ones).
TEST(OptimalParams, FilterStructureMatchesSection31) {
  for (const auto* w : {&kSwayAccelFilter, &kSurgeAccelFilter}) {
    EXPECT_EQ(w->num[4], 0.0f);
    EXPECT_EQ(w->num[5], 0.0f);
    EXPECT_EQ(w->num[6], 0.0f);
  }
  EXPECT_EQ(kSwayToRollTiltFilter.num[6], 0.0f);
  EXPECT_EQ(kSurgeToPitchTiltFilter.num[6], 0.0f);
  EXPECT_GT(kSurgeToPitchTiltFilter.num[5] / kPitchSurgeDen[5], 0.0f);
  EXPECT_LT(kSwayToRollTiltFilter.num[5] / kRollSwayDen[5], 0.0f);
  EXPECT_NEAR(kRollRateFilter.num[0], 1.0f, 1e-3f);
  EXPECT_NEAR(kYawRateFilter.num[0], 1.0f, 3e-2f);
  EXPECT_EQ(kYawRateFilter.num[3], 0.0f);
  EXPECT_EQ(kYawRateFilter.num[4], 0.0f);
  for (std::size_t i = 2; i < 5; ++i)
    EXPECT_EQ(kHeaveAccelFilter.num[i], 0.0f);
  for (const auto* d : {&kYawRateFilter.den, &kHeaveAccelFilter.den}) {
    const double a3 = (*d)[0], a2 = (*d)[1], a1 = (*d)[2], a0 = (*d)[3];
    EXPECT_GT(a0, 0.0);
    EXPECT_GT(a3 * a2 - a1, 0.0);  // Routh-Hurwitz, 4th order
    EXPECT_GT((a3 * a2 - a1) * a1 - a3 * a3 * a0, 0.0);
  }
}

}  // namespace
}  // namespace mcc::algo::optimal

// The seed's braking algorithm (JACKDRVR "JACK EXTENSION LIMITING", Appendix A).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kinematics_test_support.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"

namespace mcc::algo {
namespace {

LimiterParams langley_params() {
  return boards::limiter_params_of(boards::kLangleyVms);
}

const PlatformPose kZeroPose{};

// Leg 1 follows LI = RLI0 + v t (others at 0); returns the step at which FLAG2 rises, -1 if
// it does not within `max_steps`. `rlid_before` receives RLID at the start of that step.
int ramp_until_brake(SeedBrakingLimiter& lim, float start, float v, int max_steps,
                     float* rlid_before = nullptr, float* rli_before = nullptr) {
  const float dt = lim.params().dt_s;
  for (int k = 0; k < max_steps; ++k) {
    LegVector li = LegVector::Zero();
    li(0) = start + v * dt * static_cast<float>(k + 1);
    const float v_prev = lim.output().velocity_mps(0);
    const float r_prev = lim.output().extension_m(0);
    if (lim.step(li, kZeroPose, kZeroPose).brake) {
      if (rlid_before != nullptr)
        *rlid_before = v_prev;
      if (rli_before != nullptr)
        *rli_before = r_prev;
      return k;
    }
  }
  return -1;
}

TEST(SeedBraking, ParametersAreTheListings) {
  const LimiterParams p = langley_params();
  EXPECT_FLOAT_EQ(p.stroke.extension_m, 0.7864f);        // LLIMH
  EXPECT_FLOAT_EQ(p.stroke.retraction_m, 0.6487f);       // LLIML
  EXPECT_FLOAT_EQ(p.brake_decel_mps2, 0.7f);             // ACMAX
  EXPECT_EQ(p.fade_in_cycles, 400);                      // NC2
  EXPECT_FLOAT_EQ(p.dt_s, 0.016f);                       // H = DT
  EXPECT_FLOAT_EQ(2.0f * p.braking_coefficient, 1.98f);  // BRAKE = RLID^2 - 1.98*ACMAX*LAVAIL
  EXPECT_FLOAT_EQ(p.clamp_fraction, 0.999f);
  const SeedBrakingLimiter lim(p);
  EXPECT_EQ(lim.fade_in_index(), 400);  // DATA IT2/400/
}

TEST(SeedBraking, FadeFactorAtNc2IsSlightlyAboveOneWithTheListingsPi) {
  // f(NC2) = 1 - COS(3.1416/2) = 1 + 3.7e-6 (double): the listing's 3.1416 > pi.
  const double f = 1.0 - std::cos(3.1416 / 2.0);
  EXPECT_NEAR(f - 1.0, 3.67e-6, 0.01e-6);
}

TEST(SeedBraking, TracksTheDesiredLegsAwayFromTheLimits) {
  SeedBrakingLimiter lim(langley_params());
  for (int k = 0; k < 500; ++k) {
    const float t = 0.016f * static_cast<float>(k);
    LegVector li;
    for (int j = 0; j < 6; ++j)
      li(j) = 0.3f * std::sin((0.5f + 0.1f * static_cast<float>(j)) * t);  // from rest at 0
    const LimiterOutput& out = lim.step(li, kZeroPose, kZeroPose);
    ASSERT_FALSE(out.brake);
    EXPECT_LT((out.extension_m - li).cwiseAbs().maxCoeff(), 1e-5f);
  }
}

TEST(SeedBraking, FigureA2AvailableLengthAtOnsetIsVSquaredOver2B0Ab) {
  struct Case {
    float ab, b0, v;
  };
  // Figure A.2 plots l_avail(v) for several b0 and a_b.
  const Case cases[] = {{0.7f, 0.99f, 0.2f}, {0.7f, 0.99f, 0.4f}, {0.7f, 0.99f, 0.6f},
                        {0.7f, 0.8f, 0.5f},  {0.3f, 0.99f, 0.4f}, {1.5f, 0.9f, 0.8f},
                        {0.5f, 1.0f, 0.5f}};
  for (const Case& c : cases) {
    LimiterParams p = langley_params();
    p.brake_decel_mps2 = c.ab;
    p.braking_coefficient = c.b0;
    SeedBrakingLimiter lim(p);
    float v_at = 0.0f;
    const int k = ramp_until_brake(lim, 0.0f, c.v, 10000, &v_at);
    ASSERT_GE(k, 0) << "no brake for a_b " << c.ab << " b0 " << c.b0 << " v " << c.v;
    const double v2 = static_cast<double>(v_at) * static_cast<double>(v_at);
    const double expected = v2 / (2.0 * static_cast<double>(c.b0) * static_cast<double>(c.ab));
    const double lavail = lim.available_length_m(0);
    // Eq. A.1 first holds within the last step's travel.
    EXPECT_LE(lavail, expected + 1e-6) << c.ab << " " << c.b0 << " " << c.v;
    EXPECT_GE(lavail, expected - static_cast<double>(c.v * p.dt_s) - 1e-6)
        << c.ab << " " << c.b0 << " " << c.v;
    EXPECT_NEAR(v_at, c.v, 1e-3f);
    EXPECT_TRUE(lim.leg_braked(0));
  }
}

TEST(SeedBraking, LeadLegDeceleratesAtAcmaxAndStopsInsideTheLimit) {
  const LimiterParams p = langley_params();
  SeedBrakingLimiter lim(p);
  const float v = 0.6f;
  float rli_onset = 0.0f;
  const int k0 = ramp_until_brake(lim, 0.0f, v, 10000, nullptr, &rli_onset);
  ASSERT_GE(k0, 0);
  float prev_v = lim.output().velocity_mps(0);
  int stopped_at = -1;
  for (int k = 1; k < 200 && stopped_at < 0; ++k) {
    LegVector li = LegVector::Zero();
    li(0) = v * 0.016f * static_cast<float>(k0 + k + 1);  // the command keeps going
    const LimiterOutput& out = lim.step(li, kZeroPose, kZeroPose);
    EXPECT_TRUE(out.brake);
    if (out.velocity_mps(0) == 0.0f) {
      stopped_at = k;
    } else {
      EXPECT_NEAR(out.accel_mps2(0), -p.brake_decel_mps2, 0.01f) << "step " << k;
      EXPECT_LT(out.velocity_mps(0), prev_v);
    }
    prev_v = out.velocity_mps(0);
  }
  ASSERT_GT(stopped_at, 0);
  const float stop = lim.output().extension_m(0);
  // Travel v^2 / (2 a_b) = b0 * LAVAIL: it stops before the soft limit.
  EXPECT_NEAR(stop - rli_onset, v * v / (2.0f * p.brake_decel_mps2), v * p.dt_s);
  EXPECT_LE(stop, 0.999f * p.stroke.extension_m);
  EXPECT_NEAR(static_cast<float>(stopped_at) * p.dt_s, v / p.brake_decel_mps2, 2.0f * p.dt_s);
}

TEST(SeedBraking, OtherLegsDecelerateInProportionToTheirVelocities) {
  const LimiterParams p = langley_params();
  SeedBrakingLimiter lim(p);
  const float v = 0.6f;
  const float dt = p.dt_s;
  int onset = -1;
  for (int k = 0; k < 10000 && onset < 0; ++k) {
    LegVector li = LegVector::Zero();
    li(0) = v * dt * static_cast<float>(k + 1);
    li(1) = -0.5f * v * dt * static_cast<float>(k + 1);  // half speed, opposite direction
    if (lim.step(li, kZeroPose, kZeroPose).brake)
      onset = k;
  }
  ASSERT_GE(onset, 0);
  EXPECT_TRUE(lim.leg_braked(0));
  EXPECT_FALSE(lim.leg_braked(1));
  EXPECT_NEAR(lim.braking_ratio(1), 0.5f, 1e-3f);  // RATIO = |RLID(2) / VLEAD|
  int stop0 = -1, stop1 = -1;
  for (int k = 1; k < 200; ++k) {
    const LimiterOutput& out = lim.step(LegVector::Zero(), kZeroPose, kZeroPose);
    if (stop1 < 0 && out.velocity_mps(1) != 0.0f && k > 1) {
      EXPECT_NEAR(out.accel_mps2(1), 0.5f * p.brake_decel_mps2,
                  0.01f);  // decelerating a leg moving down
    }
    if (stop0 < 0 && out.velocity_mps(0) == 0.0f)
      stop0 = k;
    if (stop1 < 0 && out.velocity_mps(1) == 0.0f)
      stop1 = k;
  }
  ASSERT_GT(stop0, 0);
  ASSERT_GT(stop1, 0);
  EXPECT_LE(std::abs(stop0 - stop1), 1) << "all legs stop together";
}

TEST(SeedBraking, StaysArrestedUntilTheReleaseTestThenFadesInOverNc2) {
  const LimiterParams p = langley_params();
  SeedBrakingLimiter lim(p);
  ASSERT_GE(ramp_until_brake(lim, 0.0f, 0.6f, 10000), 0);
  PlatformPose actual;  // stands for INVPLF of the arrested legs
  actual.position_m = Vec3(0.0f, 0.0f, 0.2f);
  actual.euler_rad = Vec3(0.0f, 0.05f, 0.0f);
  // The cueing command returns to neutral legs but its pose is still larger in heave: the
  // release test fails (DMAX > 1e-5) and the platform stays arrested (Section 6).
  PlatformPose desired = actual;
  desired.position_m.z() = 0.25f;
  const LegVector li = LegVector::Constant(0.1f);
  for (int k = 0; k < 1000; ++k)
    lim.step(li, desired, actual);
  const LegVector held = lim.output().extension_m;
  EXPECT_TRUE(lim.output().brake);
  EXPECT_EQ(lim.braked_leg_count(), 0);
  for (int k = 0; k < 10; ++k) {
    EXPECT_TRUE(lim.step(li, desired, actual).brake);
    EXPECT_EQ(lim.output().extension_m, held);
  }
  // Smaller in one degree of freedom only by less than 0.01: still arrested (DMIN > -0.01).
  desired.position_m.z() = 0.195f;
  EXPECT_TRUE(lim.step(li, desired, actual).brake);
  // Every |desired| <= |actual| and one smaller by 0.01 or more: release, fade-in from f = 0.
  desired.position_m.z() = 0.18f;
  std::vector<double> expected;
  double r = held(0);
  for (int it2 = 0; it2 <= p.fade_in_cycles + 5; ++it2) {
    const int i = std::min(it2, p.fade_in_cycles);
    const double f = 1.0 - std::cos(3.1416 / 2.0 * i / p.fade_in_cycles);
    r = r + f * (0.1 - r);
    expected.push_back(r);
  }
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const LimiterOutput& out = lim.step(li, desired, actual);
    ASSERT_FALSE(out.brake) << k;
    EXPECT_NEAR(out.extension_m(0), expected[k], 5e-6) << "fade-in step " << k;
  }
  EXPECT_NEAR(lim.output().extension_m(0), 0.1f, 1e-6f);
  EXPECT_EQ(lim.fade_in_index(), p.fade_in_cycles);
}

TEST(SeedBraking, AvailableLengthTakesTheSideOfThePositionNotOfTheMotion) {
  // Quirk: a leg above neutral moving down is tested against LLIMH + RLI instead of
  // LLIML + RLI. At 1.02 m/s the correct test would brake at RLI = +0.102 m; the listing's
  // brakes only once RLI <= 0, too late to stop within the stroke, and the clamp stops it.
  const LimiterParams p = langley_params();
  SeedBrakingLimiter lim(p);
  const float dt = p.dt_s;
  float li0 = 0.0f;
  for (int k = 0; k < 2000 && li0 < 0.7f; ++k) {  // slowly up to +0.7 m
    li0 += 0.05f * dt;
    ASSERT_FALSE(lim.step(LegVector::Unit(0) * li0, kZeroPose, kZeroPose).brake);
  }
  const float v = -1.02f;
  const double correct_onset =
      static_cast<double>(v) * static_cast<double>(v) / (2.0 * 0.99 * 0.7) - 0.6487;
  ASSERT_NEAR(correct_onset, 0.102, 1e-3);
  float rli_onset = 1.0f;
  const int k = ramp_until_brake(lim, li0, v, 1000, nullptr, &rli_onset);
  ASSERT_GE(k, 0);
  EXPECT_LE(rli_onset, 0.0f) << "the listing brakes only after crossing neutral";
  EXPECT_GT(rli_onset, v * dt - 1e-4f);
  // v^2 / (2 ACMAX) = 0.74 m > 0.999 LLIML: the final clamp is the stop (a hard stop).
  float min_rli = 0.0f, max_decel = 0.0f;
  for (int n = 0; n < 200; ++n) {
    const LimiterOutput& out = lim.step(LegVector::Unit(0) * -2.0f, kZeroPose, kZeroPose);
    min_rli = std::min(min_rli, out.extension_m(0));
    max_decel = std::max(max_decel, out.accel_mps2(0));
  }
  EXPECT_EQ(min_rli, -(0.999f * 0.6487f));
  EXPECT_GT(max_decel, 10.0f * p.brake_decel_mps2);
}

TEST(SeedBraking, ClearBrakingIsResetc2sBrakedBranch) {
  const LimiterParams p = langley_params();
  SeedBrakingLimiter lim(p);
  ASSERT_GE(ramp_until_brake(lim, 0.0f, 0.6f, 10000), 0);
  for (int k = 0; k < 100; ++k)
    lim.step(LegVector::Zero(), kZeroPose, kZeroPose);
  ASSERT_TRUE(lim.output().brake);
  const float held = lim.output().extension_m(0);
  lim.clear_braking();
  EXPECT_FALSE(lim.output().brake);
  EXPECT_EQ(lim.output().velocity_mps, LegVector::Zero());
  EXPECT_EQ(lim.fade_in_index(), 0);
  EXPECT_EQ(lim.output().extension_m(0), held);  // RLI stays
  // The next steps fade in from f = 0 (IT2 = 0): the first one does not move.
  lim.step(LegVector::Zero(), kZeroPose, kZeroPose);
  EXPECT_EQ(lim.output().extension_m(0), held);
  lim.step(LegVector::Zero(), kZeroPose, kZeroPose);
  EXPECT_LT(lim.output().extension_m(0), held);
}

// Random aggressive leg commands, with random release decisions through the poses.
TEST(SeedBraking, PropertyNoLegEverBeyond0999OfItsLimit) {
  const LimiterParams p = langley_params();
  const float hi = 0.999f * p.stroke.extension_m;
  const float lo = -(0.999f * p.stroke.retraction_m);
  int brakes = 0, releases = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> amp(0.2f, 2.0f), freq(0.05f, 1.5f), phase(0.0f, 6.3f),
        u(-1.0f, 1.0f);
    std::uniform_int_distribution<int> step_every(50, 400);
    float a[6][2], w[6][2], ph[6][2];
    for (int j = 0; j < 6; ++j) {
      for (int m = 0; m < 2; ++m) {
        a[j][m] = amp(rng);
        w[j][m] = 6.2832f * freq(rng);
        ph[j][m] = phase(rng);
      }
    }
    SeedBrakingLimiter lim(p);
    LegVector offset = LegVector::Zero();
    int next_jump = step_every(rng);
    bool was_braked = false;
    PlatformPose desired, actual;
    for (int k = 0; k < 5000; ++k) {
      const float t = p.dt_s * static_cast<float>(k);
      if (k == next_jump) {
        for (int j = 0; j < 6; ++j)
          offset(j) = u(rng);
        next_jump += step_every(rng);
      }
      LegVector li;
      for (int j = 0; j < 6; ++j) {
        li(j) = offset(j) + a[j][0] * std::sin(w[j][0] * t + ph[j][0]) +
                a[j][1] * std::sin(w[j][1] * t + ph[j][1]);
      }
      for (int i = 0; i < 3; ++i) {
        desired.position_m(i) = 0.3f * u(rng);
        actual.position_m(i) = 0.3f * u(rng);
      }
      const LimiterOutput& out = lim.step(li, desired, actual);
      for (int j = 0; j < 6; ++j) {
        ASSERT_TRUE(std::isfinite(out.extension_m(j)));
        ASSERT_LE(out.extension_m(j), hi) << "seed " << seed << " step " << k << " leg " << j + 1;
        ASSERT_GE(out.extension_m(j), lo) << "seed " << seed << " step " << k << " leg " << j + 1;
      }
      if (out.brake && !was_braked)
        ++brakes;
      if (!out.brake && was_braked)
        ++releases;
      was_braked = out.brake;
    }
  }
  EXPECT_GT(brakes, 20) << "the inputs must drive the limiter into braking";
  EXPECT_GT(releases, 5) << "and out of it";
  RecordProperty("brake_onsets", brakes);
  RecordProperty("releases", releases);
}

}  // namespace
}  // namespace mcc::algo

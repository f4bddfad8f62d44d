// The per-frame chain legs -> limiter -> INVPLF and RESETC2's braked-branch feedback.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "kinematics_test_support.hpp"
#include "mcc/algo/kinematics/platform_kinematics.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/boards/algo_params.hpp"

namespace mcc::algo {
namespace {

// A cueing stand-in that records reset_from_pose requests.
class RecordingCueing final : public MotionCueing {
 public:
  const PlatformCommand& step(Mode, const AircraftInput&) noexcept override { return cmd_; }
  void reset_from_pose(const PlatformPose& pose) noexcept override {
    ++resets_;
    pose_ = pose;
  }
  const PlatformCommand& command() const noexcept override { return cmd_; }
  float dt_s() const noexcept override { return 0.016f; }
  int resets_ = 0;
  PlatformPose pose_{};

 private:
  PlatformCommand cmd_{};
};

// Aggressive lift-off-like heave and pitch from rest: beyond the stroke, into braking, and
// (held at a later sample) beyond the arrested pose, so that the seed stays braked.
PlatformPose aggressive_pose(int k) {
  const float t = 0.016f * static_cast<float>(k);
  PlatformPose p;
  p.position_m =
      Vec3(0.15f * (1.0f - std::cos(0.8f * t)), 0.0f, -0.45f * (1.0f - std::cos(1.2f * t)));
  p.euler_rad = Vec3(0.0f, 0.125f * (1.0f - std::cos(0.9f * t)), 0.0f);
  return p;
}

TEST(PlatformKinematics, LimitedPoseIsInvplfOfTheLimitedLegs) {
  const PlatformGeometry g = test::langley_geometry();
  SeedBrakingLimiter lim(boards::limiter_params_of(boards::kLangleyVms));
  PlatformKinematics kin(g, lim);
  bool braked = false;
  for (int k = 0; k < 3000; ++k) {
    const KinematicsStep& s = kin.step(aggressive_pose(k));
    braked = braked || s.limited.brake;
    ASSERT_TRUE(s.invplf.ok()) << k;
    // INVPLF's pose reproduces the limited legs within its tolerance (0.01 m steps).
    const LegVector back = leg_extensions(g, s.limited_pose);
    EXPECT_LT((back - s.limited.extension_m).cwiseAbs().maxCoeff(), 1e-3f) << k;
    EXPECT_EQ(s.desired_m, leg_extensions(g, aggressive_pose(k)));
  }
  EXPECT_TRUE(braked);
}

TEST(PlatformKinematics, ResetAfterABrakedOperateStartsFromTheInvplfPose) {
  const PlatformGeometry g = test::langley_geometry();
  SeedBrakingLimiter lim(boards::limiter_params_of(boards::kLangleyVms));
  PlatformKinematics kin(g, lim);
  RecordingCueing cueing;
  // Not braked: RESET does nothing extra.
  kin.step(PlatformPose{});
  EXPECT_FALSE(kin.apply_reset_feedback(cueing));
  EXPECT_EQ(cueing.resets_, 0);
  int k = 0;
  while (!kin.braked() && k < 5000) {
    kin.step(aggressive_pose(k++));
  }
  ASSERT_TRUE(kin.braked());
  for (int n = 0; n < 200; ++n) {
    kin.step(aggressive_pose(k + 60));  // held further out: arrested (Section 6)
  }
  ASSERT_TRUE(kin.braked());
  const PlatformPose invplf_pose = kin.last().limited_pose;
  EXPECT_TRUE(kin.apply_reset_feedback(cueing));
  EXPECT_EQ(cueing.resets_, 1);
  EXPECT_EQ(cueing.pose_.position_m, invplf_pose.position_m);
  EXPECT_EQ(cueing.pose_.euler_rad, invplf_pose.euler_rad);
  EXPECT_FALSE(kin.braked());
  EXPECT_FALSE(kin.last().limited.brake);
  EXPECT_EQ(lim.fade_in_index(), 0);
  EXPECT_EQ(lim.output().velocity_mps, LegVector::Zero());
  EXPECT_FALSE(kin.apply_reset_feedback(cueing));  // one-shot
  EXPECT_EQ(cueing.resets_, 1);
}

TEST(PlatformKinematics, ZeroHeapAllocationsOver10000Steps) {
  const PlatformGeometry g = test::langley_geometry();
  SeedBrakingLimiter lim(boards::limiter_params_of(boards::kLangleyVms));
  PlatformKinematics kin(g, lim);
  RecordingCueing cueing;
  int brakes = 0;
  std::size_t allocations = 0;
  {
    test::ScopedAllocationCount count;
    for (int k = 0; k < 10000; ++k) {
      if (k % 2500 == 2499)
        kin.apply_reset_feedback(cueing);
      const KinematicsStep& s = kin.step(aggressive_pose(k));
      brakes += s.limited.brake ? 1 : 0;
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(brakes, 0) << "the run must exercise the braking path";
}

}  // namespace
}  // namespace mcc::algo

// The purpose of the runway maneuvers on the langley-vms board, with the kinematics and the seed's
// braking limiter of issue 3: the normal takeoff stays out of the braking region (Section 5.1:
// after the gain reductions the takeoff was flown within the actuator limits), the aggressive
// lift-off drives the optimal algorithm into braking (Section 6).

#include <gtest/gtest.h>

#include <memory>
#include <string_view>
#include <vector>

#include "mcc/algo/kinematics/platform_kinematics.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/registry.hpp"
#include "mcc/maneuvers/maneuvers.hpp"

namespace {

using mcc::algo::Mode;

struct BrakeRun {
  int braked_steps = 0;
  float first_brake_t = -1.0f;
};

BrakeRun run_on_langley(std::string_view maneuver, bool nonlinear) {
  const mcc::boards::Board* board = mcc::boards::find_builtin_board("langley-vms");
  EXPECT_NE(board, nullptr);
  mcc::algo::SeedBrakingLimiter limiter(mcc::boards::limiter_params_of(*board));
  mcc::algo::PlatformKinematics kin(mcc::boards::geometry_of(*board), limiter);
  std::unique_ptr<mcc::algo::MotionCueing> cueing;
  if (nonlinear) {
    mcc::algo::NonlinearConfig cfg;
    static_cast<mcc::algo::CueingConfig&>(cfg) = mcc::boards::cueing_config_of(*board);
    cueing = std::make_unique<mcc::algo::NonlinearCueing>(cfg);
  } else {
    cueing = std::make_unique<mcc::algo::OptimalCueing>(mcc::boards::cueing_config_of(*board));
  }
  std::vector<mcc::maneuvers::Sample> s;
  EXPECT_TRUE(mcc::maneuvers::generate_maneuver(maneuver, board->dt_s, s));
  BrakeRun r;
  for (const auto& x : s) {
    if (x.mode == Mode::Reset)
      kin.apply_reset_feedback(*cueing);
    const auto& k = kin.step(cueing->step(x.mode, x.input));
    if (k.limited.brake) {
      if (r.braked_steps == 0)
        r.first_brake_t = x.t_s;
      ++r.braked_steps;
    }
  }
  return r;
}

TEST(RunwayManeuversOnLangleyVms, NormalTakeoffNeverBrakes) {
  EXPECT_EQ(run_on_langley("takeoff", false).braked_steps, 0);
  EXPECT_EQ(run_on_langley("takeoff", true).braked_steps, 0);
  EXPECT_EQ(run_on_langley("landing-turbulence", false).braked_steps, 0);
}

TEST(RunwayManeuversOnLangleyVms, AggressiveLiftoffDrivesTheOptimalAlgorithmIntoBraking) {
  const BrakeRun r = run_on_langley("aggressive-liftoff", false);
  EXPECT_GT(r.braked_steps, 0);
  // During the rotation, which starts at VR = 75 m/s (t = 39.28 s) and lasts 2.8 s.
  EXPECT_GT(r.first_brake_t, 39.2f);
  EXPECT_LT(r.first_brake_t, 42.1f);
}

}  // namespace

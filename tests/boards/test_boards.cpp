// Built-in boards, the registry and the validator (issue 3: bad boards are rejected with the
// field named, one test per kind).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"
#include "mcc/boards/registry.hpp"
#include "mcc/boards/validate.hpp"

namespace mcc::boards {
namespace {

bool has_error_on(const std::vector<BoardError>& errors, const std::string& field) {
  for (const BoardError& e : errors) {
    if (e.field == field)
      return true;
  }
  return false;
}

#define EXPECT_REJECTED(board, field)                                           \
  do {                                                                          \
    const std::vector<BoardError> errs_ = validate_board(board);                \
    EXPECT_TRUE(has_error_on(errs_, field)) << "errors:\n" << to_string(errs_); \
  } while (0)

TEST(Boards, LangleyVmsCarriesTheListingsValues) {
  const Board& b = kLangleyVms;
  EXPECT_FLOAT_EQ(b.neutral_leg_length_m, 3.2649f);  // DATA LENEUT/3.2649/
  EXPECT_FLOAT_EQ(b.pilot_head_s_m[0], 0.0254f);     // DATA RRS/0.0254,-0.635,-2.1946/
  EXPECT_FLOAT_EQ(b.pilot_head_s_m[1], -0.635f);
  EXPECT_FLOAT_EQ(b.pilot_head_s_m[2], -2.1946f);
  // DATA AAIS/2.1117179, 0.0762, 0.0, ...: column by column, the first triple is bearing 1.
  EXPECT_FLOAT_EQ(b.upper_bearings_s_m[0][0], 2.1117179f);
  EXPECT_FLOAT_EQ(b.upper_bearings_s_m[0][1], 0.0762f);
  EXPECT_FLOAT_EQ(b.upper_bearings_s_m[3][0], -1.12184942f);
  EXPECT_FLOAT_EQ(b.upper_bearings_s_m[5][1], 1.8669f);
  EXPECT_FLOAT_EQ(b.lower_bearings_i_m[2][1], -2.29147116f);
  EXPECT_FLOAT_EQ(b.lower_bearings_i_m[4][0], -2.46682768f);
  for (const Point3& p : b.lower_bearings_i_m)
    EXPECT_FLOAT_EQ(p[2], 2.58064f);
  for (const Point3& p : b.upper_bearings_s_m)
    EXPECT_FLOAT_EQ(p[2], 0.0f);
  EXPECT_FLOAT_EQ(b.extension_limit_m, 0.7864f);   // LLIMH
  EXPECT_FLOAT_EQ(b.retraction_limit_m, 0.6487f);  // LLIML
  EXPECT_FLOAT_EQ(b.brake_decel_mps2, 0.7f);       // ACMAX
  EXPECT_EQ(b.fade_in_cycles, 400);                // NC2
  EXPECT_FLOAT_EQ(b.dt_s, 0.016f);                 // DT
  EXPECT_FLOAT_EQ(b.actuator.bandwidth_hz, 2.0f);  // Section 6
  for (int j = 0; j < 6; ++j)
    EXPECT_EQ(b.can.actuators[static_cast<std::size_t>(j)], j + 1);
}

TEST(Boards, LangleyGeometryGivesTheUnroundedNeutralLength) {
  // The bearings are 3.2650176 m apart on every leg; LENEUT 3.2649 is that rounded.
  for (std::size_t j = 0; j < 6; ++j) {
    double s = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = static_cast<double>(kLangleyVms.upper_bearings_s_m[j][i]) -
                       static_cast<double>(kLangleyVms.lower_bearings_i_m[j][i]);
      s += d * d;
    }
    EXPECT_NEAR(std::sqrt(s), 3.2650176, 2e-7) << "leg " << j + 1;
  }
}

TEST(Boards, BuiltinBoardsAreValid) {
  for (const BuiltinBoard& b : builtin_boards()) {
    const std::vector<BoardError> errors = validate_board(*b.board);
    EXPECT_TRUE(errors.empty()) << b.name << ":\n" << to_string(errors);
  }
}

TEST(Boards, RegistryFindsBoardsByNameAndKnowsTheBuildDefault) {
  EXPECT_EQ(find_builtin_board("langley-vms"), &kLangleyVms);
  EXPECT_EQ(find_builtin_board("cmf"), nullptr);  // its geometry is not in the seed
  EXPECT_EQ(default_board_name(), MCC_TEST_EXPECTED_DEFAULT_BOARD);
  EXPECT_NE(find_builtin_board(default_board_name()), nullptr);
}

TEST(Boards, AlgoParametersComeFromTheBoard) {
  const algo::PlatformGeometry g = geometry_of(kLangleyVms);
  EXPECT_EQ(g.upper_bearings_s_m(0, 3), kLangleyVms.upper_bearings_s_m[3][0]);
  EXPECT_EQ(g.lower_bearings_i_m(1, 2), kLangleyVms.lower_bearings_i_m[2][1]);
  EXPECT_EQ(g.neutral_length_m, 3.2649f);
  const algo::LimiterParams p = limiter_params_of(kLangleyVms);
  EXPECT_EQ(p.fade_in_cycles, 400);
  EXPECT_EQ(p.dt_s, 0.016f);
  EXPECT_EQ(p.stroke.extension_m, 0.7864f);
  EXPECT_EQ(p.stroke.retraction_m, 0.6487f);
  EXPECT_EQ(p.brake_decel_mps2, 0.7f);
  // NC2 keeps its 6.4 s at another loop rate.
  EXPECT_EQ(limiter_params_of(kLangleyVms, 0.002f).fade_in_cycles, 3200);
  EXPECT_EQ(limiter_params_of(kLangleyVms, 0.002f).dt_s, 0.002f);
  const algo::CueingConfig c = cueing_config_of(kLangleyVms);
  EXPECT_EQ(c.dt_s, 0.016f);
  EXPECT_EQ(c.pilot_head_z_m, -2.1946f);
}

// --- One test per kind of bad board --------------------------------------------------------

TEST(BoardValidation, RejectsNonFiniteNumbers) {
  Board b = kLangleyVms;
  b.lower_bearings_i_m[3][1] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_REJECTED(b, "geometry.lower_bearings_i_m[3]");
  b = kLangleyVms;
  b.actuator.max_velocity_mps = std::numeric_limits<float>::infinity();
  EXPECT_REJECTED(b, "actuator.max_velocity_mps");
  b = kLangleyVms;
  b.pilot_head_s_m[2] = std::numeric_limits<float>::infinity();
  EXPECT_REJECTED(b, "geometry.pilot_head_s_m");
}

TEST(BoardValidation, RejectsANeutralPoseThatIsNotASolution) {
  Board b = kLangleyVms;
  b.neutral_leg_length_m = 3.2649f + 0.002f;  // 2 mm off the bearing distance
  EXPECT_REJECTED(b, "geometry.neutral_leg_length_m");
  b = kLangleyVms;
  b.lower_bearings_i_m[4][2] = 2.6f;  // one leg 2 cm longer than the others
  EXPECT_REJECTED(b, "geometry.neutral_leg_length_m");
  // The listing's own 0.12 mm rounding passes.
  EXPECT_TRUE(validate_board(kLangleyVms).empty());
}

TEST(BoardValidation, RejectsLimitsOfTheWrongSign) {
  Board b = kLangleyVms;
  b.retraction_limit_m = -0.6487f;  // LLIML is a magnitude
  EXPECT_REJECTED(b, "stroke.retraction_m");
  b = kLangleyVms;
  b.extension_limit_m = 0.0f;
  EXPECT_REJECTED(b, "stroke.extension_m");
  b = kLangleyVms;
  b.extension_limit_m = 4.0f;  // longer than the leg
  EXPECT_REJECTED(b, "stroke.extension_m");
  b = kLangleyVms;
  b.brake_decel_mps2 = -0.7f;
  EXPECT_REJECTED(b, "braking.decel_mps2");
}

TEST(BoardValidation, RejectsCoincidentBearings) {
  Board b = kLangleyVms;
  b.upper_bearings_s_m[1] = b.upper_bearings_s_m[0];
  b.lower_bearings_i_m[1] = b.lower_bearings_i_m[0];  // keep the legs' lengths consistent
  const std::vector<BoardError> errs = validate_board(b);
  EXPECT_TRUE(has_error_on(errs, "geometry.upper_bearings_s_m[1]")) << to_string(errs);
  EXPECT_TRUE(has_error_on(errs, "geometry.lower_bearings_i_m[1]")) << to_string(errs);
}

TEST(BoardValidation, RejectsAJacobianSingularAtNeutral) {
  // Six vertical legs: surge, sway and yaw do not change any leg length to first order.
  Board b = kLangleyVms;
  for (std::size_t j = 0; j < 6; ++j) {
    b.lower_bearings_i_m[j] = {b.upper_bearings_s_m[j][0], b.upper_bearings_s_m[j][1],
                               b.neutral_leg_length_m};
  }
  EXPECT_REJECTED(b, "geometry");
}

TEST(BoardValidation, RejectsBadCanNodeIds) {
  Board b = kLangleyVms;
  b.can.actuators[2] = 0;
  EXPECT_REJECTED(b, "can.actuator_node_ids[2]");
  b = kLangleyVms;
  b.can.actuators[4] = 128;
  EXPECT_REJECTED(b, "can.actuator_node_ids[4]");
  b = kLangleyVms;
  b.can.actuators[5] = b.can.actuators[0];
  EXPECT_REJECTED(b, "can.actuator_node_ids[5]");
  b = kLangleyVms;
  b.can.motion_computer = b.can.actuators[3];
  EXPECT_REJECTED(b, "can.motion_computer_node_id");
  b = kLangleyVms;
  b.can.motion_computer = 200;
  EXPECT_REJECTED(b, "can.motion_computer_node_id");
}

TEST(BoardValidation, RejectsANonPositiveTimeStep) {
  Board b = kLangleyVms;
  b.dt_s = 0.0f;
  EXPECT_REJECTED(b, "loop.dt_s");
  b.dt_s = -0.016f;
  EXPECT_REJECTED(b, "loop.dt_s");
}

TEST(BoardValidation, RejectsAFadeInOfLessThanOneCycle) {
  Board b = kLangleyVms;
  b.fade_in_cycles = 0;
  EXPECT_REJECTED(b, "braking.fade_in_cycles");
}

TEST(BoardValidation, RejectsABrakingDecelerationAboveTheActuatorsAcceleration) {
  Board b = kLangleyVms;
  b.brake_decel_mps2 = 12.0f;  // Appendix A: "much smaller than the maximum actuator acceleration"
  EXPECT_REJECTED(b, "braking.decel_mps2");
}

TEST(BoardValidation, RejectsABadActuatorModel) {
  Board b = kLangleyVms;
  b.actuator.bandwidth_hz = 40.0f;  // above the 31.25 Hz Nyquist frequency of 62.5 Hz
  EXPECT_REJECTED(b, "actuator.bandwidth_hz");
  b = kLangleyVms;
  b.actuator.park_extension_m = -0.7f;  // below the retraction limit
  EXPECT_REJECTED(b, "actuator.park_extension_m");
  b = kLangleyVms;
  b.actuator.following_error_m = 0.0f;
  EXPECT_REJECTED(b, "actuator.following_error_m");
  b = kLangleyVms;
  b.actuator.command_timeout_s = 0.01f;  // shorter than one 16-ms step
  EXPECT_REJECTED(b, "actuator.command_timeout_s");
  b = kLangleyVms;
  b.actuator.max_accel_mps2 = -1.0f;
  EXPECT_REJECTED(b, "actuator.max_accel_mps2");
}

TEST(BoardValidation, MessagesNameTheFieldAndTheValue) {
  Board b = kLangleyVms;
  b.neutral_leg_length_m = 3.30f;
  const std::string text = to_string(validate_board(b));
  EXPECT_NE(text.find("geometry.neutral_leg_length_m: "), std::string::npos) << text;
  EXPECT_NE(text.find("3.26501"), std::string::npos) << text;  // the bearing distance
}

}  // namespace
}  // namespace mcc::boards

// Board files (TOML) and the --board / --board-file choice.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mcc/boards/board_file.hpp"
#include "mcc/boards/langley_vms.hpp"

namespace mcc::boards {
namespace {

const std::string kBoardsDir = MCC_TEST_BOARDS_DIR;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped langley-vms.toml with one line replaced (the text must contain `from`).
std::string langley_with(const std::string& from, const std::string& to) {
  std::string text = read_text(kBoardsDir + "/langley-vms.toml");
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return text;
}

bool has_error_on(const BoardLoadResult& r, const std::string& field) {
  for (const BoardError& e : r.errors) {
    if (e.field == field)
      return true;
  }
  return false;
}

void expect_same(const Board& a, const Board& b) {
  for (std::size_t j = 0; j < 6; ++j) {
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(a.upper_bearings_s_m[j][i], b.upper_bearings_s_m[j][i]) << "AAIS " << i << "," << j;
      EXPECT_EQ(a.lower_bearings_i_m[j][i], b.lower_bearings_i_m[j][i]) << "BBII " << i << "," << j;
    }
  }
  EXPECT_EQ(a.neutral_leg_length_m, b.neutral_leg_length_m);
  EXPECT_EQ(a.pilot_head_s_m, b.pilot_head_s_m);
  EXPECT_EQ(a.extension_limit_m, b.extension_limit_m);
  EXPECT_EQ(a.retraction_limit_m, b.retraction_limit_m);
  EXPECT_EQ(a.brake_decel_mps2, b.brake_decel_mps2);
  EXPECT_EQ(a.fade_in_cycles, b.fade_in_cycles);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.actuator.bandwidth_hz, b.actuator.bandwidth_hz);
  EXPECT_EQ(a.actuator.max_velocity_mps, b.actuator.max_velocity_mps);
  EXPECT_EQ(a.actuator.max_accel_mps2, b.actuator.max_accel_mps2);
  EXPECT_EQ(a.actuator.park_extension_m, b.actuator.park_extension_m);
  EXPECT_EQ(a.actuator.following_error_m, b.actuator.following_error_m);
  EXPECT_EQ(a.actuator.command_timeout_s, b.actuator.command_timeout_s);
  EXPECT_EQ(a.actuator.feedback_timeout_s, b.actuator.feedback_timeout_s);
  EXPECT_EQ(a.actuator.settle_timeout_s, b.actuator.settle_timeout_s);
  EXPECT_EQ(a.can.actuators, b.can.actuators);
  EXPECT_EQ(a.can.motion_computer, b.can.motion_computer);
}

TEST(BoardFile, ShippedLangleyVmsTomlEqualsTheBuiltinBoard) {
  const BoardLoadResult r = load_board_file(kBoardsDir + "/langley-vms.toml");
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.board->name, "langley-vms");
  expect_same(r.board->board, kLangleyVms);
}

TEST(BoardFile, ExampleSiteFileIsValid) {
  const BoardLoadResult r = load_board_file(kBoardsDir + "/examples/example-site.toml");
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.board->name, "example-hexapod");
  // symmetric_m (LLIM) sets both stroke limits.
  EXPECT_EQ(r.board->board.extension_limit_m, 0.5f);
  EXPECT_EQ(r.board->board.retraction_limit_m, 0.5f);
  EXPECT_EQ(r.board->board.fade_in_cycles, 3200);
}

TEST(BoardFile, SyntaxErrorsGiveTheLine) {
  const BoardLoadResult r = parse_board_toml("name = \"x\"\n[geometry\n", "site.toml");
  ASSERT_FALSE(r.ok());
  ASSERT_TRUE(has_error_on(r, "file"));
  EXPECT_NE(r.error_text().find("site.toml:2:"), std::string::npos) << r.error_text();
}

TEST(BoardFile, MissingFileIsAnError) {
  const BoardLoadResult r = load_board_file(kBoardsDir + "/no-such-board.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "file"));
}

TEST(BoardFile, MissingKeysAreNamed) {
  const BoardLoadResult r = parse_board_toml(langley_with("dt_s = 0.016", ""));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "loop.dt_s")) << r.error_text();
}

TEST(BoardFile, UnknownKeysAreNamed) {
  const BoardLoadResult r =
      parse_board_toml(langley_with("dt_s = 0.016", "dt_s = 0.016\ndts = 0.016"));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "loop.dts")) << r.error_text();
}

TEST(BoardFile, WrongTypesAndShapesAreNamed) {
  BoardLoadResult r =
      parse_board_toml(langley_with("fade_in_cycles = 400", "fade_in_cycles = 400.5"));
  EXPECT_TRUE(has_error_on(r, "braking.fade_in_cycles")) << r.error_text();
  r = parse_board_toml(langley_with("decel_mps2 = 0.7", "decel_mps2 = \"0.7\""));
  EXPECT_TRUE(has_error_on(r, "braking.decel_mps2")) << r.error_text();
  r = parse_board_toml(langley_with("pilot_head_s_m = [0.0254, -0.635, -2.1946]",
                                    "pilot_head_s_m = [0.0254, -0.635]"));
  EXPECT_TRUE(has_error_on(r, "geometry.pilot_head_s_m")) << r.error_text();
  r = parse_board_toml(langley_with("[-2.46682768, -0.31027116, 2.58064],", ""));
  EXPECT_TRUE(has_error_on(r, "geometry.lower_bearings_i_m")) << r.error_text();
  r = parse_board_toml(langley_with("actuator_node_ids = [1, 2, 3, 4, 5, 6]",
                                    "actuator_node_ids = [1, 2, 3, 4, 5, 600]"));
  EXPECT_TRUE(has_error_on(r, "can.actuator_node_ids[5]")) << r.error_text();
}

TEST(BoardFile, NonFiniteNumbersInTheFileAreRejected) {
  // TOML has inf and nan literals.
  BoardLoadResult r =
      parse_board_toml(langley_with("max_accel_mps2 = 9.81", "max_accel_mps2 = inf"));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "actuator.max_accel_mps2")) << r.error_text();
  r = parse_board_toml(langley_with("neutral_leg_length_m = 3.2649", "neutral_leg_length_m = nan"));
  EXPECT_TRUE(has_error_on(r, "geometry.neutral_leg_length_m")) << r.error_text();
  r = parse_board_toml(langley_with("dt_s = 0.016", "dt_s = 1e300"));  // inf as a float
  EXPECT_TRUE(has_error_on(r, "loop.dt_s")) << r.error_text();
}

TEST(BoardFile, TheValidatorRunsOnFiles) {
  const BoardLoadResult r = parse_board_toml(
      langley_with("neutral_leg_length_m = 3.2649", "neutral_leg_length_m = 3.2700"));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "geometry.neutral_leg_length_m")) << r.error_text();
}

TEST(BoardFile, SymmetricStrokeExcludesTheTwoSidedForm) {
  const BoardLoadResult r = parse_board_toml(
      langley_with("extension_m = 0.7864", "symmetric_m = 0.92075\nextension_m = 0.7864"));
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "stroke.symmetric_m")) << r.error_text();
  // McFadden's LLIM alone is fine (the listing's commented alternative).
  const BoardLoadResult ok = parse_board_toml(
      langley_with("extension_m = 0.7864    # LLIMH\nretraction_m = 0.6487   # LLIML (magnitude)",
                   "symmetric_m = 0.92075"));
  ASSERT_TRUE(ok.ok()) << ok.error_text();
  EXPECT_EQ(ok.board->board.retraction_limit_m, 0.92075f);
}

TEST(BoardSelection, NameFileBothAndDefault) {
  BoardLoadResult r = select_board("", "");
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.board->name, MCC_TEST_EXPECTED_DEFAULT_BOARD);
  r = select_board("langley-vms", "");
  ASSERT_TRUE(r.ok());
  expect_same(r.board->board, kLangleyVms);
  r = select_board("", kBoardsDir + "/examples/example-site.toml");
  ASSERT_TRUE(r.ok()) << r.error_text();
  EXPECT_EQ(r.board->name, "example-hexapod");
  r = select_board("langley-vms", kBoardsDir + "/langley-vms.toml");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(has_error_on(r, "board"));
  r = select_board("cmf", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error_text().find("langley-vms"), std::string::npos) << r.error_text();
}

}  // namespace
}  // namespace mcc::boards

// The replay input CSV: the maneuver output parses back bit-identically, and every kind of bad
// input is rejected with its line and column.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "mcc/maneuvers/maneuvers.hpp"
#include "mcc/replay/input_csv.hpp"

namespace {

using mcc::maneuvers::Sample;
using mcc::replay::InputError;

constexpr float kDt = 0.016f;

std::string csv_of(std::string_view maneuver, float dt) {
  std::vector<Sample> s;
  EXPECT_TRUE(mcc::maneuvers::generate_maneuver(maneuver, dt, s));
  std::string text;
  mcc::replay::append_input_csv(s, text);
  return text;
}

bool same_bits(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

bool same(const Sample& a, const Sample& b) {
  bool eq = same_bits(a.t_s, b.t_s) && a.mode == b.mode && a.input.on_ground == b.input.on_ground &&
            same_bits(a.input.ground_speed_mps, b.input.ground_speed_mps) &&
            same_bits(a.input.w_gust_mps, b.input.w_gust_mps);
  for (int i = 0; i < 3; ++i) {
    eq = eq && same_bits(a.input.accel_mps2(i), b.input.accel_mps2(i)) &&
         same_bits(a.input.omega_radps(i), b.input.omega_radps(i)) &&
         same_bits(a.input.euler_rad(i), b.input.euler_rad(i));
  }
  return eq;
}

TEST(InputCsv, EveryManeuverRoundTripsBitIdentically) {
  for (const std::string_view name : mcc::maneuvers::maneuver_names()) {
    for (const float dt : {0.016f, 0.002f}) {
      std::vector<Sample> generated;
      ASSERT_TRUE(mcc::maneuvers::generate_maneuver(name, dt, generated));
      std::string text;
      mcc::replay::append_input_csv(generated, text);
      std::vector<Sample> parsed;
      InputError err;
      ASSERT_TRUE(mcc::replay::parse_input_csv(text, dt, parsed, err))
          << name << ": " << mcc::replay::describe(err);
      ASSERT_EQ(parsed.size(), generated.size());
      for (std::size_t i = 0; i < parsed.size(); ++i) {
        ASSERT_TRUE(same(parsed[i], generated[i])) << name << " row " << i;
      }
    }
  }
}

TEST(InputCsv, WritesTheExactHeader) {
  const std::string text = csv_of("rest", 0.1f);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust");
}

// A small valid input (rest at 62.5 Hz: header + rows) with one line replaced.
class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string text = csv_of("rest", kDt);
    std::size_t pos = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      lines_.push_back(text.substr(pos, nl - pos));
      pos = nl + 1;
    }
  }
  std::string joined() const {
    std::string s;
    for (const auto& l : lines_)
      s += l + "\n";
    return s;
  }
  // Parses with line `line` (1-based) replaced (the fixture's lines stay as they are); expects
  // the parse to fail.
  InputError rejected(std::size_t line, const std::string& replacement, float dt = kDt) {
    const std::string original = lines_[line - 1];
    lines_[line - 1] = replacement;
    const InputError e = rejected_text(joined(), dt);
    lines_[line - 1] = original;
    return e;
  }
  static InputError rejected_text(const std::string& text, float dt = kDt) {
    std::vector<Sample> out(2);
    InputError err;
    EXPECT_FALSE(mcc::replay::parse_input_csv(text, dt, out, err));
    EXPECT_TRUE(out.empty());
    return err;
  }
  // Row text with field `col` (1-based) replaced.
  std::string row_with(std::size_t line, std::size_t col, const std::string& value) const {
    std::string row = lines_[line - 1];
    std::size_t start = 0;
    for (std::size_t c = 1; c < col; ++c)
      start = row.find(',', start) + 1;
    const std::size_t end = row.find(',', start);
    return row.substr(0, start) + value + (end == std::string::npos ? "" : row.substr(end));
  }
  std::vector<std::string> lines_;
};

void expect_at(const InputError& e, std::size_t line, std::size_t column, const std::string& text) {
  EXPECT_EQ(e.line, line);
  EXPECT_EQ(e.column, column);
  EXPECT_NE(e.message.find(text), std::string::npos) << e.message;
  const std::string d = mcc::replay::describe(e);
  if (line != 0) {
    EXPECT_NE(d.find("line " + std::to_string(line)), std::string::npos) << d;
  }
  if (column != 0) {
    EXPECT_NE(d.find("column " + std::to_string(column)), std::string::npos) << d;
  }
}

TEST_F(BadInput, EmptyInput) {
  expect_at(rejected_text(""), 0, 0, "empty input");
}

TEST_F(BadInput, HeaderOnly) {
  expect_at(rejected_text(lines_[0] + "\n"), 2, 0, "no data rows");
}

TEST_F(BadInput, WrongHeaderName) {
  const InputError e =
      rejected(1, "t,mode,acc_x,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust");
  expect_at(e, 1, 3, "wrong header");
  EXPECT_EQ(mcc::replay::describe(e).substr(0, 22), "line 1, column 3 (ax):");
}

TEST_F(BadInput, WrongHeaderColumnCount) {
  expect_at(rejected(1, lines_[0] + ",brake"), 1, 15, "15 columns");
  expect_at(rejected(1, "t,mode,ax"), 1, 4, "3 columns");
}

TEST_F(BadInput, MissingHeader) {
  lines_.erase(lines_.begin());
  expect_at(rejected_text(joined()), 1, 1, "wrong header");
}

TEST_F(BadInput, RowWithTooFewFields) {
  std::string row = lines_[4];
  row = row.substr(0, row.rfind(','));
  expect_at(rejected(5, row), 5, 14, "13 fields, expected 14");
}

TEST_F(BadInput, RowWithTooManyFields) {
  expect_at(rejected(6, lines_[5] + ",0"), 6, 15, "15 fields, expected 14");
}

TEST_F(BadInput, EmptyLineInTheMiddle) {
  expect_at(rejected(7, ""), 7, 0, "empty line");
}

TEST_F(BadInput, NonNumericValue) {
  expect_at(rejected(8, row_with(8, 3, "abc")), 8, 3, "not a number: \"abc\"");
  expect_at(rejected(8, row_with(8, 7, " 0.1")), 8, 7, "not a number");
  expect_at(rejected(8, row_with(8, 10, "1.5x")), 8, 10, "not a number");
  expect_at(rejected(8, row_with(8, 13, "")), 8, 13, "empty field");
}

TEST_F(BadInput, NonFiniteValue) {
  expect_at(rejected(9, row_with(9, 5, "nan")), 9, 5, "not finite");
  expect_at(rejected(9, row_with(9, 14, "-inf")), 9, 14, "not finite");
  expect_at(rejected(9, row_with(9, 1, "inf")), 9, 1, "not finite");
}

TEST_F(BadInput, ValueOutsideTheFloatRange) {
  expect_at(rejected(10, row_with(10, 6, "1e39")), 10, 6, "float range");
  expect_at(rejected(10, row_with(10, 6, "1e400")), 10, 6, "out of range");
}

TEST_F(BadInput, ModeOutsideOneToThree) {
  for (const char* m : {"0", "4", "-1", "1.0", "x", ""}) {
    expect_at(rejected(11, row_with(11, 2, m)), 11, 2, "mode must be 1 (RESET), 2 (HOLD) or 3");
  }
}

TEST_F(BadInput, OnGroundNotZeroOrOne) {
  for (const char* g : {"2", "0.5", "-1", "yes"}) {
    expect_at(rejected(12, row_with(12, 12, g)), 12, 12, "on_ground must be 0 or 1");
  }
}

TEST_F(BadInput, TimeNotIncreasing) {
  // Line 13 is t = 0.176: going back to 0.1 is rejected there.
  expect_at(rejected(13, row_with(13, 1, "0.1")), 13, 1, "is not greater than the previous t");
}

TEST_F(BadInput, TimeRepeated) {
  const std::string prev_t = lines_[11].substr(0, lines_[11].find(','));
  expect_at(rejected(13, row_with(13, 1, prev_t)), 13, 1, "is not greater than the previous t");
}

TEST_F(BadInput, TimeStepInconsistentWithDt) {
  // Rows are 0.016 s apart: --dt 0.02 is 20 % off, rejected at the first step (line 3).
  expect_at(rejected_text(joined(), 0.02f), 3, 1,
            "differs from --dt 0.0199999996 s by more than 1 %");
  // A single late row (t + 0.0002 s = 1.25 % of dt) is rejected at that row.
  const std::string t14 = lines_[13].substr(0, lines_[13].find(','));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", std::stod(t14) + 0.0002);
  expect_at(rejected(14, row_with(14, 1, buf)), 14, 1, "by more than 1 %");
}

TEST_F(BadInput, TimeStepWithinOnePercentIsAccepted) {
  const std::string t14 = lines_[13].substr(0, lines_[13].find(','));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", std::stod(t14) + 0.00012);  // 0.75 % late, then early
  lines_[13] = row_with(14, 1, buf);
  std::vector<Sample> out;
  InputError err;
  EXPECT_TRUE(mcc::replay::parse_input_csv(joined(), kDt, out, err)) << mcc::replay::describe(err);
}

TEST_F(BadInput, LineEndingsCrLfAndNoFinalNewlineAreAccepted) {
  std::string crlf;
  for (const auto& l : lines_)
    crlf += l + "\r\n";
  std::vector<Sample> a, b;
  InputError err;
  ASSERT_TRUE(mcc::replay::parse_input_csv(crlf, kDt, a, err)) << mcc::replay::describe(err);
  std::string text = joined();
  text.pop_back();
  ASSERT_TRUE(mcc::replay::parse_input_csv(text, kDt, b, err)) << mcc::replay::describe(err);
  EXPECT_EQ(a.size(), lines_.size() - 1);
  EXPECT_EQ(b.size(), lines_.size() - 1);
}

TEST(InputCsv, LongRunsAtHighRateKeepTheirTimeAxis) {
  // t is float: at 57 s and 500 Hz one float ulp of t is 3.8e-6 s = 0.2 % of dt; the check allows
  // the float resolution on top of the 1 %, so a long fine-step run is accepted.
  std::vector<Sample> s;
  ASSERT_TRUE(mcc::maneuvers::generate_maneuver("takeoff", 0.0005f, s));
  std::string text;
  mcc::replay::append_input_csv(s, text);
  std::vector<Sample> parsed;
  InputError err;
  EXPECT_TRUE(mcc::replay::parse_input_csv(text, 0.0005f, parsed, err))
      << mcc::replay::describe(err);
}

}  // namespace

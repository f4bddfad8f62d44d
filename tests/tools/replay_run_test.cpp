// The replay loop, its output table and reports, with the real algorithms.

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "mcc/replay/kinematics_columns.hpp"
#include "mcc/replay/replay_run.hpp"
#include "mcc/replay/run_report.hpp"

namespace {

using mcc::algo::Mode;
using mcc::maneuvers::Sample;
using mcc::replay::CommandColumns;
using mcc::replay::ReplayRunner;
using mcc::replay::StepTable;

constexpr const char* kCommandHeader =
    "t,mode,x,y,z,phi,theta,psi,xd,yd,zd,phid,thetad,psid,xdd,ydd,zdd";

std::vector<Sample> maneuver(std::string_view name, float dt = 0.016f) {
  std::vector<Sample> s;
  EXPECT_TRUE(mcc::maneuvers::generate_maneuver(name, dt, s));
  return s;
}

std::unique_ptr<mcc::algo::MotionCueing> make_algo(int which) {
  if (which == 0)
    return std::make_unique<mcc::algo::OptimalCueing>();
  mcc::algo::NonlinearConfig cfg;
  if (which == 2)
    cfg.presentations = mcc::algo::NonlinearConfig::kAllPresentations;
  return std::make_unique<mcc::algo::NonlinearCueing>(cfg);
}

// Runs samples through an algorithm with the command columns (and optional extra stages).
StepTable replay(mcc::algo::MotionCueing& algo, const std::vector<Sample>& s,
                 std::vector<mcc::replay::OutputStage*> extra = {}) {
  CommandColumns cmd;
  std::vector<mcc::replay::OutputStage*> stages{&cmd};
  stages.insert(stages.end(), extra.begin(), extra.end());
  ReplayRunner r(algo, stages);
  r.prepare(s.size());
  r.run(s);
  return r.table();
}

std::string header_of(const StepTable& t) {
  std::string csv;
  t.append_csv(csv);
  return csv.substr(0, csv.find('\n'));
}

TEST(StepTable, WritesHeaderAndFullFloatPrecision) {
  StepTable t;
  const std::array<std::string_view, 2> a{"a", "b"};
  const std::array<std::string_view, 1> c{"c"};
  EXPECT_EQ(t.add_columns(a), 0u);
  EXPECT_EQ(t.add_columns(c), 2u);
  t.allocate_rows(2);
  t.row(0)[0] = 0.1f;
  t.row(0)[1] = -2.5f;
  t.row(0)[2] = 1.0f;
  t.row(1)[0] = 3.0e-12f;
  t.row(1)[1] = 123456789.0f;
  t.row(1)[2] = -0.0f;
  std::string csv;
  t.append_csv(csv);
  EXPECT_EQ(csv, "a,b,c\n0.100000001,-2.5,1\n2.99999999e-12,123456792,-0\n");
  EXPECT_EQ(t.column_index("c"), 2u);
  EXPECT_FALSE(t.column_index("d").has_value());
}

class BothAlgorithms : public ::testing::TestWithParam<int> {};

TEST_P(BothAlgorithms, RestStaysAtNeutralWithOneRowPerStep) {
  const auto s = maneuver("rest");
  auto algo = make_algo(GetParam());
  const StepTable t = replay(*algo, s);
  EXPECT_EQ(header_of(t), kCommandHeader);
  ASSERT_EQ(t.rows(), s.size());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_EQ(t.at(r, 0), s[r].t_s);
    EXPECT_EQ(t.at(r, 1), static_cast<float>(static_cast<int>(s[r].mode)));
    for (std::size_t c = 2; c < t.columns(); ++c)
      ASSERT_EQ(t.at(r, c), 0.0f) << r << "," << c;
  }
  EXPECT_TRUE(mcc::replay::at_neutral(t, t.rows() - 1));
  EXPECT_TRUE(mcc::replay::mode_transition_warnings(t, 2).empty());
}

TEST_P(BothAlgorithms, TableMatchesTheAlgorithmsCommandAndIsDeterministic) {
  const auto s = maneuver("pitch-doublet");
  auto a1 = make_algo(GetParam());
  auto a2 = make_algo(GetParam());
  const StepTable t1 = replay(*a1, s);
  const StepTable t2 = replay(*a2, s);
  ASSERT_EQ(t1.rows(), t2.rows());
  for (std::size_t r = 0; r < t1.rows(); ++r) {
    for (std::size_t c = 0; c < t1.columns(); ++c) {
      ASSERT_EQ(std::bit_cast<std::uint32_t>(t1.at(r, c)),
                std::bit_cast<std::uint32_t>(t2.at(r, c)));
    }
  }
  // The last row is the algorithm's last command, column by column.
  const auto& cmd = a1->command();
  const std::size_t last = t1.rows() - 1;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(t1.at(last, 2 + k), cmd.position_m(i));
    EXPECT_EQ(t1.at(last, 5 + k), cmd.euler_rad(i));
    EXPECT_EQ(t1.at(last, 8 + k), cmd.velocity_mps(i));
    EXPECT_EQ(t1.at(last, 11 + k), cmd.euler_rate_radps(i));
    EXPECT_EQ(t1.at(last, 14 + k), cmd.accel_mps2(i));
  }
  // The doublet moves the platform: the pitch cue is not zero.
  float peak_theta = 0.0f;
  for (std::size_t r = 0; r < t1.rows(); ++r)
    peak_theta = std::max(peak_theta, std::fabs(t1.at(r, 6)));
  EXPECT_GT(peak_theta, 0.005f);
  EXPECT_EQ(mcc::replay::find_non_finite(t1).row, t1.rows());
}

TEST_P(BothAlgorithms, TheStepLoopDoesNotAllocate) {
  const auto s = maneuver("landing-turbulence");
  auto algo = make_algo(GetParam());
  CommandColumns cmd;
  // With the kinematics stage of mcc-replay (legs, seed limiter, INVPLF) on langley-vms.
  mcc::algo::SeedBrakingLimiter limiter(mcc::boards::limiter_params_of(mcc::boards::kLangleyVms));
  mcc::replay::KinematicsColumns kin(mcc::boards::geometry_of(mcc::boards::kLangleyVms), limiter);
  ReplayRunner r(*algo, {&cmd, &kin});
  r.prepare(s.size());
  {
    mcc::test::ScopedAllocationCount count;
    r.run(s);
    EXPECT_EQ(count.count(), 0u);
  }
  EXPECT_EQ(r.table().rows(), s.size());
}

INSTANTIATE_TEST_SUITE_P(Replay, BothAlgorithms, ::testing::Values(0, 1, 2), [](const auto& p) {
  return std::string(p.param == 0 ? "optimal" : p.param == 1 ? "nonlinear_3" : "nonlinear_all");
});

// A stage another module could add: reads the command and the earlier columns of the row.
class ExtraColumns final : public mcc::replay::OutputStage {
 public:
  static constexpr std::array<std::string_view, 2> kNames{"x_plus_t", "step"};
  std::span<const std::string_view> columns() const noexcept override { return kNames; }
  void step(const mcc::replay::StepContext& ctx, std::span<float> out) noexcept override {
    out[0] = ctx.command.position_m.x() + ctx.row[0];  // row[0] is t
    out[1] = static_cast<float>(ctx.step);
  }
};

TEST(ReplayRunner, OutputStagesAppendColumnsWithoutChangingTheOthers) {
  const auto s = maneuver("surge-step");
  mcc::algo::OptimalCueing a1, a2;
  ExtraColumns extra;
  const StepTable plain = replay(a1, s);
  const StepTable more = replay(a2, s, {&extra});
  EXPECT_EQ(header_of(more), std::string(kCommandHeader) + ",x_plus_t,step");
  ASSERT_EQ(more.rows(), plain.rows());
  for (std::size_t r = 0; r < more.rows(); ++r) {
    for (std::size_t c = 0; c < plain.columns(); ++c)
      ASSERT_EQ(more.at(r, c), plain.at(r, c));
    EXPECT_EQ(more.at(r, 17), plain.at(r, 2) + plain.at(r, 0));
    EXPECT_EQ(more.at(r, 18), static_cast<float>(r));
  }
}

TEST(ReplayRunner, FindsNonFiniteCells) {
  StepTable t;
  const std::array<std::string_view, 2> names{"a", "b"};
  t.add_columns(names);
  t.allocate_rows(3);
  EXPECT_EQ(mcc::replay::find_non_finite(t).row, 3u);
  t.row(2)[1] = std::numeric_limits<float>::quiet_NaN();
  const auto bad = mcc::replay::find_non_finite(t);
  EXPECT_EQ(bad.row, 2u);
  EXPECT_EQ(bad.column, 1u);
}

// Builds a schedule of (mode, seconds) at 62.5 Hz on the surge-step inputs (so that the platform
// moves in OPERATE) and replays it through the optimal algorithm.
StepTable schedule(std::initializer_list<std::pair<Mode, double>> phases) {
  const auto base = maneuver("surge-step");
  std::vector<Sample> s;
  std::size_t k = 0;
  for (const auto& [mode, seconds] : phases) {
    const auto n = static_cast<std::size_t>(std::lround(seconds / 0.016));
    for (std::size_t i = 0; i < n; ++i, ++k) {
      Sample x = base[std::min(k, base.size() - 1)];
      x.t_s = static_cast<float>(static_cast<double>(k) * 0.016);
      x.mode = mode;
      s.push_back(x);
    }
  }
  mcc::algo::OptimalCueing algo;
  return replay(algo, s);
}

std::vector<std::string> warnings(const StepTable& t) {
  return mcc::replay::mode_transition_warnings(t, 2);
}

TEST(ModeTransitions, TheNormalSequenceHasNoWarning) {
  EXPECT_TRUE(warnings(schedule({{Mode::Reset, 1}, {Mode::Hold, 3}, {Mode::Operate, 10}})).empty());
}

TEST(ModeTransitions, StartingOutsideResetIsWarned) {
  const auto w = warnings(schedule({{Mode::Hold, 1}, {Mode::Operate, 1}}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("line 2: the run starts in HOLD"), std::string::npos) << w[0];
}

TEST(ModeTransitions, OperateStraightAfterResetIsWarned) {
  const auto w = warnings(schedule({{Mode::Reset, 1}, {Mode::Operate, 1}}));
  ASSERT_EQ(w.size(), 1u);
  // 1 s of RESET = 63 rows (lines 2..64): OPERATE starts on line 65... 62.5 rounds to 63 rows.
  EXPECT_NE(w[0].find("line 65: OPERATE straight after RESET"), std::string::npos) << w[0];
}

TEST(ModeTransitions, HoldBeforeResetReachedNeutralIsWarned) {
  // 10 s of OPERATE on the surge step moves the platform; 1 s of RESET (RESETC2, ~15 s to
  // neutral) is not enough; 40 s is.
  const auto early = warnings(schedule(
      {{Mode::Reset, 1}, {Mode::Hold, 3}, {Mode::Operate, 10}, {Mode::Reset, 1}, {Mode::Hold, 1}}));
  ASSERT_EQ(early.size(), 1u);
  EXPECT_NE(early[0].find("HOLD before RESET reached neutral"), std::string::npos) << early[0];
  const auto late = warnings(schedule({{Mode::Reset, 1},
                                       {Mode::Hold, 3},
                                       {Mode::Operate, 10},
                                       {Mode::Reset, 40},
                                       {Mode::Hold, 1}}));
  EXPECT_TRUE(late.empty()) << late.front();
}

TEST(ModeTransitions, HoldStraightAfterOperateIsWarned) {
  const auto w =
      warnings(schedule({{Mode::Reset, 1}, {Mode::Hold, 1}, {Mode::Operate, 1}, {Mode::Hold, 1}}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("HOLD straight after OPERATE"), std::string::npos) << w[0];
}

TEST(Summary, ReportsStepsPerModePeaksAndNeutral) {
  const auto s = maneuver("pitch-doublet");
  mcc::algo::OptimalCueing algo;
  const StepTable t = replay(algo, s);
  mcc::replay::SummaryInfo info;
  info.algorithm = "optimal";
  info.dt_s = 0.016f;
  const std::string text = mcc::replay::format_summary(t, info);
  EXPECT_NE(text.find(std::to_string(s.size()) + " steps"), std::string::npos) << text;
  EXPECT_NE(text.find("RESET: 63 steps (1.008 s)"), std::string::npos) << text;
  EXPECT_NE(text.find("HOLD: 187 steps (2.992 s)"), std::string::npos) << text;
  EXPECT_NE(text.find("peak in OPERATE: |x|"), std::string::npos) << text;
  EXPECT_NE(text.find("ended at neutral: no"), std::string::npos) << text;
  const std::string rest = [] {
    const auto r = maneuver("rest");
    mcc::algo::OptimalCueing a;
    return mcc::replay::format_summary(replay(a, r), {"optimal", 0.016f, -1.0, 0});
  }();
  EXPECT_NE(rest.find("ended at neutral: yes"), std::string::npos) << rest;
}

}  // namespace

// The replay's kinematics stage (KinematicsColumns, issue 3): JACKDRVR legs, the seed / envelope
// limiter, INVPLF and RESETC2's braked branch behind the cueing algorithm, on langley-vms.

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "mcc/algo/kinematics/envelope_limiter.hpp"
#include "mcc/algo/kinematics/platform_kinematics.hpp"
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
using mcc::replay::KinematicsColumns;
using mcc::replay::ReplayRunner;
using mcc::replay::StepTable;

const mcc::boards::Board& kBoard = mcc::boards::kLangleyVms;
constexpr std::size_t kL = 17;  // first l column: t, mode and the 15 CommandColumns before it
constexpr std::size_t kR = kL + 6;
constexpr std::size_t kS = kL + 12;
constexpr std::size_t kBrakeCol = kL + 18;

std::vector<Sample> maneuver(std::string_view name) {
  std::vector<Sample> s;
  EXPECT_TRUE(mcc::maneuvers::generate_maneuver(name, kBoard.dt_s, s));
  return s;
}

// The maneuver, then `reset_s` seconds of RESET with the aircraft at rest (t continuing).
std::vector<Sample> with_reset_tail(std::vector<Sample> s, double reset_s) {
  const std::size_t n = s.size();
  const auto extra =
      static_cast<std::size_t>(std::lround(reset_s / static_cast<double>(kBoard.dt_s)));
  for (std::size_t i = 0; i < extra; ++i) {
    Sample x;
    x.t_s = static_cast<float>(static_cast<double>(n + i) * static_cast<double>(kBoard.dt_s));
    x.mode = Mode::Reset;
    s.push_back(x);
  }
  return s;
}

enum class Lim { Seed, Envelope };

std::unique_ptr<mcc::algo::LegLimiter> make_limiter(Lim which) {
  const mcc::algo::LimiterParams lp = mcc::boards::limiter_params_of(kBoard);
  if (which == Lim::Envelope)
    return std::make_unique<mcc::algo::EnvelopeLimiter>(lp);
  return std::make_unique<mcc::algo::SeedBrakingLimiter>(lp);
}

struct Replayed {
  StepTable table;
  mcc::replay::KinematicsStats stats;
};

Replayed replay(const std::vector<Sample>& s, Lim which, bool nonlinear = false,
                const mcc::algo::InvplfParams& ip = {}) {
  std::unique_ptr<mcc::algo::MotionCueing> cueing;
  if (nonlinear) {
    mcc::algo::NonlinearConfig cfg;
    static_cast<mcc::algo::CueingConfig&>(cfg) = mcc::boards::cueing_config_of(kBoard);
    cueing = std::make_unique<mcc::algo::NonlinearCueing>(cfg);
  } else {
    cueing = std::make_unique<mcc::algo::OptimalCueing>(mcc::boards::cueing_config_of(kBoard));
  }
  auto limiter = make_limiter(which);
  CommandColumns cmd;
  KinematicsColumns kin(mcc::boards::geometry_of(kBoard), *limiter, ip);
  ReplayRunner r(*cueing, {&cmd, &kin});
  r.prepare(s.size());
  r.run(s);
  return {r.table(), kin.stats()};
}

std::string header_of(const StepTable& t) {
  std::string csv;
  t.append_csv(csv);
  return csv.substr(0, csv.find('\n'));
}

TEST(KinematicsColumns, HeaderAppendsLegsLimitedLegsPoseAndBrake) {
  const Replayed r = replay(maneuver("rest"), Lim::Seed);
  EXPECT_EQ(header_of(r.table),
            "t,mode,x,y,z,phi,theta,psi,xd,yd,zd,phid,thetad,psid,xdd,ydd,zdd,"
            "l1,l2,l3,l4,l5,l6,r1,r2,r3,r4,r5,r6,sx,sy,sz,sphi,stheta,spsi,brake");
  EXPECT_EQ(r.table.column_index("l1"), kL);
  EXPECT_EQ(r.table.column_index("brake"), kBrakeCol);
}

// At rest the desired pose is zero: LI_j = |A_j - B_j| - LENEUT, computed here in double from
// the board's bearings (JACKDRVR at R = 0, L_SI = I); +1.18e-4 m on langley-vms, whose LENEUT
// 3.2649 is rounded. INVPLF of those legs is the zero pose (RAML = RLI + LENEUT is the true
// length again), and nothing brakes.
TEST(KinematicsColumns, RestGivesTheNeutralLegsAndPose) {
  const Replayed r = replay(maneuver("rest"), Lim::Seed);
  ASSERT_GT(r.table.rows(), 0u);
  for (std::size_t j = 0; j < 6; ++j) {
    double d2 = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = static_cast<double>(kBoard.upper_bearings_s_m[j][i]) -
                       static_cast<double>(kBoard.lower_bearings_i_m[j][i]);
      d2 += d * d;
    }
    const double li = std::sqrt(d2) - static_cast<double>(kBoard.neutral_leg_length_m);
    EXPECT_GT(li, 1.0e-4);  // the rounding of LENEUT is visible
    for (std::size_t row = 0; row < r.table.rows(); ++row) {
      ASSERT_NEAR(r.table.at(row, kL + j), li, 1e-6) << "leg " << j + 1;
      // f(NC2) = 1 + 3.6e-6 (the listing's 3.1416): RLI = LI to 1e-9 m here.
      ASSERT_NEAR(r.table.at(row, kR + j), r.table.at(row, kL + j), 1e-9) << "leg " << j + 1;
    }
  }
  for (std::size_t row = 0; row < r.table.rows(); ++row) {
    for (std::size_t k = 0; k < 6; ++k)
      ASSERT_NEAR(r.table.at(row, kS + k), 0.0, 1e-6) << row << "," << k;
    ASSERT_EQ(r.table.at(row, kBrakeCol), 0.0f);
  }
  EXPECT_EQ(r.stats.invplf_failures, 0u);
  EXPECT_EQ(r.stats.steps, r.table.rows());
}

// The stage is PlatformKinematics behind the cueing command with the documented call order
// (apply_reset_feedback before a RESET step): the same chain written out by hand gives the same
// bits, column for column (l = LI, r = RLI, s = INVPLF pose, brake = FLAG2). Replayed on the braked
// aggressive lift-off followed by RESET, so that the feedback path is exercised.
TEST(KinematicsColumns, MatchesThePlatformKinematicsChainBitForBit) {
  const auto s = with_reset_tail(maneuver("aggressive-liftoff"), 20.0);
  const Replayed r = replay(s, Lim::Seed);
  mcc::algo::OptimalCueing cueing(mcc::boards::cueing_config_of(kBoard));
  mcc::algo::SeedBrakingLimiter limiter(mcc::boards::limiter_params_of(kBoard));
  mcc::algo::PlatformKinematics kin(mcc::boards::geometry_of(kBoard), limiter);
  int feedbacks = 0;
  const auto bits = [](float v) { return std::bit_cast<std::uint32_t>(v); };
  for (std::size_t n = 0; n < s.size(); ++n) {
    if (s[n].mode == Mode::Reset && kin.apply_reset_feedback(cueing))
      ++feedbacks;
    const mcc::algo::KinematicsStep& k = kin.step(cueing.step(s[n].mode, s[n].input));
    for (int j = 0; j < 6; ++j) {
      const auto u = static_cast<std::size_t>(j);
      ASSERT_EQ(bits(r.table.at(n, kL + u)), bits(k.desired_m(j))) << n;
      ASSERT_EQ(bits(r.table.at(n, kR + u)), bits(k.limited.extension_m(j))) << n;
    }
    for (int i = 0; i < 3; ++i) {
      const auto u = static_cast<std::size_t>(i);
      ASSERT_EQ(bits(r.table.at(n, kS + u)), bits(k.limited_pose.position_m(i))) << n;
      ASSERT_EQ(bits(r.table.at(n, kS + 3 + u)), bits(k.limited_pose.euler_rad(i))) << n;
    }
    ASSERT_EQ(r.table.at(n, kBrakeCol), k.limited.brake ? 1.0f : 0.0f) << n;
  }
  EXPECT_EQ(feedbacks, 1);
  EXPECT_EQ(r.stats.reset_feedbacks, 1u);
}

// Section 6 on langley-vms: the optimal algorithm's aggressive lift-off brakes during the
// rotation (VR at 39.28 s, 2.8 s long), the seed's algorithm never releases ("unable to recover
// the motion"); the envelope limiter restrains and returns to the command. Both keep every leg
// inside 0.999 of its limit.
TEST(KinematicsColumns, AggressiveLiftoffBrakesTheSeedLimiterForGoodAndTheEnvelopeOneBriefly) {
  const auto s = maneuver("aggressive-liftoff");
  const Replayed seed = replay(s, Lim::Seed);
  const Replayed env = replay(s, Lim::Envelope);
  const auto fs = mcc::replay::brake_figures(seed.table);
  const auto fe = mcc::replay::brake_figures(env.table);
  EXPECT_GT(fs.first_onset_t_s, 39.2f);
  EXPECT_LT(fs.first_onset_t_s, 42.1f);
  EXPECT_EQ(fs.onsets, 1u);
  EXPECT_EQ(fs.releases, 0u);
  EXPECT_TRUE(fs.ended_braked);
  // Braked from the onset to the end of the run.
  const std::size_t last = seed.table.rows() - 1;
  EXPECT_EQ(fs.braked_steps, static_cast<std::size_t>(std::lround(
                                 (seed.table.at(last, 0) - fs.first_onset_t_s) / kBoard.dt_s)) +
                                 1u);

  EXPECT_GT(fe.braked_steps, 0u);
  EXPECT_GE(fe.releases, 1u);
  EXPECT_FALSE(fe.ended_braked);
  EXPECT_LT(fe.braked_steps, fs.braked_steps);
  // Back on the command at the end of the run: r = l exactly (the envelope's identity).
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_EQ(env.table.at(last, kR + j), env.table.at(last, kL + j)) << j;

  // Column names spelled out: "r" + std::to_string(j) trips GCC 12's -Wrestrict false positive
  // (GCC bug 105329) at -O2.
  static constexpr std::array<const char*, 6> kRColumns = {"r1", "r2", "r3", "r4", "r5", "r6"};
  for (const Replayed* r : {&seed, &env}) {
    for (int j = 1; j <= 6; ++j) {
      const auto u = mcc::replay::leg_use(r->table, kRColumns[static_cast<std::size_t>(j - 1)],
                                          kBoard.extension_limit_m, kBoard.retraction_limit_m);
      EXPECT_LE(u.use, 0.999f * (1.0f + 1e-6f)) << "r" << j;
    }
    EXPECT_EQ(r->stats.invplf_failures, 0u);
    EXPECT_EQ(mcc::replay::find_non_finite(r->table).row, r->table.rows());
  }
  // The desired legs of the optimal cue come close to the stroke (Section 6's "exceeded").
  const auto l3 =
      mcc::replay::leg_use(seed.table, "l3", kBoard.extension_limit_m, kBoard.retraction_limit_m);
  EXPECT_GT(l3.use, 0.9f);
}

// RESETC2's braked branch: a RESET after an OPERATE that ended braked starts the drive to
// neutral from the INVPLF pose (X = SSI(1), ..., PSI = BETAS(3)) and clears FLAG2. The listing
// sets only the positions: the velocities XD..PSID stay those of the last desired command, so
// the first RESET step lands within dt * (|v| + a_lim dt) of the pose of the last OPERATE step
// (a_lim = RESETC2's 0.294 m/s^2 / 0.03491 rad/s^2). Without the feedback the drive would start
// from the last desired states, far outside the arrested pose.
TEST(KinematicsColumns, BrakedOperateThenResetStartsFromTheInvplfPose) {
  const auto op = maneuver("aggressive-liftoff");
  const auto s = with_reset_tail(op, 20.0);
  const Replayed r = replay(s, Lim::Seed);
  const std::size_t first_reset = op.size();
  const std::size_t prev = first_reset - 1;
  ASSERT_EQ(r.table.at(prev, 1), 3.0f);
  ASSERT_EQ(r.table.at(first_reset, 1), 1.0f);
  ASSERT_EQ(r.table.at(prev, kBrakeCol), 1.0f);  // ended braked
  EXPECT_EQ(r.table.at(first_reset, kBrakeCol), 0.0f);
  EXPECT_EQ(r.stats.reset_feedbacks, 1u);
  const auto x = r.table.column_index("x").value();
  const auto phi = r.table.column_index("phi").value();
  double command_vs_pose = 0.0;  // last OPERATE step: desired vs arrested
  const auto xd = r.table.column_index("xd").value();
  const auto phid = r.table.column_index("phid").value();
  const float dt = kBoard.dt_s;
  constexpr float kResetAccel = 0.294f;       // T_ACCLIM (m/s^2)
  constexpr float kResetAngAccel = 0.03491f;  // A_ACCLIM (rad/s^2)
  constexpr float kRounding = 1e-6f;
  for (std::size_t i = 0; i < 3; ++i) {
    const float bound_pos =
        dt * (std::fabs(r.table.at(prev, xd + i)) + kResetAccel * dt) + kRounding;
    const float bound_ang =
        dt * (std::fabs(r.table.at(prev, phid + i)) + kResetAngAccel * dt) + kRounding;
    EXPECT_NEAR(r.table.at(first_reset, x + i), r.table.at(prev, kS + i), bound_pos) << i;
    EXPECT_NEAR(r.table.at(first_reset, phi + i), r.table.at(prev, kS + 3 + i), bound_ang) << i;
    command_vs_pose = std::max(
        {command_vs_pose,
         std::fabs(static_cast<double>(r.table.at(prev, x + i) - r.table.at(prev, kS + i))),
         std::fabs(static_cast<double>(r.table.at(prev, phi + i) - r.table.at(prev, kS + 3 + i)))});
  }
  EXPECT_GT(command_vs_pose, 0.05);  // the check above can fail
  // The RESET steps never brake again, the legs fade in over NC2 (6.4 s) and follow the drive
  // to neutral: after 20 s the limited legs are the desired ones to 1e-6 m.
  const auto f = mcc::replay::brake_figures(r.table);
  EXPECT_EQ(f.reset_clears, 1u);
  EXPECT_FALSE(f.ended_braked);
  const std::size_t last = r.table.rows() - 1;
  for (std::size_t j = 0; j < 6; ++j)
    EXPECT_NEAR(r.table.at(last, kR + j), r.table.at(last, kL + j), 1e-6) << j;
}

// INVPLF failures do not crash or produce NaN: with a pivot threshold that rejects every
// elimination (relative threshold 2 > 1) every solve is Singular; the pose columns keep the
// last good pose (the neutral start) and the failures are counted for the summary.
TEST(KinematicsColumns, FailedInvplfSolvesKeepTheLastGoodPoseAndAreCounted) {
  mcc::algo::InvplfParams ip;
  ip.relative_pivot_threshold = 2.0f;
  const auto s = maneuver("pitch-doublet");
  const Replayed r = replay(s, Lim::Seed, false, ip);
  EXPECT_EQ(r.stats.invplf_failures, s.size());
  EXPECT_EQ(r.stats.invplf_singular, s.size());
  EXPECT_EQ(mcc::replay::find_non_finite(r.table).row, r.table.rows());
  for (std::size_t n = 0; n < r.table.rows(); ++n) {
    for (std::size_t k = 0; k < 6; ++k)
      ASSERT_EQ(r.table.at(n, kS + k), 0.0f);
  }
  // Not converging (no Newton step allowed) is a failure too.
  mcc::algo::InvplfParams none;
  none.max_iterations = 0;
  const Replayed r0 = replay(s, Lim::Envelope, false, none);
  EXPECT_EQ(r0.stats.invplf_failures, s.size());
  EXPECT_EQ(r0.stats.invplf_singular, 0u);

  const mcc::replay::KinematicsSummaryInfo k{"langley-vms", "seed", kBoard.extension_limit_m,
                                             kBoard.retraction_limit_m, r.stats};
  mcc::replay::SummaryInfo info;
  info.algorithm = "optimal";
  info.dt_s = kBoard.dt_s;
  info.kinematics = &k;
  const std::string text = mcc::replay::format_summary(r.table, info);
  EXPECT_NE(text.find("INVPLF: " + std::to_string(s.size()) + " failed solves of " +
                      std::to_string(s.size()) + " (" + std::to_string(s.size()) + " singular"),
            std::string::npos)
      << text;
}

TEST(KinematicsColumns, SummaryReportsLegUseTimeBrakedAndTheEnd) {
  const auto s = maneuver("aggressive-liftoff");
  const Replayed r = replay(s, Lim::Seed);
  const mcc::replay::KinematicsSummaryInfo k{"langley-vms", "seed", kBoard.extension_limit_m,
                                             kBoard.retraction_limit_m, r.stats};
  mcc::replay::SummaryInfo info;
  info.algorithm = "optimal";
  info.dt_s = kBoard.dt_s;
  info.kinematics = &k;
  const std::string text = mcc::replay::format_summary(r.table, info);
  const auto f = mcc::replay::brake_figures(r.table);
  char braked[64];
  std::snprintf(braked, sizeof braked, "braked: %zu steps (%.3f s)", f.braked_steps,
                static_cast<double>(f.braked_steps) * static_cast<double>(kBoard.dt_s));
  EXPECT_NE(text.find("board langley-vms, limiter seed (LLIMH 0.7864 m, LLIML 0.6487 m)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(braked), std::string::npos) << text;
  EXPECT_NE(text.find("ended braked: yes"), std::string::npos) << text;
  for (int j = 1; j <= 6; ++j)
    EXPECT_NE(text.find("leg " + std::to_string(j) + ": r ["), std::string::npos) << text;
  EXPECT_NE(text.find("INVPLF: 0 failed solves"), std::string::npos) << text;
}

TEST(BrakeFigures, CountsOnsetsReleasesAndResetClears) {
  StepTable t;
  const std::array<std::string_view, 3> names{"t", "mode", "brake"};
  t.add_columns(names);
  const std::array<std::array<float, 3>, 8> rows{{{0.0f, 3, 0},
                                                  {1.0f, 3, 1},
                                                  {2.0f, 3, 1},
                                                  {3.0f, 3, 0},
                                                  {4.0f, 3, 1},
                                                  {5.0f, 1, 0},
                                                  {6.0f, 1, 0},
                                                  {7.0f, 3, 1}}};
  t.allocate_rows(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < 3; ++c)
      t.row(r)[c] = rows[r][c];
  const auto f = mcc::replay::brake_figures(t);
  EXPECT_EQ(f.braked_steps, 4u);
  EXPECT_EQ(f.onsets, 3u);
  EXPECT_EQ(f.releases, 1u);
  EXPECT_EQ(f.reset_clears, 1u);
  EXPECT_EQ(f.first_onset_t_s, 1.0f);
  EXPECT_EQ(f.last_release_t_s, 5.0f);
  EXPECT_TRUE(f.ended_braked);
}

// Determinism: two runs give the same bits in every cell, for both limiters.
TEST(KinematicsColumns, IsDeterministic) {
  const auto s = with_reset_tail(maneuver("aggressive-liftoff"), 5.0);
  for (Lim which : {Lim::Seed, Lim::Envelope}) {
    const Replayed a = replay(s, which);
    const Replayed b = replay(s, which);
    for (std::size_t n = 0; n < a.table.rows(); ++n)
      for (std::size_t c = 0; c < a.table.columns(); ++c)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(a.table.at(n, c)),
                  std::bit_cast<std::uint32_t>(b.table.at(n, c)));
  }
}

// The step loop with the kinematics stage does not allocate: legs, both limiters (braking,
// release, arrest), INVPLF and the RESETC2 feedback, for the optimal and the nonlinear algorithm.
class KinematicsNoAlloc : public ::testing::TestWithParam<std::tuple<Lim, bool>> {};

TEST_P(KinematicsNoAlloc, TheStepLoopDoesNotAllocate) {
  const auto [which, nonlinear] = GetParam();
  const auto s = with_reset_tail(maneuver("aggressive-liftoff"), 10.0);
  std::unique_ptr<mcc::algo::MotionCueing> cueing;
  if (nonlinear)
    cueing = std::make_unique<mcc::algo::NonlinearCueing>();
  else
    cueing = std::make_unique<mcc::algo::OptimalCueing>();
  auto limiter = make_limiter(which);
  CommandColumns cmd;
  KinematicsColumns kin(mcc::boards::geometry_of(kBoard), *limiter);
  ReplayRunner r(*cueing, {&cmd, &kin});
  r.prepare(s.size());
  {
    mcc::test::ScopedAllocationCount count;
    r.run(s);
    EXPECT_EQ(count.count(), 0u);
  }
  EXPECT_EQ(kin.stats().steps, s.size());
  if (!nonlinear && which == Lim::Seed) {
    EXPECT_EQ(kin.stats().reset_feedbacks, 1u);  // the feedback path ran inside the count
  }
}

INSTANTIATE_TEST_SUITE_P(Replay, KinematicsNoAlloc,
                         ::testing::Combine(::testing::Values(Lim::Seed, Lim::Envelope),
                                            ::testing::Bool()),
                         [](const auto& p) {
                           return std::string(std::get<0>(p.param) == Lim::Seed ? "seed"
                                                                                : "envelope") +
                                  (std::get<1>(p.param) ? "_nonlinear" : "_optimal");
                         });

}  // namespace

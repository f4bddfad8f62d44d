// End-to-end comparison of the two limiters on Section 6's case: the optimal algorithm on the
// `aggressive-liftoff` maneuver (mcc_maneuvers) on langley-vms, through JACKDRVR legs, each
// limiter and INVPLF (PlatformKinematics), RESETC2 feedback wired as in the drive program.
//
// Section 6: "the braking algorithm arrested the motion, but ... was unable to recover the
// motion". The envelope limiter must restrain the same excursion (legs inside 0.999 of the
// limits, restraint deceleration within ACMAX) and return to exact tracking of the cueing
// command, where the seed's algorithm stays arrested or recovers later. The figures of both
// are printed (and quoted in docs/envelope-limiter.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "mcc/algo/kinematics/envelope_limiter.hpp"
#include "mcc/algo/kinematics/platform_kinematics.hpp"
#include "mcc/algo/kinematics/seed_braking_limiter.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"
#include "mcc/maneuvers/maneuvers.hpp"

namespace mcc::algo {
namespace {

struct Figures {
  int steps = 0;
  double braked_s = 0.0;          // time with brake set
  double first_brake_s = -1.0;    // first brake onset
  double last_brake_s = -1.0;     // last step with brake set
  double recovered_s = -1.0;      // from here on |RLI - LI| < 1e-5 m to the end (-1: never)
  double peak_use = 0.0;          // max |RLI| / limit of its side
  double peak_command_use = 0.0;  // max |LI| / limit of its side (what the cue asked for)
  double max_brake_accel = 0.0;   // max |d2 RLI / dt2| over braked steps (finite diff.)
  double final_error_m = 0.0;     // max |RLI - LI| at the end
};

struct Record {
  std::vector<LegVector> rli;
  std::vector<LegVector> li;
  std::vector<bool> brake;
  void add(const KinematicsStep& k) {
    rli.push_back(k.limited.extension_m);
    li.push_back(k.desired_m);
    brake.push_back(k.limited.brake);
  }
};

Figures figures_of(const Record& rec, const LimiterParams& lp, double dt);

// The optimal algorithm on a maneuver, through legs + `limiter` + INVPLF.
Figures run(LegLimiter& limiter, const std::vector<maneuvers::Sample>& samples,
            const boards::Board& board) {
  OptimalCueing cueing(boards::cueing_config_of(board));
  PlatformKinematics kin(boards::geometry_of(board), limiter);
  Record rec;
  for (const maneuvers::Sample& s : samples) {
    if (s.mode == Mode::Reset)
      kin.apply_reset_feedback(cueing);
    rec.add(kin.step(cueing.step(s.mode, s.input)));
  }
  return figures_of(rec, boards::limiter_params_of(board), static_cast<double>(board.dt_s));
}

// A given desired-pose history through legs + `limiter` + INVPLF.
Figures run_poses(LegLimiter& limiter, const std::vector<PlatformPose>& poses,
                  const boards::Board& board) {
  PlatformKinematics kin(boards::geometry_of(board), limiter);
  Record rec;
  for (const PlatformPose& p : poses)
    rec.add(kin.step(p));
  return figures_of(rec, boards::limiter_params_of(board), static_cast<double>(board.dt_s));
}

Figures figures_of(const Record& rec, const LimiterParams& lp, double dt) {
  const std::vector<LegVector>& rli = rec.rli;
  const std::vector<LegVector>& li = rec.li;
  const std::vector<bool>& brake = rec.brake;
  Figures f;
  f.steps = static_cast<int>(rli.size());
  const double hi = static_cast<double>(lp.stroke.extension_m);
  const double lo = static_cast<double>(lp.stroke.retraction_m);
  for (std::size_t n = 0; n < rli.size(); ++n) {
    const double t = static_cast<double>(n) * dt;
    for (int j = 0; j < 6; ++j) {
      const double r = static_cast<double>(rli[n](j));
      const double c = static_cast<double>(li[n](j));
      f.peak_use = std::max(f.peak_use, r >= 0.0 ? r / hi : -r / lo);
      f.peak_command_use = std::max(f.peak_command_use, c >= 0.0 ? c / hi : -c / lo);
      if (brake[n] && n >= 2) {
        const double a =
            (r - 2.0 * static_cast<double>(rli[n - 1](j)) + static_cast<double>(rli[n - 2](j))) /
            (dt * dt);
        f.max_brake_accel = std::max(f.max_brake_accel, std::fabs(a));
      }
    }
    if (brake[n]) {
      f.braked_s += dt;
      if (f.first_brake_s < 0.0)
        f.first_brake_s = t;
      f.last_brake_s = t;
    }
  }
  // Recovery: the first step after the first brake onset from which the output equals the
  // command (1e-5 m) on every leg up to the end of the run.
  if (f.first_brake_s >= 0.0) {
    std::size_t n = rli.size();
    while (n > 0 && (rli[n - 1] - li[n - 1]).cwiseAbs().maxCoeff() < 1e-5f)
      --n;
    const double t_rec = static_cast<double>(n) * dt;
    if (n < rli.size() && t_rec > f.first_brake_s)
      f.recovered_s = t_rec;
  }
  f.final_error_m = static_cast<double>((rli.back() - li.back()).cwiseAbs().maxCoeff());
  return f;
}

void print(const char* name, const Figures& f) {
  std::printf(
      "%-8s braked %.3f s (first onset %.3f s, last %.3f s), exact tracking from %.3f s "
      "(%s), peak leg use %.4f of the limit (command %.4f), max |accel| braked %.4f m/s^2, "
      "final |RLI-LI| %.4e m\n",
      name, f.braked_s, f.first_brake_s, f.last_brake_s, f.recovered_s,
      f.recovered_s < 0.0 ? "never" : "recovered", f.peak_use, f.peak_command_use,
      f.max_brake_accel, f.final_error_m);
}

TEST(EnvelopeLimiterLiftoff, RecoversWhereTheSeedBrakingStaysArrestedOrIsLater) {
  const boards::Board& board = boards::kLangleyVms;
  std::vector<maneuvers::Sample> samples;
  ASSERT_TRUE(maneuvers::generate_maneuver("aggressive-liftoff", board.dt_s, samples));
  const LimiterParams lp = boards::limiter_params_of(board);

  SeedBrakingLimiter seed_limiter(lp);
  EnvelopeLimiter envelope_limiter(lp);
  const Figures fs = run(seed_limiter, samples, board);
  const Figures fe = run(envelope_limiter, samples, board);
  std::printf("aggressive-liftoff, optimal algorithm, langley-vms, %d steps of %.3f s\n", fs.steps,
              static_cast<double>(board.dt_s));
  print("seed", fs);
  print("envelope", fe);

  // The case must drive the platform into the limiter at all, else the comparison is void:
  // skipped (not passed) until the maneuver does what issue 3 asks of it.
  if (fs.first_brake_s < 0.0 && fe.first_brake_s < 0.0) {
    GTEST_SKIP() << "aggressive-liftoff does not reach the limiters on langley-vms (peak leg "
                    "command "
                 << fe.peak_command_use << " of the limit): no comparison possible";
  }
  // Envelope limiter: inside 0.999 of the limits, restraint within ACMAX (+ float rounding of
  // the finite difference), exact tracking again before the end of the maneuver.
  EXPECT_LE(fe.peak_use, 0.999);
  EXPECT_LE(fe.max_brake_accel, static_cast<double>(lp.brake_decel_mps2) + 1e-6);
  ASSERT_GT(fe.recovered_s, 0.0);
  EXPECT_EQ(fe.final_error_m, 0.0);
  // ... where the seed stays arrested, or recovers later.
  EXPECT_TRUE(fs.recovered_s < 0.0 || fs.recovered_s > fe.recovered_s);
}

// Section 6's mechanism on a given excursion, independent of the maneuver generator: a
// lift-off-like pose (heave up 0.9 m with 0.25 rad of pitch, reached in 1.5 s, held 2 s,
// then washed out to neutral with a 2 s time constant, as a washout filter would), which
// commands legs beyond their stroke. This is a synthetic pose history, not the cueing output.
TEST(EnvelopeLimiterLiftoff, SyntheticExcursionBeyondTheStroke) {
  const boards::Board& board = boards::kLangleyVms;
  const LimiterParams lp = boards::limiter_params_of(board);
  const double dt = board.dt_s;
  std::vector<PlatformPose> poses;
  for (int n = 0; n < static_cast<int>(30.0 / dt); ++n) {
    const double t = n * dt;
    double b = 0.0;
    if (t < 1.5) {
      b = 0.5 * (1.0 - std::cos(3.14159265358979 * t / 1.5));
    } else if (t < 3.5) {
      b = 1.0;
    } else {
      b = std::exp(-(t - 3.5) / 2.0);
    }
    PlatformPose p;
    p.position_m = Vec3(0.0f, 0.0f, static_cast<float>(-0.9 * b));  // Z down: heave up
    p.euler_rad = Vec3(0.0f, static_cast<float>(0.25 * b), 0.0f);
    poses.push_back(p);
  }
  SeedBrakingLimiter seed_limiter(lp);
  EnvelopeLimiter envelope_limiter(lp);
  const Figures fs = run_poses(seed_limiter, poses, board);
  const Figures fe = run_poses(envelope_limiter, poses, board);
  std::printf(
      "synthetic lift-off excursion (heave -0.9 m, pitch 0.25 rad), langley-vms, %d "
      "steps\n",
      fs.steps);
  print("seed", fs);
  print("envelope", fe);
  ASSERT_GT(fe.peak_command_use, 1.0);
  ASSERT_GT(fs.first_brake_s, 0.0);
  ASSERT_GT(fe.first_brake_s, 0.0);
  EXPECT_LE(fe.peak_use, 0.999);
  EXPECT_LE(fe.max_brake_accel, static_cast<double>(lp.brake_decel_mps2) + 1e-6);
  ASSERT_GT(fe.recovered_s, 0.0);
  EXPECT_EQ(fe.final_error_m, 0.0);
  EXPECT_TRUE(fs.recovered_s < 0.0 || fs.recovered_s > fe.recovered_s);
}

}  // namespace
}  // namespace mcc::algo

// Property tests of the envelope limiter (issue 3, "improved limiter"; docs/envelope-limiter.md).
//
// Every property is checked against quantities the test computes itself, in double, from the
// limiter's float outputs: the 0.999 stroke limits, finite-difference accelerations, an
// independent "command inside the envelope" test (with a margin, so that float/double
// rounding cannot make the two disagree), and the continuous bang-bang recovery-time bound.
//
// Trajectories: fixed seeds, a hand-rolled uniform generator (bit-identical on every standard
// library), aggressive segments (large steps, ramps through the limits at up to 5 m/s,
// oscillations of up to twice the stroke, reversals at full speed) separated by calm segments
// inside the envelope so that every recovery can be observed.

#include "mcc/algo/kinematics/envelope_limiter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "alloc_counter.hpp"
#include "mcc/algo/kinematics/envelope_math.hpp"

namespace mcc::algo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Langley VMS values of listing 8.6 (LimiterParams' defaults), spelled out so that a change of
// the defaults cannot silently change what is tested.
LimiterParams langley_params() {
  LimiterParams p;
  p.stroke.extension_m = 0.7864f;   // LLIMH
  p.stroke.retraction_m = 0.6487f;  // LLIML
  p.brake_decel_mps2 = 0.7f;        // ACMAX
  p.dt_s = 0.016f;                  // H
  p.braking_coefficient = 0.99f;    // b0
  p.clamp_fraction = 0.999f;
  return p;
}

// Uniform in [0, 1) from the raw 32-bit output of mt19937 (whose sequence is standardized).
class Uniform {
 public:
  explicit Uniform(std::uint32_t seed) : gen_(seed) {}
  double operator()() { return static_cast<double>(gen_()) / 4294967296.0; }
  double in(double lo, double hi) { return lo + (hi - lo) * (*this)(); }
  int below(int n) { return static_cast<int>((*this)() * n); }

 private:
  std::mt19937 gen_;
};

// Double-precision discrete braking curve (the same formula as envelope_math.hpp, written
// independently): largest v with v*dt + v^2/(2a) <= gap.
double vmax_ref(double gap, double a, double dt) {
  if (gap <= 0.0)
    return 0.0;
  return a * (std::sqrt(dt * dt + 2.0 * gap / a) - dt);
}

// Leg j of a float vector, in double.
double d(const LegVector& v, int j) {
  return static_cast<double>(v(j));
}

struct Limits {
  double hi;  //  0.999 LLIMH
  double lo;  // -0.999 LLIML
};

Limits limits_of(const LimiterParams& p) {
  return {0.999 * static_cast<double>(p.stroke.extension_m),
          -0.999 * static_cast<double>(p.stroke.retraction_m)};
}

// One generated command trajectory: per step the six desired leg extensions LI.
using Trajectory = std::vector<LegVector>;

// Aggressive random command: each leg = a shared signal along a random leg-space direction
// (what a platform motion does) plus an independent signal, per segment one of the kinds
// below. Calm segments glide back inside the envelope and rest there for `calm_s`.
Trajectory aggressive_trajectory(std::uint32_t seed, int steps, double dt, const Limits& lim,
                                 double calm_s) {
  Uniform rng(seed);
  Trajectory out;
  out.reserve(static_cast<std::size_t>(steps));
  const double stroke = lim.hi - lim.lo;
  double level[6] = {0, 0, 0, 0, 0, 0};  // command at the end of the previous segment
  int k = 0;
  while (k < steps) {
    const int kind = rng.below(6);
    double dir[6];
    for (double& d : dir)
      d = rng.in(-1.0, 1.0);
    const double duration = (kind == 5) ? calm_s + rng.in(0.0, 3.0) : rng.in(0.5, 4.0);
    const int n = static_cast<int>(duration / dt);
    double start[6];
    std::copy(level, level + 6, start);
    double target[6];
    for (int j = 0; j < 6; ++j)
      target[j] = rng.in(2.5 * lim.lo, 2.5 * lim.hi);
    const double speed = rng.in(1.0, 5.0);  // m/s
    const double amp = rng.in(0.2, 2.0) * stroke;
    const double freq = rng.in(0.2, 3.0);  // Hz
    double rest[6];
    for (int j = 0; j < 6; ++j)
      rest[j] = rng.in(0.3 * lim.lo, 0.3 * lim.hi);
    for (int i = 0; i < n && k < steps; ++i, ++k) {
      const double t = i * dt;
      LegVector li;
      for (int j = 0; j < 6; ++j) {
        double x = start[j];
        switch (kind) {
          case 0:  // large step (one-sample jump) to beyond the limits, then hold
            x = target[j];
            break;
          case 1: {  // ramp through the limit at `speed`, then hold far beyond
            const double d = target[j] - start[j];
            const double travel = std::min(std::fabs(d), speed * t);
            x = start[j] + std::copysign(travel, d);
            break;
          }
          case 2:  // oscillation, shared direction plus independent phase
            x = start[j] + amp * (0.7 * dir[j] * std::sin(2.0 * kPi * freq * t) +
                                  0.3 * std::sin(2.0 * kPi * freq * t + j));
            break;
          case 3: {  // reversal at full speed: out at `speed` for half the segment, then back
            const double half = 0.5 * duration;
            const double s = t < half ? t : 2.0 * half - t;
            x = start[j] + dir[j] * speed * s;
            break;
          }
          case 4:  // shared ramp along a random direction (a platform translation)
            x = start[j] + dir[j] * speed * t;
            break;
          default: {  // calm: glide into the envelope, then rest inside it
            const double a = 1.0 - std::exp(-t / 0.8);  // smooth, slow enough to be inside
            x = start[j] + (rest[j] - start[j]) * a;
            break;
          }
        }
        li(j) = static_cast<float>(x);
      }
      out.push_back(li);
      if (i == n - 1 || k == steps - 1) {
        for (int j = 0; j < 6; ++j)
          level[j] = static_cast<double>(li(j));
      }
    }
  }
  return out;
}

// The test's own "command inside the envelope" for the step LI(k-1) -> LI(k): inside [L, U]
// by `pos_margin` and slower than `vel_factor` times the double-precision braking curve.
bool command_inside(const LegVector& prev, const LegVector& cur, const Limits& lim, double a_env,
                    double dt, double pos_margin, double vel_factor) {
  for (int j = 0; j < 6; ++j) {
    const double x0 = prev(j);
    const double x1 = cur(j);
    if (x1 > lim.hi - pos_margin || x1 < lim.lo + pos_margin)
      return false;
    const double u = (x1 - x0) / dt;
    if (u > vel_factor * vmax_ref(lim.hi - x0, a_env, dt))
      return false;
    if (u < -vel_factor * vmax_ref(x0 - lim.lo, a_env, dt))
      return false;
  }
  return true;
}

struct RunStats {
  int steps = 0;
  int brake_steps = 0;
  int recoveries_checked = 0;
  int recoveries_late = 0;
  int merge_interruptions = 0;     // brake steps while the test's "inside" holds
  double max_leg_excess_m = -1e9;  // max over legs/steps of RLI - U and L - RLI
  double max_brake_accel = 0.0;    // measured |d2 RLI/dt2| over restraining steps
  double max_brake_accel_reported = 0.0;
  double max_follow_added_accel = 0.0;  // measured |d2(RLI - LI)/dt2| in FOLLOW
  double max_recovery_excess_s = -1e9;  // measured recovery time minus the continuous bound
};

constexpr double kRecoverySlackSteps = 4.0;  // discrete slack on top of the continuous bound

// Runs the limiter over `traj` and checks (a), (b), (c) at every step.
RunStats run_and_check(const Trajectory& traj, const LimiterParams& p) {
  EnvelopeLimiter lim(p);
  const Limits L = limits_of(p);
  const double dt = p.dt_s;
  const double acmax = p.brake_decel_mps2;
  const double a_env = static_cast<double>(p.braking_coefficient) * acmax;
  RunStats st;
  const PlatformPose pose{};

  std::vector<LegVector> rli(traj.size());
  std::vector<bool> brake(traj.size());
  std::vector<bool> follow(traj.size());
  std::vector<std::uint8_t> mask(traj.size());
  std::vector<bool> inside(traj.size());
  // Float rounding of three positions below 1 m in a finite difference: 2 * 2^-25 m / dt^2
  // (the limiter plans with ACMAX minus a guard larger than this, so ACMAX itself must hold).
  const double eps_acc = 1e-9;
  for (std::size_t k = 0; k < traj.size(); ++k) {
    const LimiterOutput& o = lim.step(traj[k], pose, pose);
    rli[k] = o.extension_m;
    brake[k] = o.brake;
    follow[k] = lim.following();
    mask[k] = lim.restrained_legs();
    const LegVector prev = k == 0 ? LegVector::Zero() : traj[k - 1];
    inside[k] = command_inside(prev, traj[k], L, a_env, dt, 1e-4, 0.98);
    ++st.steps;
    if (o.brake)
      ++st.brake_steps;
    for (int j = 0; j < 6; ++j) {
      const double r = rli[k](j);
      st.max_leg_excess_m = std::max({st.max_leg_excess_m, r - L.hi, L.lo - r});
      // (a) never beyond 0.999 of the soft limits (exact, in double).
      EXPECT_LE(r, L.hi) << "leg " << j << " step " << k;
      EXPECT_GE(r, L.lo) << "leg " << j << " step " << k;
    }
    if (!follow[k]) {
      st.max_brake_accel_reported = std::max(
          st.max_brake_accel_reported, static_cast<double>(o.accel_mps2.cwiseAbs().maxCoeff()));
      EXPECT_LE(o.accel_mps2.cwiseAbs().maxCoeff(), acmax) << "step " << k;
    }
    if (k < 2)
      continue;
    // (b), measured from the float RLI in double.
    for (int j = 0; j < 6; ++j) {
      const double v0 = (d(rli[k - 1], j) - d(rli[k - 2], j)) / dt;
      const double v1 = (d(rli[k], j) - d(rli[k - 1], j)) / dt;
      const double acc = (v1 - v0) / dt;
      const bool leg_clipped =
          ((static_cast<unsigned>(mask[k]) >> static_cast<unsigned>(j)) & 1u) != 0u;
      if (!follow[k] || !follow[k - 1]) {
        // RESTRAIN, and the step that leaves it: the whole acceleration of every leg.
        st.max_brake_accel = std::max(st.max_brake_accel, std::fabs(acc));
        EXPECT_LE(std::fabs(acc), acmax + eps_acc) << "leg " << j << " step " << k;
      } else if (leg_clipped) {
        // FOLLOW, leg held to the envelope speed: the clip never decelerates it by more than
        // ACMAX (toward +: velocity >= previous - ACMAX*dt; toward -: mirrored).
        const double decel = v1 > 0.0 ? -acc : (v1 < 0.0 ? acc : std::fabs(acc));
        st.max_brake_accel = std::max(st.max_brake_accel, decel);
        EXPECT_LE(decel, acmax + eps_acc) << "leg " << j << " step " << k;
      } else {
        // FOLLOW: the limiter adds at most ACMAX to the command's own acceleration.
        const double cmd =
            (d(traj[k], j) - 2.0 * d(traj[k - 1], j) + d(traj[k - 2], j)) / (dt * dt);
        st.max_follow_added_accel = std::max(st.max_follow_added_accel, std::fabs(acc - cmd));
        EXPECT_LE(std::fabs(acc - cmd), acmax + eps_acc) << "leg " << j << " step " << k;
      }
    }
  }

  // (c) recovery: an episode starts at the first step k0 whose command step is inside the
  // envelope after one that is not. The limiter enters FOLLOW with e0 = RLI(k0-1) - LI(k0-1),
  // de0 = RLID(k0-1) - u(k0). Bound: the continuous bang-bang time of (e0, de0) at ACMAX, worst
  // leg, plus kRecoverySlackSteps steps. If the command stays inside that long, the output must
  // equal the command (|RLI - LI| < 1e-5, and in fact bit for bit) from then on while inside.
  for (std::size_t k0 = 2; k0 < traj.size(); ++k0) {
    if (!inside[k0] || inside[k0 - 1])
      continue;
    double bound_s = 0.0;
    for (int j = 0; j < 6; ++j) {
      const double e0 = d(rli[k0 - 1], j) - d(traj[k0 - 1], j);
      const double v_out = (d(rli[k0 - 1], j) - d(rli[k0 - 2], j)) / dt;
      const double u = (d(traj[k0], j) - d(traj[k0 - 1], j)) / dt;
      bound_s = std::max(bound_s, envelope::min_time_to_rest_s(e0, v_out - u, acmax));
    }
    const std::size_t deadline =
        k0 + static_cast<std::size_t>(std::ceil(bound_s / dt + kRecoverySlackSteps));
    std::size_t k = k0;
    std::size_t recovered_at = 0;
    bool stayed_inside = true;
    for (; k < traj.size() && k <= deadline + 50; ++k) {
      if (!inside[k]) {
        stayed_inside = false;
        break;
      }
      if (brake[k])
        ++st.merge_interruptions;
      const double err = (rli[k] - traj[k]).cwiseAbs().maxCoeff();
      if (recovered_at == 0 && err < 1e-5)
        recovered_at = k;
    }
    if (!stayed_inside || k <= deadline)
      continue;  // episode too short to judge
    ++st.recoveries_checked;
    const double measured_s = recovered_at == 0 ? 1e9 : static_cast<double>(recovered_at - k0) * dt;
    st.max_recovery_excess_s = std::max(st.max_recovery_excess_s, measured_s - bound_s);
    if (recovered_at == 0 || recovered_at > deadline) {
      ++st.recoveries_late;
    }
    EXPECT_TRUE(recovered_at != 0 && recovered_at <= deadline)
        << "episode at step " << k0 << ": bound " << bound_s << " s, recovered "
        << (recovered_at == 0 ? -1.0 : measured_s) << " s";
    // Once recovered: exact tracking, bit for bit, for as long as the command stays inside.
    if (recovered_at != 0) {
      for (std::size_t m = recovered_at; m < k; ++m) {
        EXPECT_TRUE(rli[m] == traj[m]) << "step " << m;
      }
    }
  }
  return st;
}

TEST(EnvelopeLimiter, PropertiesOverRandomAggressiveCommands) {
  const LimiterParams p = langley_params();
  const Limits L = limits_of(p);
  RunStats total;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const Trajectory traj = aggressive_trajectory(seed, 6000, p.dt_s, L, 12.0);
    const RunStats s = run_and_check(traj, p);
    total.steps += s.steps;
    total.brake_steps += s.brake_steps;
    total.recoveries_checked += s.recoveries_checked;
    total.recoveries_late += s.recoveries_late;
    total.merge_interruptions += s.merge_interruptions;
    total.max_leg_excess_m = std::max(total.max_leg_excess_m, s.max_leg_excess_m);
    total.max_brake_accel = std::max(total.max_brake_accel, s.max_brake_accel);
    total.max_brake_accel_reported =
        std::max(total.max_brake_accel_reported, s.max_brake_accel_reported);
    total.max_follow_added_accel = std::max(total.max_follow_added_accel, s.max_follow_added_accel);
    total.max_recovery_excess_s = std::max(total.max_recovery_excess_s, s.max_recovery_excess_s);
  }
  std::printf(
      "envelope limiter, 40 seeds x 6000 steps: %d steps, %d restraining, %d recoveries checked "
      "(%d late), %d restraining steps inside episodes\n"
      "  max RLI beyond 0.999 limit: %.3e m; max |accel| restraining: %.6f m/s^2 (reported "
      "%.6f); max limiter-added accel following: %.6f m/s^2; max recovery minus continuous "
      "bound: %.4f s\n",
      total.steps, total.brake_steps, total.recoveries_checked, total.recoveries_late,
      total.merge_interruptions, total.max_leg_excess_m, total.max_brake_accel,
      total.max_brake_accel_reported, total.max_follow_added_accel, total.max_recovery_excess_s);
  // The trajectories must actually exercise the limiter, or the properties say nothing.
  EXPECT_GT(total.brake_steps, total.steps / 10);
  EXPECT_GE(total.recoveries_checked, 100);
  // The restraint must really reach the limits (the clamp region), not stop far before.
  EXPECT_GT(total.max_leg_excess_m, -1e-3);
}

// Discrete braking curve (Figure A.2 with the step): v_max solves v*dt + v^2/(2a) = gap, so
// the staircase stop from v_max ends at or before the limit; and it tends to sqrt(2*a*gap).
TEST(EnvelopeLimiter, BrakingCurveSolvesTheDiscreteStoppingDistance) {
  const double a = 0.99 * 0.7;  // b0 * ACMAX
  const double dt = 0.016;
  for (double gap : {1e-6, 1e-4, 0.01, 0.1, 0.5, 1.4}) {
    const double v =
        envelope::braking_curve_speed(static_cast<float>(gap), static_cast<float>(a), 0.016f);
    EXPECT_NEAR(v * dt + v * v / (2.0 * a), gap, 2e-6 * gap + 1e-12) << gap;
    // Staircase stop from v at a*dt per step, position updated with the new velocity.
    double x = v * dt;
    for (double w = v - a * dt; w > 0.0; w -= a * dt)
      x += w * dt;
    EXPECT_LE(x, gap * (1.0 + 1e-6)) << gap;
    EXPECT_NEAR(
        envelope::braking_curve_speed(static_cast<float>(gap), static_cast<float>(a), 1e-6f),
        std::sqrt(2.0 * a * gap), 1e-3 * std::sqrt(2.0 * a * gap) + 1e-6)
        << gap;
  }
  EXPECT_EQ(envelope::braking_curve_speed(0.0f, 0.7f, 0.016f), 0.0f);
  EXPECT_EQ(envelope::braking_curve_speed(-0.1f, 0.7f, 0.016f), 0.0f);
}

// Inside the envelope, far from the limits, the limiter is the identity: RLI == LI bit for bit
// from the first step, brake never set.
TEST(EnvelopeLimiter, IdentityInsideTheEnvelope) {
  const LimiterParams p = langley_params();
  EnvelopeLimiter lim(p);
  Uniform rng(7);
  const PlatformPose pose{};
  double ph[6];
  double fq[6];
  for (int j = 0; j < 6; ++j) {
    ph[j] = rng.in(0.0, 2.0 * kPi);
    fq[j] = rng.in(0.05, 0.4);
  }
  for (int k = 0; k < 20000; ++k) {
    const double t = k * static_cast<double>(p.dt_s);
    LegVector li;
    for (int j = 0; j < 6; ++j) {
      // |LI| <= 0.3 m, |u| <= 0.3 * 2 pi * 0.4 = 0.75 m/s, ramped in from 0 at t = 0.
      const double ramp = std::min(1.0, t / 2.0);
      li(j) = static_cast<float>(ramp * 0.3 * std::sin(2.0 * kPi * fq[j] * t + ph[j]) *
                                 std::cos(0.37 * t + j));
    }
    const LimiterOutput& o = lim.step(li, pose, pose);
    ASSERT_TRUE(o.extension_m == li) << "step " << k;
    ASSERT_FALSE(o.brake) << "step " << k;
    ASSERT_TRUE(lim.tracking());
  }
}

// (d) One common scale: a command identical on all legs (a pure heave of a symmetric
// platform) driven through the limit stays identical on all legs: no twist. With per-leg
// limiting and unequal commands the legs would part; here they must not, to the bit.
TEST(EnvelopeLimiter, CommonScaleKeepsLegsTogether) {
  const LimiterParams p = langley_params();
  EnvelopeLimiter lim(p);
  const PlatformPose pose{};
  int braked = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * static_cast<double>(p.dt_s);
    const float x = static_cast<float>(1.6 * std::sin(2.0 * kPi * 0.3 * t));  // 2x the stroke
    const LimiterOutput& o = lim.step(LegVector::Constant(x), pose, pose);
    if (o.brake)
      ++braked;
    for (int j = 1; j < 6; ++j)
      ASSERT_EQ(o.extension_m(j), o.extension_m(0)) << k;
  }
  EXPECT_GT(braked, 500);
}

// (d) A command along a fixed leg-space direction (a platform translation) stepping to 3x the
// stroke: the restraint moves the platform along that direction and stops it there, every leg
// in the same proportion (the path envelope: the fastest leg brakes at b0*ACMAX, the others in
// proportion), with the leg that limits the path ending at its 0.999 limit.
TEST(EnvelopeLimiter, CommonScaleKeepsTheCueDirection) {
  const LimiterParams p = langley_params();
  EnvelopeLimiter lim(p);
  const PlatformPose pose{};
  LegVector dir;
  dir << 1.0f, 0.8f, -0.6f, 0.5f, -0.9f, 0.3f;
  const LegVector li = 3.0f * dir;
  double max_dev = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const LimiterOutput& o = lim.step(li, pose, pose);
    ASSERT_TRUE(o.brake);
    const LegVector& r = o.extension_m;
    const double scale = d(r, 0) / d(dir, 0);
    for (int j = 1; j < 6; ++j) {
      max_dev = std::max(max_dev, std::fabs(d(r, j) - scale * d(dir, j)));
    }
  }
  EXPECT_LT(max_dev, 1e-5);
  EXPECT_LT(lim.output().velocity_mps.cwiseAbs().maxCoeff(), 1e-6f);
  // Leg 5 (dir -0.9 toward LLIML 0.6487) limits the path: it ends within 1 mm of -0.999 LLIML.
  EXPECT_NEAR(d(lim.output().extension_m, 4), -0.999 * 0.6487, 1e-3);
}

// Zero heap allocations over 10,000 steps of aggressive commands.
TEST(EnvelopeLimiter, NoHeapAllocations) {
  const LimiterParams p = langley_params();
  const Trajectory traj = aggressive_trajectory(3, 10000, p.dt_s, limits_of(p), 12.0);
  EnvelopeLimiter lim(p);
  const PlatformPose pose{};
  float sink = 0.0f;
  {
    mcc::test::ScopedAllocationCount count;
    for (const LegVector& li : traj)
      sink += lim.step(li, pose, pose).extension_m(0);
    EXPECT_EQ(count.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sink));
}

// Same input, bit-identical output.
TEST(EnvelopeLimiter, Deterministic) {
  const LimiterParams p = langley_params();
  const Trajectory traj = aggressive_trajectory(11, 5000, p.dt_s, limits_of(p), 12.0);
  EnvelopeLimiter a(p);
  EnvelopeLimiter b(p);
  const PlatformPose pose{};
  for (const LegVector& li : traj) {
    const LimiterOutput& oa = a.step(li, pose, pose);
    const LimiterOutput& ob = b.step(li, pose, pose);
    ASSERT_TRUE(oa.extension_m == ob.extension_m);
    ASSERT_TRUE(oa.velocity_mps == ob.velocity_mps);
    ASSERT_EQ(oa.brake, ob.brake);
  }
}

// Non-finite commands: the output stays finite and inside the limits (legs brake to rest),
// and tracking resumes once the command is finite and inside again.
TEST(EnvelopeLimiter, NonFiniteCommandsAreHeld) {
  const LimiterParams p = langley_params();
  EnvelopeLimiter lim(p);
  const PlatformPose pose{};
  for (int k = 0; k < 100; ++k) {
    lim.step(LegVector::Constant(0.01f * static_cast<float>(k) * 0.016f), pose, pose);
  }
  LegVector bad = LegVector::Constant(0.1f);
  bad(2) = std::numeric_limits<float>::quiet_NaN();
  bad(4) = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 200; ++k) {
    const LimiterOutput& o = lim.step(bad, pose, pose);
    ASSERT_TRUE(o.extension_m.allFinite());
    ASSERT_TRUE(o.velocity_mps.allFinite());
    ASSERT_TRUE(o.brake);
  }
  const LimiterOutput& o = lim.output();
  EXPECT_LT(o.velocity_mps.cwiseAbs().maxCoeff(), 1e-6f);
  const LegVector hold = o.extension_m;
  for (int k = 0; k < 1000; ++k)
    lim.step(hold, pose, pose);
  EXPECT_TRUE(lim.tracking());
  EXPECT_TRUE(lim.output().extension_m == hold);
}

// RESETC2's braked branch: clear_braking() zeroes the velocities, keeps RLI, and the next
// commands (starting at the INVPLF pose, within its 0.01 m tolerance) merge without a jump.
TEST(EnvelopeLimiter, ClearBrakingMergesFromRest) {
  const LimiterParams p = langley_params();
  EnvelopeLimiter lim(p);
  const PlatformPose pose{};
  for (int k = 0; k < 300; ++k)
    lim.step(LegVector::Constant(2.0f), pose, pose);  // arrested
  ASSERT_TRUE(lim.output().brake);
  const LegVector held = lim.output().extension_m;
  lim.clear_braking();
  EXPECT_FALSE(lim.output().brake);
  EXPECT_TRUE(lim.output().velocity_mps.isZero());
  EXPECT_TRUE(lim.output().extension_m == held);
  // Drive to neutral from 0.01 m off the held extensions, at RESETC2-like speed.
  LegVector li = held - LegVector::Constant(0.01f);
  double max_acc = 0.0;
  bool tracked = false;
  for (int k = 0; k < 2000; ++k) {
    li = (li - LegVector::Constant(0.002f)).cwiseMax(LegVector::Zero());
    const LimiterOutput& o = lim.step(li, pose, pose);
    if (k > 0)
      max_acc = std::max(max_acc, static_cast<double>(o.accel_mps2.cwiseAbs().maxCoeff()));
    tracked = tracked || lim.tracking();
  }
  EXPECT_TRUE(tracked);
  EXPECT_TRUE(lim.output().extension_m == li);
  // 0.002 m per step = 0.125 m/s; the command's own acceleration at the start is 0.125/dt
  // (a ramp), the limiter adds <= ACMAX: nothing larger than the ramp start.
  EXPECT_LT(max_acc, 0.125 / 0.016 + 0.7);
}

}  // namespace
}  // namespace mcc::algo

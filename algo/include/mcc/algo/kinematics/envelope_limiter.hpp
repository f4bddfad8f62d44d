#pragma once
// An improved actuator-extension limiter (`--limiter envelope`), the answer to Section 6's
// request for an algorithm "effective in both restraining large excursions and resuming
// regular simulator motion". Full derivation and proofs: docs/envelope-limiter.md.
//
// Per leg j the output RLI lives in [L, U] = [-0.999 LLIML, 0.999 LLIMH] and its step
// velocity v = (RLI(k+1) - RLI(k))/dt in the envelope box
//     B(r) = [ -v_max(r - L), v_max(U - r) ],   v_max = braking curve at a_env = b0 * ACMAX
// (envelope_math.hpp; the discrete form of Eq. A.1 / Figure A.2). Every step is one of:
//
//  FOLLOW: the command's own step is inside the envelope (at the command's position, ending
//    inside [L, U]) on all six legs. The tracking error e = RLI - LI and its rate de obey a
//    double integrator driven by the limiter's own acceleration, |dde| <= ACMAX: de is
//    steered onto the discrete braking curve toward e = 0 and lands on it exactly (dead-beat
//    finish), so the output is the command plus a decaying offset; with e = de = 0 it is the
//    identity RLI = LI, bit for bit. A leg whose merge step would leave B(RLI) takes the
//    envelope speed instead (brake = true for that step); its deceleration is then at most
//    a_env, because the envelope is invariant.
//  RESTRAIN (brake = true): the command is outside. The velocity the limiter wants,
//    w = u - g*e (command velocity plus a homothetic pursuit of the error), is scaled by ONE
//    factor s in [0, 1] for all legs from the path envelope (the platform, moving along w,
//    can stop with the fastest leg at a_env and the others in proportion): the platform keeps
//    the direction of the cue instead of twisting. The leg velocities move toward s*w by one
//    common fraction so that no leg changes velocity by more than ACMAX*dt, and a last
//    per-leg projection onto B(r) ∩ [v - ACMAX dt, v + ACMAX dt] (never empty: the envelope is
//    invariant) keeps the guarantees exact when the direction of w changes.
//
// Guarantees (docs/envelope-limiter.md): (a) RLI in [L, U] always; (b) in RESTRAIN and on the
// step that leaves it, |RLIDD| <= ACMAX on every leg; a leg held to the envelope in FOLLOW
// decelerates by at most ACMAX; otherwise in FOLLOW the limiter adds at most ACMAX to the
// command's acceleration; all measured on the float RLI (the limiter plans with ACMAX minus a
// rounding guard). (c) once the command is inside the envelope, exact tracking after the
// bang-bang time of the error state, min_time_to_rest_s(e, de, ACMAX) plus a few steps, when
// no leg is held to the envelope during the merge (always observed in the tests, not proven
// when a leg is held); worst case 10.4 s on langley-vms.
//
// NC2 (fade_in_cycles) is not used: the recovery time follows from ACMAX and the error state.
//
// API: EnvelopeLimiter lim(params); lim.step(li, desired_pose, limited_pose) (the poses are not
// used: the limiter works on leg extensions only); lim.clear_braking() for RESETC2.

#include <cstdint>

#include "mcc/algo/kinematics/leg_limiter.hpp"

namespace mcc::algo {

class EnvelopeLimiter final : public LegLimiter {
 public:
  explicit EnvelopeLimiter(const LimiterParams& params) noexcept;

  const LimiterOutput& step(const LegVector& desired_m, const PlatformPose& desired_pose,
                            const PlatformPose& limited_pose) noexcept override;

  // RESETC2's braked branch: the velocities are zeroed, RLI stays, and the next command is
  // merged from rest (the drive to neutral starts from the INVPLF pose of RLI).
  void clear_braking() noexcept override;

  const LimiterOutput& output() const noexcept override { return out_; }

  // Back to the initial state: RLI = RLID = 0 at neutral, tracking.
  void reset() noexcept;

  // Inspection (tests, logging).
  const LimiterParams& params() const noexcept { return p_; }
  float upper_limit_m() const noexcept { return hi_m_; }         //  0.999 * LLIMH
  float lower_limit_m() const noexcept { return lo_m_; }         // -0.999 * LLIML
  float envelope_decel_mps2() const noexcept { return a_env_; }  // b0 * ACMAX
  float common_scale() const noexcept { return scale_; }         // s of the last step (1 if FOLLOW)
  bool tracking() const noexcept { return exact_; }
  bool following() const noexcept {
    return following_;
  }  // last step was FOLLOW  // last step was the identity RLI = LI
  const LegVector& tracking_error_m() const noexcept { return err_; }  // e = RLI - LI
  // Bit j set: leg j was restrained in the last step (all six in RESTRAIN; in FOLLOW the legs
  // whose merge step was clipped to the envelope).
  std::uint8_t restrained_legs() const noexcept { return restrained_; }

 private:
  void restrain(const LegVector& li, const LegVector& u, const LegVector& hi_v,
                const LegVector& lo_v) noexcept;

  LimiterParams p_;
  float hi_m_;   // U
  float lo_m_;   // L
  float a_b_;    // ACMAX: restraint and merge acceleration bound
  float a_env_;  // b0 * ACMAX: deceleration the envelope is planned with
  float dv_;     // ACMAX * dt: largest velocity change per step

  LimiterOutput out_{};                     // RLI, RLID, RLIDD, brake
  LegVector li_prev_ = LegVector::Zero();   // LI of the previous step
  LegVector err_ = LegVector::Zero();       // e  = RLI - LI
  LegVector err_rate_ = LegVector::Zero();  // de = RLID - u (valid while following)
  bool following_ = true;
  bool exact_ = true;
  std::uint8_t restrained_ = 0;
  float scale_ = 1.0f;
};

}  // namespace mcc::algo

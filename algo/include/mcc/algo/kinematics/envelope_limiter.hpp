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
//  FOLLOW (brake = false). The tracking error e = RLI - LI and its rate de obey a double
//    integrator driven by the limiter's own acceleration, bounded by ACMAX: de is steered onto
//    the discrete braking curve toward e = 0 and lands on it exactly (dead-beat finish), so
//    the output is the command plus a decaying offset. With e = de = 0 it is the identity:
//    RLI = LI, bit for bit. Taken when the command's own step is inside the envelope (at the
//    command's position) and the resulting output step is inside B(RLI) for all six legs.
//  RESTRAIN (brake = true). Otherwise. The velocity the follow law wants, w = u + de*, is
//    scaled by ONE factor s in [0, 1] for all legs so that s*w is in the envelope of every leg
//    (the platform keeps the direction of the cue instead of twisting), the leg velocities
//    then move toward s*w by one common fraction so that no leg changes velocity by more
//    than ACMAX*dt, and a last per-leg projection onto B(r) ∩ [v - ACMAX dt, v + ACMAX dt]
//    (never empty: the envelope is invariant) keeps the guarantees exact.
//
// Guarantees (docs/envelope-limiter.md): (a) RLI in [L, U] always; (b) while restraining, and
// on the step that ends a restraint, |RLIDD| <= ACMAX (plus float rounding); in FOLLOW the
// limiter adds at most ACMAX to the command's acceleration; (c) once the command is inside
// the envelope, exact tracking after the bang-bang time of the error state (continuous bound
// min_time_to_rest_s(e, de, ACMAX) plus a few steps), unless the command's own motion along
// the envelope edge blocks the merge (stated in the doc, counted in the tests).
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

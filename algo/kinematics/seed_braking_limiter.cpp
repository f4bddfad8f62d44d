#include "mcc/algo/kinematics/seed_braking_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace mcc::algo {

namespace {

// FORTRAN SIGN(1., B): +1 for B >= 0 (FORTRAN 77 semantics; -0.0 counts as >= 0), else -1.
inline float fortran_sign_one(float b) noexcept {
  return b >= 0.0f ? 1.0f : -1.0f;
}

// The pose's six degrees of freedom in the listing's order X, Y, Z, PHI, THE, PSI.
inline float dof(const PlatformPose& p, int i) noexcept {
  return i < 3 ? p.position_m(i) : p.euler_rad(i - 3);
}

}  // namespace

SeedBrakingLimiter::SeedBrakingLimiter(const LimiterParams& params) noexcept
    : p_(params),
      // BRAKE = ABS(RLID)**2 - 1.98*ACMAX*LAVAIL, evaluated left to right: (1.98*ACMAX)*LAVAIL.
      two_b0_acmax_(2.0f * params.braking_coefficient * params.brake_decel_mps2),
      lim_hi_(params.clamp_fraction * params.stroke.extension_m),
      lim_lo_(-(params.clamp_fraction * params.stroke.retraction_m)) {
  reset();
}

void SeedBrakingLimiter::reset() noexcept {
  // DATA RLI/6*0./, FLAG/6*0/, FLAG2/0/, IT2/400/, NC2/400/, SUMFLAG/0/,
  //      RLID/6*0./, RLIDD/6*0./, RLIO/6*0./, RLIDO/6*0./
  out_ = LimiterOutput{};
  rlio_.setZero();
  rlido_.setZero();
  ratio_.setZero();
  flag_.fill(0);
  lavail_.fill(0.0f);
  sumflag_ = 0;
  it2_ = p_.fade_in_cycles;  // IT2/400/ = NC2: f = f(NC2), i.e. normal tracking
  flag2_ = false;
}

void SeedBrakingLimiter::clear_braking() noexcept {
  // RESETC2: IF (FLAG2.EQ.1) THEN ... RLID(IJ)=0., RLIDO(IJ)=0., IT2=0, FLAG2=0
  out_.velocity_mps.setZero();
  rlido_.setZero();
  it2_ = 0;
  flag2_ = false;
  out_.brake = false;
}

const LimiterOutput& SeedBrakingLimiter::step(const LegVector& li, const PlatformPose& desired_pose,
                                              const PlatformPose& limited_pose) noexcept {
  LegVector& rli = out_.extension_m;
  LegVector& rlid = out_.velocity_mps;
  LegVector& rlidd = out_.accel_mps2;
  const float h = p_.dt_s;
  const float acmax = p_.brake_decel_mps2;

  // 1. Brake onset (Eq. A.1).
  for (int j = 0; j < 6; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (flag_[uj] == 1)
      continue;  // IF(FLAG(JACK).EQ.1) GOTO 5
    // Quirk: the limit is chosen by the side of the current position, not by the direction
    // of motion (a leg above neutral moving down is tested against LLIMH + RLI).
    const float limit = rli(j) > 0.0f ? p_.stroke.extension_m : p_.stroke.retraction_m;
    const float lavail = limit - rli(j) * fortran_sign_one(rlid(j));
    lavail_[uj] = lavail;
    const float brake = std::abs(rlid(j)) * std::abs(rlid(j)) - two_b0_acmax_ * lavail;
    if (brake < 0.0f)
      continue;
    flag_[uj] = 1;
    const float vlead = rlid(j);
    flag2_ = true;
    for (int k = 0; k < 6; ++k) {
      // RATIO(JK) = ABS(RLID(JK)/VLEAD). VLEAD = 0 needs LAVAIL <= 0, which the final clamp
      // makes unreachable for positive limits; the guard only keeps a corrupted state finite.
      ratio_(k) = flag_[static_cast<std::size_t>(k)] == 0
                      ? (vlead != 0.0f ? std::abs(rlid(k) / vlead) : 1.0f)
                      : 1.0f;
    }
  }
  int sumflag = 0;
  for (const std::uint8_t f : flag_)
    sumflag += f;
  sumflag_ = sumflag;

  // 2. Release test: |desired| - |actual| per degree of freedom (X..PSI vs SSI, BETAS).
  float dmax = 0.0f;
  float dmin = 0.0f;
  for (int i = 0; i < 6; ++i) {
    const float d = std::abs(dof(desired_pose, i)) - std::abs(dof(limited_pose, i));
    dmax = i == 0 ? d : std::max(dmax, d);  // DMAX = MAX(DXX, DYY, DZZ, DPHI, DTHE, DPSI)
    dmin = i == 0 ? d : std::min(dmin, d);  // DMIN = MIN(...)
  }
  const bool release = dmax <= seed::kReleaseMaxExcess && dmin <= seed::kReleaseMinMargin;

  // 3. Per-leg update (labels 20 / 30 / 50 / 60 / 70 of the listing).
  if (sumflag_ != 0) {
    for (int j = 0; j < 6; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (flag_[uj] == 1) {
        // The braked legs decelerate at ACMAX.
        rlidd(j) = -acmax * fortran_sign_one(rlid(j));
        rlid(j) = rlid(j) + rlidd(j) * h;
      } else if (std::abs(rlid(j)) > seed::kLeadVelocityThresholdMps) {  // label 20
        // The others in proportion to their velocity, so that all stop together.
        rlidd(j) = -acmax * fortran_sign_one(rlid(j)) * ratio_(j);
        rlid(j) = rlid(j) + rlidd(j) * h;
      }
      if (std::abs(rlid(j)) > acmax * h) {  // label 30
        rli(j) = rli(j) + rlid(j) * h;
      } else {
        rlid(j) = 0.0f;
        flag_[uj] = 0;
      }
    }
  } else if (!flag2_ || release) {  // label 50: not arrested (or released now)
    // With SUMFLAG = 0 every leg takes label 50, the first one resets FLAG2 and IT2, and IT2
    // advances after the sixth: the fade-in factor is the same for all legs in a step.
    if (flag2_) {
      flag2_ = false;
      it2_ = 0;
    }
    // label 60: Eq. (A.2) with f = 1 - COS(3.1416/2.*IT2/NC2); not rate limited.
    const float arg = seed::kBrakingSeedPi / 2.0f * static_cast<float>(it2_) /
                      static_cast<float>(p_.fade_in_cycles);
    const float f = 1.0f - std::cos(arg);
    for (int j = 0; j < 6; ++j) {
      // A non-finite desired extension holds the leg (a guard the listing does not have).
      const float lij = std::isfinite(li(j)) ? li(j) : rli(j);
      rli(j) = rli(j) + f * (lij - rli(j));
    }
    if (it2_ < p_.fade_in_cycles)
      ++it2_;
  }
  // else: FLAG2 = 1, all legs stopped, release test failed (ID = 1): arrested (GOTO 70).

  // 4. Final clamp (a hard stop) and the velocity / acceleration bookkeeping.
  for (int j = 0; j < 6; ++j) {
    rli(j) = std::min(lim_hi_, std::max(lim_lo_, rli(j)));
    rlid(j) = (rli(j) - rlio_(j)) / h;
    rlidd(j) = (rlid(j) - rlido_(j)) / h;
    rlio_(j) = rli(j);
    rlido_(j) = rlid(j);
  }
  out_.brake = flag2_;
  return out_;
}

}  // namespace mcc::algo

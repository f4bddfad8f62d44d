#pragma once
// The seed's actuator-extension limiting ("JACK EXTENSION LIMITING" of JACKDRVR, listing 8.6;
// Appendix A, Figures A.1-A.2), ported as listed, quirks included.
//
// Per step, with H = DT and the state of matrix1c.com:
//  1. Brake onset (Eq. A.1), for every leg not yet braked (FLAG(j) = 0):
//       LAVAIL   = (RLI > 0 ? LLIMH : LLIML) - RLI * SIGN(1, RLID)
//       BRAKE(j) = RLID^2 - 1.98 * ACMAX * LAVAIL        (1.98 = 2 * b0, b0 = 0.99)
//     BRAKE >= 0 sets FLAG(j) = 1 and FLAG2 = 1; leg j becomes the lead (VLEAD = RLID(j)) and
//     every unbraked leg k gets RATIO(k) = |RLID(k) / VLEAD|.
//  2. SUMFLAG = number of braked legs. Release test:
//       D = |desired pose| - |INVPLF pose| per degree of freedom (m and rad mixed),
//       release (ID = 0) when max D <= 1e-5 and min D <= -0.01.
//  3. Per leg: a braked leg decelerates at ACMAX, the others (while any leg is braked and
//     |RLID| > 0.001) at ACMAX * RATIO; a leg whose |RLID| falls to ACMAX*H stops
//     (RLID = 0, FLAG = 0). With no leg braked: if FLAG2 = 1 the legs hold until the release
//     test passes (then FLAG2 = 0, IT2 = 0); otherwise the fade-in of Eq. (A.2)
//       RLI += (1 - COS(3.1416/2 * IT2/NC2)) * (LI - RLI),   IT2 -> NC2 by one per step.
//  4. Clamp RLI to [-0.999 LLIML, 0.999 LLIMH]; RLID, RLIDD by backward differences.
//
// Quirks kept (docs/kinematics.md): LAVAIL takes the limit on the side of the current
// position, not of the direction of motion; the clamp is a hard stop (no deceleration
// bound); the fade-in is not rate limited; f(NC2) = 1 + 3.6e-6 with the listing's 3.1416, so
// in normal operation RLI = LI + 3.6e-6 (LI - RLI_previous); the release test mixes metres and
// radians; while FLAG2 = 1 and every leg has stopped, the platform stays arrested until the
// cueing command falls inside the arrested pose in every degree of freedom (Section 6:
// "unable to recover the motion").
//
// API:  SeedBrakingLimiter lim(params);  lim.step(li, desired_pose, invplf_pose).brake == FLAG2
//       lim.clear_braking();   // RESETC2's braked branch (see PlatformKinematics)

#include <array>
#include <cstdint>

#include "mcc/algo/kinematics/leg_limiter.hpp"

namespace mcc::algo {

namespace seed {
// Listing constants of the limiting code that are not board data.
inline constexpr float kBrakingSeedPi = 3.1416f;            // "3.1416" in COS(3.1416/2.*IT2/NC2)
inline constexpr float kLeadVelocityThresholdMps = 0.001f;  // ABS(RLID) .GT. 0.001
inline constexpr float kReleaseMaxExcess = 1.e-5f;          // DMAX .LE. 1.E-5 (m or rad)
inline constexpr float kReleaseMinMargin = -0.01f;          // DMIN .LE. -0.01 (m or rad)
}  // namespace seed

class SeedBrakingLimiter final : public LegLimiter {
 public:
  // `params.fade_in_cycles` is NC2 at params.dt_s (400 at 0.016 s). IT2 starts at NC2, as the
  // listing's DATA IT2/400/ with NC2/400/: normal tracking from the first step.
  explicit SeedBrakingLimiter(const LimiterParams& params) noexcept;

  const LimiterOutput& step(const LegVector& desired_m, const PlatformPose& desired_pose,
                            const PlatformPose& limited_pose) noexcept override;

  // RESETC2's braked branch: RLID = RLIDO = 0, IT2 = 0, FLAG2 = 0. RLI, FLAG(6) and RLIDD are
  // left as the listing leaves them.
  void clear_braking() noexcept override;

  const LimiterOutput& output() const noexcept override { return out_; }

  // Back to the DATA state of JACKDRVR (all zero, IT2 = NC2).
  void reset() noexcept;

  // Inspection (tests, logging): the listing's state by name.
  const LimiterParams& params() const noexcept { return p_; }
  bool leg_braked(int j) const noexcept { return flag_[static_cast<std::size_t>(j)] != 0; }  // FLAG
  int braked_leg_count() const noexcept { return sumflag_; }  // SUMFLAG
  int fade_in_index() const noexcept { return it2_; }         // IT2
  float available_length_m(int j) const noexcept {            // LAVAIL
    return lavail_[static_cast<std::size_t>(j)];
  }
  float braking_ratio(int j) const noexcept { return ratio_(j); }  // RATIO

 private:
  LimiterParams p_;
  float two_b0_acmax_;  // 1.98 * ACMAX
  float lim_hi_;        // 0.999 * LLIMH
  float lim_lo_;        // -0.999 * LLIML

  LimiterOutput out_{};                  // RLI, RLID, RLIDD, FLAG2
  LegVector rlio_ = LegVector::Zero();   // RLIO
  LegVector rlido_ = LegVector::Zero();  // RLIDO
  LegVector ratio_ = LegVector::Zero();  // RATIO
  std::array<std::uint8_t, 6> flag_{};   // FLAG
  std::array<float, 6> lavail_{};        // LAVAIL of the last onset test, per leg (diagnostic)
  int sumflag_ = 0;                      // SUMFLAG
  int it2_ = 0;                          // IT2
  bool flag2_ = false;                   // FLAG2
};

}  // namespace mcc::algo

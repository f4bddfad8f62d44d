#pragma once
// OFIL3 (listing 8.13, Figure 3.3): the eight optimal filters of Figure 3.1, all in the
// inertial frame, fed by the scaled inputs A2N (inertial acceleration) and BADN (Euler rates).
//
//   block C1  6th order  PHIAD   (BADN(1)) -> PHISD rotational   BSDR(1)
//   block C2  6th order  A2N(2)            -> PHISD tilt         BSDT(1)
//   block C3  6th order  A2N(2)            -> AYSI               ASI(2)
//   block C4  6th order  THETAAD (BADN(2)) -> THETASD rotational BSDR(2)
//   block C5  6th order  A2N(1)            -> THETASD tilt       BSDT(2)
//   block C6  6th order  A2N(1)            -> AXSI               ASI(1)
//   block C7  4th order  PSIAD   (BADN(3)) -> PSISD              BSDR(3)
//   block C8  4th order  A2N(3)            -> AZSI               ASI(3)
//
// Listing errata handled here (see the report / docs/errata.md):
//  - blocks C2 and C3 print P2N6 / P4N6 instead of R2N6 / R4N6 in their first-stage E1, F1,
//    G1 lines; every other line of the blocks (and the output line) uses R2N6 / R4N6, which
//    is what Eq. (3.2) requires. We use R2N6 / R4N6 throughout. (P4N6 = R4N6, so C3 is
//    unchanged; in C2, P2N6 = -R2N6 would give the roll-tilt numerator a spurious s^0 term,
//    i.e. a steady tilt rate under a sustained sway acceleration.)
//  - block C1 and the routine header carry a stray leading "C" on real code lines, and
//    "C2 (1) =DT*" starts in column 1, where fixed-form FORTRAN would read a comment: all of
//    it is code (the block is not complete without it).

#include "mcc/algo/optimal/optimal_params.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo::optimal {

// The outputs of OFIL3.
struct FilterOutputs {
  Vec2 tilt_rate_radps = Vec2::Zero();        // BSDT(1..2): tilt-coordination rates
  Vec3 rotational_rate_radps = Vec3::Zero();  // BSDR(1..3): rotational Euler rates
  Vec3 accel_mps2 = Vec3::Zero();             // ASI(1..3): platform acceleration cue
};

class FilterBank {
 public:
  // RESET: X1O..X6O = 0, A2NO = 0, BADNO = 0.
  void reset() noexcept {
    roll_rate_.reset();
    sway_to_roll_tilt_.reset();
    sway_accel_.reset();
    pitch_rate_.reset();
    surge_to_pitch_tilt_.reset();
    surge_accel_.reset();
    yaw_rate_.reset();
    heave_accel_.reset();
    accel_old_ = Vec3::Zero();
    rates_old_ = Vec3::Zero();
  }

  // One OFIL3 call: advances all eight filters from the old inputs (A2NO, BADNO) to the new
  // ones (A2N, BADN), then moves the old inputs on.
  const FilterOutputs& step(const Vec3& a2n, const Vec3& badn, float dt) noexcept {
    out_.rotational_rate_radps.x() = roll_rate_.step(rates_old_.x(), badn.x(), dt);     // C1
    out_.tilt_rate_radps.x() = sway_to_roll_tilt_.step(accel_old_.y(), a2n.y(), dt);    // C2
    out_.accel_mps2.y() = sway_accel_.step(accel_old_.y(), a2n.y(), dt);                // C3
    out_.rotational_rate_radps.y() = pitch_rate_.step(rates_old_.y(), badn.y(), dt);    // C4
    out_.tilt_rate_radps.y() = surge_to_pitch_tilt_.step(accel_old_.x(), a2n.x(), dt);  // C5
    out_.accel_mps2.x() = surge_accel_.step(accel_old_.x(), a2n.x(), dt);               // C6
    out_.rotational_rate_radps.z() = yaw_rate_.step(rates_old_.z(), badn.z(), dt);      // C7
    out_.accel_mps2.z() = heave_accel_.step(accel_old_.z(), a2n.z(), dt);               // C8
    accel_old_ = a2n;                                                                   // A2NO
    rates_old_ = badn;                                                                  // BADNO
    return out_;
  }

  const FilterOutputs& outputs() const noexcept { return out_; }

 private:
  ObservableCanonicalFilter<6> roll_rate_{kRollRateFilter};
  ObservableCanonicalFilter<6> sway_to_roll_tilt_{kSwayToRollTiltFilter};
  ObservableCanonicalFilter<6> sway_accel_{kSwayAccelFilter};
  ObservableCanonicalFilter<6> pitch_rate_{kPitchRateFilter};
  ObservableCanonicalFilter<6> surge_to_pitch_tilt_{kSurgeToPitchTiltFilter};
  ObservableCanonicalFilter<6> surge_accel_{kSurgeAccelFilter};
  ObservableCanonicalFilter<4> yaw_rate_{kYawRateFilter};
  ObservableCanonicalFilter<4> heave_accel_{kHeaveAccelFilter};
  Vec3 accel_old_ = Vec3::Zero();  // A2NO
  Vec3 rates_old_ = Vec3::Zero();  // BADNO
  FilterOutputs out_;
};

}  // namespace mcc::algo::optimal

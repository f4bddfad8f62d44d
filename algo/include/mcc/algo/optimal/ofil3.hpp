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

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "mcc/algo/optimal/optimal_params.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo::optimal {

// The outputs of OFIL3.
struct FilterOutputs {
  Vec2 tilt_rate_radps = Vec2::Zero();        // BSDT(1..2): tilt-coordination rates
  Vec3 rotational_rate_radps = Vec3::Zero();  // BSDR(1..3): rotational Euler rates
  Vec3 accel_mps2 = Vec3::Zero();             // ASI(1..3): platform acceleration cue
};

// The eight blocks side by side: one SIMD lane per block (C1..C8 in lanes 0..7), six rows
// of state. The 4th-order blocks C7, C8 are padded with two rows whose coefficients are zero,
// so their states stay exactly zero and the extra "+ 0" terms leave every value unchanged:
// each lane computes the same floating-point operations, in the same order, as its block of
// the listing (and as ObservableCanonicalFilter<N>; the tests compare the two bit for bit).
class FilterBank {
 public:
  using Lanes = Eigen::Array<float, 8, 1>;
  static constexpr std::size_t kRows = 6;

  FilterBank() noexcept {
    set_lane(0, kRollRateFilter);          // C1
    set_lane(1, kSwayToRollTiltFilter);    // C2
    set_lane(2, kSwayAccelFilter);         // C3
    set_lane(3, kPitchRateFilter);         // C4
    set_lane(4, kSurgeToPitchTiltFilter);  // C5
    set_lane(5, kSurgeAccelFilter);        // C6
    set_lane(6, kYawRateFilter);           // C7
    set_lane(7, kHeaveAccelFilter);        // C8
    reset();
  }

  // RESET: X1O..X6O = 0, A2NO = 0, BADNO = 0.
  void reset() noexcept {
    for (Lanes& x : x_)
      x.setZero();
    u_old_.setZero();
  }

  // One OFIL3 call: advances all eight filters from the old inputs (A2NO, BADNO) to the new
  // ones (A2N, BADN), then moves the old inputs on.
  const FilterOutputs& step(const Vec3& a2n, const Vec3& badn, float dt) noexcept {
    Lanes u;
    u << badn.x(), a2n.y(), a2n.y(), badn.y(), a2n.x(), a2n.x(), badn.z(), a2n.z();

    // Stage 1 (B1, C1, ..., G1): old state, old input.
    std::array<Lanes, kRows> k1;
    for (std::size_t i = 0; i + 1 < kRows; ++i) {
      k1[i] = dt * (-(a_[i] * x_[0]) + x_[i + 1] + b_[i] * u_old_);
    }
    k1[kRows - 1] = dt * (-(a_[kRows - 1] * x_[0]) + b_[kRows - 1] * u_old_);

    // Stage 2 (B2, ..., G2): old state + stage 1, new input; then XX1.. = XO + (k1+k2)/2.
    // Row i reads x_[i+1] before it is updated, so the update can be done in place.
    const Lanes x0_pred = x_[0] + k1[0];  // X1O + B1
    for (std::size_t i = 0; i + 1 < kRows; ++i) {
      const Lanes k2 = dt * (-(a_[i] * x0_pred) + x_[i + 1] + k1[i + 1] + b_[i] * u);
      x_[i] = x_[i] + 0.5f * (k1[i] + k2);
    }
    const Lanes k2_last = dt * (-(a_[kRows - 1] * x0_pred) + b_[kRows - 1] * u);
    x_[kRows - 1] = x_[kRows - 1] + 0.5f * (k1[kRows - 1] + k2_last);

    // Outputs: y = XX1 + b_n * input (BSDT, BSDR, ASI lines of OFIL3).
    const Lanes y = x_[0] + bn_ * u;
    out_.rotational_rate_radps << y(0), y(3), y(6);
    out_.tilt_rate_radps << y(1), y(4);
    out_.accel_mps2 << y(5), y(2), y(7);
    u_old_ = u;  // A2NO = A2N, BADNO = BADN
    return out_;
  }

  const FilterOutputs& outputs() const noexcept { return out_; }

 private:
  template <std::size_t N>
  void set_lane(Eigen::Index lane, const TransferFunction<N>& w) noexcept {
    static_assert(N <= kRows);
    const std::array<float, N> b = input_vector(w);
    for (std::size_t i = 0; i < kRows; ++i) {
      a_[i](lane) = i < N ? w.den[i] : 0.0f;
      b_[i](lane) = i < N ? b[i] : 0.0f;
    }
    bn_(lane) = w.feedthrough();
  }

  std::array<Lanes, kRows> a_;  // a_{n-1}..a_0 per lane (R1D5.., P1D5.., Y1D3.., H1D3..)
  std::array<Lanes, kRows> b_;  // B of Eq. (3.2) per lane (R1N5-R1D5*R1N6, ...)
  Lanes bn_;                    // b_n per lane (R1N6, R2N6, R4N6, P1N6, P2N6, P4N6, Y1N4, H1N4)
  std::array<Lanes, kRows> x_;  // X1O..X6O per lane (XX1..X6 after a step)
  Lanes u_old_;                 // per lane: BADNO(1), A2NO(2), A2NO(2), BADNO(2), A2NO(1), ...
  FilterOutputs out_;
};

}  // namespace mcc::algo::optimal

#pragma once
// Augmented turbulence cue (Section 2.6, Figure 2.10, Eq. 2.8): a secondary heave
// acceleration driven only by the vertical gust w_G, added to the scaled heave input
// (A2N(3) = A2N(3) + GT*ACZT in WASHOPT3 / NEWOPT4).
//
// H_G(s) = 0.1 (2.4s+1)^2 / ((0.4s+1)(0.1s+1)) = (GN2 s^2 + GN1 s + GN0)/(s^2 + GD1 s + GD0)
// with GN2 = 14.4, GN1 = 12, GN0 = 2.5, GD1 = 12.5, GD0 = 25, realised in the observable
// canonical form and integrated as the listing does it (second-order model; the
// first-order model of the listing is commented out in both routines and not ported).

namespace mcc::algo {

struct TurbulenceFilterParams {
  float d0 = 25.0f;   // G1D0 / G2D0
  float d1 = 12.5f;   // G1D1 / G2D1
  float n0 = 2.5f;    // G1N0 / G2N0
  float n1 = 12.0f;   // G1N1 / G2N1
  float n2 = 14.4f;   // G1N2 / G2N2
  float gain = 0.8f;  // GT2 (optimal, 0.8) / GT4 (nonlinear, 1.2): K_G of Figure 2.10
};

class AugmentedTurbulence {
 public:
  // Zeroes XTO, XT2O, WGUSTO, ACZT (the RESET branch of WASHOPT3 / NEWOPT4).
  void reset() noexcept { *this = AugmentedTurbulence{}; }

  // One OPERATE step; returns ACZT, the secondary acceleration (before the gain K_G).
  float step(const TurbulenceFilterParams& p, float w_gust_mps, float dt_s) noexcept {
    const float wgav = 0.5f * (w_gust_mps + w_gust_old_);
    const float xt = xt_old_ + dt_s * (-p.d1 * xt_old_ + xt2_old_ + (p.n1 - p.d1 * p.n2) * wgav);
    const float xtav = 0.5f * (xt + xt_old_);
    const float xt2 = xt2_old_ + dt_s * (-p.d0 * xtav + (p.n0 - p.d0 * p.n2) * wgav);
    aczt_ = xt + p.n2 * w_gust_mps;
    xt_old_ = xt;
    xt2_old_ = xt2;
    w_gust_old_ = w_gust_mps;
    return aczt_;
  }

  // ACZT: kept between steps (HOLD uses the last value, zero after RESET).
  float acceleration() const noexcept { return aczt_; }

 private:
  float xt_old_ = 0.0f;      // XTO
  float xt2_old_ = 0.0f;     // XT2O
  float w_gust_old_ = 0.0f;  // WGUSTO
  float aczt_ = 0.0f;        // ACZT
};

}  // namespace mcc::algo

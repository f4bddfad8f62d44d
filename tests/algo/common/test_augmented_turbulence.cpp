// Augmented turbulence cue (Section 2.6, Eq. 2.8, WASHOPT3/NEWOPT4 second-order form).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "mcc/algo/common/augmented_turbulence.hpp"

namespace mcc::algo {
namespace {

using cd = std::complex<double>;

// Eq. (2.8): H_G(s) = 0.1 (2.4s+1)^2 / ((0.4s+1)(0.1s+1)), in its factored form.
constexpr double kGain = 0.1, kLead = 2.4, kLag1 = 0.4, kLag2 = 0.1;
cd h_g(cd s) {
  return kGain * (kLead * s + 1.0) * (kLead * s + 1.0) / ((kLag1 * s + 1.0) * (kLag2 * s + 1.0));
}

TEST(AugmentedTurbulence, Eq28ExpandsToTheCodedCoefficients) {
  // Numerator 0.1 (5.76 s^2 + 4.8 s + 1), denominator 0.04 s^2 + 0.5 s + 1; make it monic.
  const double lead = kLag1 * kLag2;
  const double n2 = kGain * kLead * kLead / lead, n1 = kGain * 2.0 * kLead / lead,
               n0 = kGain / lead;
  const double d1 = (kLag1 + kLag2) / lead, d0 = 1.0 / lead;
  const TurbulenceFilterParams p;  // G1N2, G1N1, G1N0, G1D1, G1D0 of WINIT2
  EXPECT_NEAR(static_cast<double>(p.n2), n2, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.n1), n1, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.n0), n0, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.d1), d1, 1e-6);
  EXPECT_NEAR(static_cast<double>(p.d0), d0, 1e-6);
  EXPECT_NEAR(n2, 14.4, 1e-12);
  EXPECT_NEAR(n1, 12.0, 1e-12);
  EXPECT_NEAR(n0, 2.5, 1e-12);
  EXPECT_NEAR(d1, 12.5, 1e-12);
  EXPECT_NEAR(d0, 25.0, 1e-12);
}

// Steady-state response of the coded filter to w_G = sin(omega t), by a least-squares fit
// of y = A sin + B cos over a window after settling: H = A + jB.
cd simulated_response(double omega, float dt) {
  const TurbulenceFilterParams p;
  AugmentedTurbulence f;
  const int n_settle = static_cast<int>(20.0 / static_cast<double>(dt));
  const int n_window = static_cast<int>(60.0 / static_cast<double>(dt));
  double ss = 0, sc = 0, cc = 0, ys = 0, yc = 0;
  for (int k = 0; k < n_settle + n_window; ++k) {
    const double t = static_cast<double>(k) * static_cast<double>(dt);
    const double y = static_cast<double>(f.step(p, static_cast<float>(std::sin(omega * t)), dt));
    if (k < n_settle)
      continue;
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  return {(ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det};
}

// The exact discrete-time response of the listing's integration scheme (derived by hand from
// WASHOPT3's lines, in double): with z^-1 the delay, U' = (1 + z^-1)/2 U (WGAV),
//   X1 (1 - (1 - d1 h) z^-1) = h z^-1 X2 + h (n1 - d1 n2) U'
//   X2 (1 - z^-1) = -d0 h (1 + z^-1)/2 X1 + h (n0 - d0 n2) U'        (XTAV)
//   Y = X1 + n2 U.
cd listing_discrete_response(double omega, double h) {
  const TurbulenceFilterParams p;
  const double n0 = static_cast<double>(p.n0), n1 = static_cast<double>(p.n1),
               n2 = static_cast<double>(p.n2), d0 = static_cast<double>(p.d0),
               d1 = static_cast<double>(p.d1);
  const cd zi = std::exp(cd(0.0, -omega * h));  // z^-1
  const cd uav = 0.5 * (1.0 + zi);
  // a11 X1 + a12 X2 = b1 ; a21 X1 + a22 X2 = b2
  const cd a11 = 1.0 - (1.0 - d1 * h) * zi, a12 = -h * zi, b1 = h * (n1 - d1 * n2) * uav;
  const cd a21 = d0 * h * 0.5 * (1.0 + zi), a22 = 1.0 - zi, b2 = h * (n0 - d0 * n2) * uav;
  const cd x1 = (b1 * a22 - a12 * b2) / (a11 * a22 - a12 * a21);
  return x1 + n2;
}

struct Err {
  double gain, phase_deg;
};
Err error_of(cd got, cd want) {
  return {std::abs(std::abs(got) / std::abs(want) - 1.0),
          std::abs(std::arg(got / want)) * 180.0 / std::numbers::pi};
}

// The coded filter (as the listing integrates it) has the steady-state sinusoidal response
// of the listing's discrete scheme exactly (to float precision), and that response tends to
// H_G(j omega) as DT shrinks: within 1 % / 1 deg at DT = 1 ms. At the listing's 16 ms the
// scheme (explicit Euler on XT, input averaged) deviates from H_G by several percent: the
// output ACZT = XT + 14.4 WGUST is a near cancellation (DC gain 0.1 = 14.4 - 14.3), so the
// small lag of XT shows up large in the sum. This is the listing's behaviour; we keep it.
TEST(AugmentedTurbulence, SimulatedSteadyStateResponseMatchesHg) {
  double worst_code_vs_scheme = 0.0, worst_phase_code_vs_scheme = 0.0;
  double worst_fine_gain = 0.0, worst_fine_phase = 0.0;
  double worst_seed_gain = 0.0, worst_seed_phase = 0.0;
  for (double omega : {0.3, 1.0, 2.0, 5.0}) {
    const cd h = h_g(cd(0.0, omega));
    for (float dt : {0.016f, 0.001f}) {
      const cd sim = simulated_response(omega, dt);
      const Err vs_scheme =
          error_of(sim, listing_discrete_response(omega, static_cast<double>(dt)));
      EXPECT_LT(vs_scheme.gain, 1e-3) << omega << " " << dt;
      EXPECT_LT(vs_scheme.phase_deg, 0.1) << omega << " " << dt;
      worst_code_vs_scheme = std::max(worst_code_vs_scheme, vs_scheme.gain);
      worst_phase_code_vs_scheme = std::max(worst_phase_code_vs_scheme, vs_scheme.phase_deg);
      const Err vs_hg = error_of(sim, h);
      if (dt == 0.001f) {
        EXPECT_LT(vs_hg.gain, 0.01) << omega;
        EXPECT_LT(vs_hg.phase_deg, 1.0) << omega;
        worst_fine_gain = std::max(worst_fine_gain, vs_hg.gain);
        worst_fine_phase = std::max(worst_fine_phase, vs_hg.phase_deg);
      } else {
        worst_seed_gain = std::max(worst_seed_gain, vs_hg.gain);
        worst_seed_phase = std::max(worst_seed_phase, vs_hg.phase_deg);
      }
    }
  }
  std::printf(
      "turbulence filter, 0.3..5 rad/s: code vs listing scheme %.2g %% / %.2g deg; "
      "vs H_G(jw) at 1 ms %.3g %% / %.3g deg; at 16 ms (listing) %.3g %% / %.3g deg\n",
      100.0 * worst_code_vs_scheme, worst_phase_code_vs_scheme, 100.0 * worst_fine_gain,
      worst_fine_phase, 100.0 * worst_seed_gain, worst_seed_phase);
}

TEST(AugmentedTurbulence, ResetZeroesTheState) {
  const TurbulenceFilterParams p;
  AugmentedTurbulence f;
  for (int k = 0; k < 50; ++k)
    (void)f.step(p, 1.0f, 0.016f);
  EXPECT_NE(f.acceleration(), 0.0f);
  f.reset();
  EXPECT_EQ(f.acceleration(), 0.0f);
  EXPECT_EQ(f.step(p, 0.0f, 0.016f), 0.0f);
}

}  // namespace
}  // namespace mcc::algo

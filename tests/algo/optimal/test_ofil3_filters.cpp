// OFIL3 (listing 8.13, Eq. 3.1-3.2): the observable-canonical filter, its RK2 step, and the
// eight coded W(s) filters against their analytic frequency responses.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "mcc/algo/optimal/ofil3.hpp"
#include "mcc/algo/optimal/optimal_params.hpp"

namespace mcc::algo::optimal {
namespace {

using cd = std::complex<double>;
constexpr float kDt = 0.016f;

template <std::size_t N>
cd poly_num(const TransferFunction<N>& w, cd s) {
  cd acc = 0.0;
  for (float c : w.num)
    acc = acc * s + static_cast<double>(c);
  return acc;
}
template <std::size_t N>
cd poly_den(const TransferFunction<N>& w, cd s) {
  cd acc = 1.0;
  for (float c : w.den)
    acc = acc * s + static_cast<double>(c);
  return acc;
}
// Eq. (3.1) at s = j*omega, in double from the coded coefficients.
template <std::size_t N>
cd analytic_response(const TransferFunction<N>& w, double omega) {
  const cd s(0.0, omega);
  return poly_num(w, s) / poly_den(w, s);
}

// Steady-state response of the coded filter to u = sin(omega t): run `settle_s`, then fit
// y = A sin + B cos + C by least squares over `window_s`. H = A + jB.
template <std::size_t N>
cd simulated_response(const TransferFunction<N>& w, double omega, double settle_s,
                      double window_s) {
  ObservableCanonicalFilter<N> f(w);
  const int n_settle = static_cast<int>(settle_s / static_cast<double>(kDt));
  const int n_window = static_cast<int>(window_s / static_cast<double>(kDt));
  float u_old = 0.0f;
  double m[3][3] = {}, r[3] = {};
  for (int k = 0; k < n_settle + n_window; ++k) {
    const double t = static_cast<double>(k) * static_cast<double>(kDt);
    const float u = static_cast<float>(std::sin(omega * t));
    const double y = static_cast<double>(f.step(u_old, u, kDt));
    u_old = u;
    if (k < n_settle)
      continue;
    const double phi[3] = {std::sin(omega * t), std::cos(omega * t), 1.0};
    for (int i = 0; i < 3; ++i) {
      r[i] += phi[i] * y;
      for (int j = 0; j < 3; ++j)
        m[i][j] += phi[i] * phi[j];
    }
  }
  // Solve the 3x3 normal equations (Cramer's rule).
  auto det3 = [](const double a[3][3]) {
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  };
  const double d = det3(m);
  double sol[3];
  for (int c = 0; c < 3; ++c) {
    double mc[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        mc[i][j] = (j == c) ? r[i] : m[i][j];
    sol[c] = det3(mc) / d;
  }
  return {sol[0], sol[1]};
}

// ---- A second-order filter against its analytic step response ----

TEST(ObservableCanonicalFilter, SecondOrderMatchesAnalyticStepResponse) {
  // W(s) = (0.5 s^2 + 3 s + 4) / (s^2 + 2 s + 4): omega_n = 2, zeta = 0.5.
  const TransferFunction<2> w{{0.5f, 3.0f, 4.0f}, {2.0f, 4.0f}};
  ObservableCanonicalFilter<2> f(w);

  // First step from rest, by hand from the listing: stage 1 sees XO = 0 and the old input 0,
  // so k1 = 0; stage 2 gives k2 = DT*B*u; X = 0.5*DT*B, y = X1 + b2*u.
  const float y0 = f.step(0.0f, 1.0f, kDt);
  const float b0_in = 3.0f - 2.0f * 0.5f;  // B_1 = b1 - a1*b2
  const float b1_in = 4.0f - 4.0f * 0.5f;  // B_2 = b0 - a0*b2
  EXPECT_EQ(f.state()[0], 0.5f * (kDt * b0_in));
  EXPECT_EQ(f.state()[1], 0.5f * (kDt * b1_in));
  EXPECT_EQ(y0, 0.5f * (kDt * b0_in) + 0.5f);

  // Analytic step response: y = b2 u + s_R(t), s_R the step response of the strictly proper
  // part R(s)/D(s), R = (b1 - a1 b2) s + (b0 - a0 b2) = 2 s + 2. By residues:
  // s_R(t) = R(0)/D(0) + sum_p R(p) / (p D'(p)) e^{pt}, p = -1 +- j sqrt(3).
  // The listing's step takes the input at both ends (trapezoid), i.e. it sees the step as a
  // ramp over the first interval, from 0 at t = -DT to 1 at t = 0 (call k returns the output
  // at t = k*DT): the response matches s_R(t + DT/2) to O(DT^2).
  const cd p1(-1.0, std::sqrt(3.0)), p2 = std::conj(p1);
  auto r_of = [](cd s) { return 2.0 * s + 2.0; };
  auto dprime = [](cd s) { return 2.0 * s + 2.0; };
  auto s_r = [&](double t) {
    if (t <= 0.0)
      return 0.0;
    const cd v = r_of(0.0) / 4.0 + r_of(p1) / (p1 * dprime(p1)) * std::exp(p1 * t) +
                 r_of(p2) / (p2 * dprime(p2)) * std::exp(p2 * t);
    return v.real();
  };
  double worst = 0.0;
  for (int k = 1; k < 1000; ++k) {
    const double y = static_cast<double>(f.step(1.0f, 1.0f, kDt));
    const double t = static_cast<double>(k) * static_cast<double>(kDt);
    worst = std::max(worst, std::abs(y - (0.5 + s_r(t + 0.5 * static_cast<double>(kDt)))));
  }
  std::printf("2nd-order step response: worst |error| = %.3g (final value 1)\n", worst);
  EXPECT_LT(worst, 5e-4);
}

// ---- The eight OFIL3 filters against Eq. (3.1) ----

struct Worst {
  double gain = 0.0, phase_deg = 0.0;
};

template <std::size_t N>
void check_frequency_response(const char* name, const TransferFunction<N>& w, Worst& worst) {
  // Well below the Nyquist rate pi/DT = 196 rad/s (and below the fastest pole, 16.5 rad/s).
  for (double omega : {0.2, 0.5, 1.0, 2.0, 5.0}) {
    const cd h = analytic_response(w, omega);
    const cd hs = simulated_response(w, omega, 500.0, 100.0);
    const double gain_err = std::abs(hs) / std::abs(h) - 1.0;
    const double phase_err = std::arg(hs / h) * 180.0 / std::numbers::pi;
    worst.gain = std::max(worst.gain, std::abs(gain_err));
    worst.phase_deg = std::max(worst.phase_deg, std::abs(phase_err));
    EXPECT_LT(std::abs(gain_err), 0.01)
        << name << " at " << omega << " rad/s, |H| = " << std::abs(h);
    EXPECT_LT(std::abs(phase_err), 1.0) << name << " at " << omega << " rad/s";
  }
}

TEST(Ofil3Filters, SteadyStateSinusoidalResponseMatchesEq31) {
  Worst worst;
  check_frequency_response("C1 roll rate (R1N/R1D)", kRollRateFilter, worst);
  check_frequency_response("C2 sway->roll tilt (R2N/R1D)", kSwayToRollTiltFilter, worst);
  check_frequency_response("C3 sway accel (R4N/R1D)", kSwayAccelFilter, worst);
  check_frequency_response("C4 pitch rate (P1N/P1D)", kPitchRateFilter, worst);
  check_frequency_response("C5 surge->pitch tilt (P2N/P1D)", kSurgeToPitchTiltFilter, worst);
  check_frequency_response("C6 surge accel (P4N/P1D)", kSurgeAccelFilter, worst);
  check_frequency_response("C7 yaw rate (Y1N/Y1D)", kYawRateFilter, worst);
  check_frequency_response("C8 heave accel (H1N/H1D)", kHeaveAccelFilter, worst);
  std::printf(
      "OFIL3 frequency response, 0.2..5 rad/s, all eight filters: worst gain error %.3g %%,"
      " worst phase error %.3g deg\n",
      100.0 * worst.gain, worst.phase_deg);
}

// The FilterBank routes each input to the right filters (block by block, as the listing).
TEST(Ofil3Filters, BankWiresInputsToOutputsAsTheListing) {
  // Drive one input at a time and compare each output with a standalone filter.
  for (int input = 0; input < 6; ++input) {
    FilterBank bank;
    ObservableCanonicalFilter<6> c1(kRollRateFilter), c2(kSwayToRollTiltFilter),
        c3(kSwayAccelFilter), c4(kPitchRateFilter), c5(kSurgeToPitchTiltFilter),
        c6(kSurgeAccelFilter);
    ObservableCanonicalFilter<4> c7(kYawRateFilter), c8(kHeaveAccelFilter);
    Vec3 a_old = Vec3::Zero(), r_old = Vec3::Zero();
    for (int k = 0; k < 200; ++k) {
      const float u = std::sin(0.05f * static_cast<float>(k)) + 0.3f;
      Vec3 a = Vec3::Zero(), r = Vec3::Zero();
      if (input < 3)
        a(input) = u;
      else
        r(input - 3) = u;
      const FilterOutputs& o = bank.step(a, r, kDt);
      EXPECT_EQ(o.rotational_rate_radps.x(), c1.step(r_old.x(), r.x(), kDt));
      EXPECT_EQ(o.tilt_rate_radps.x(), c2.step(a_old.y(), a.y(), kDt));
      EXPECT_EQ(o.accel_mps2.y(), c3.step(a_old.y(), a.y(), kDt));
      EXPECT_EQ(o.rotational_rate_radps.y(), c4.step(r_old.y(), r.y(), kDt));
      EXPECT_EQ(o.tilt_rate_radps.y(), c5.step(a_old.x(), a.x(), kDt));
      EXPECT_EQ(o.accel_mps2.x(), c6.step(a_old.x(), a.x(), kDt));
      EXPECT_EQ(o.rotational_rate_radps.z(), c7.step(r_old.z(), r.z(), kDt));
      EXPECT_EQ(o.accel_mps2.z(), c8.step(a_old.z(), a.z(), kDt));
      a_old = a;
      r_old = r;
    }
  }
}

// ---- Erratum: OFIL3 blocks C2/C3 print P2N6/P4N6 in their first-stage E1, F1, G1 lines ----

// The listing's RK2 step in double, with a separate input vector for stage 1.
struct ListingRk2 {
  std::array<double, 6> a{}, b_stage1{}, b_stage2{}, x{};
  double bn = 0.0;
  double step(double u_old, double u, double dt) {
    std::array<double, 6> k1{}, k2{};
    for (std::size_t i = 0; i < 6; ++i)
      k1[i] = dt * (-a[i] * x[0] + (i < 5 ? x[i + 1] : 0.0) + b_stage1[i] * u_old);
    for (std::size_t i = 0; i < 6; ++i)
      k2[i] =
          dt * (-a[i] * (x[0] + k1[0]) + (i < 5 ? x[i + 1] + k1[i + 1] : 0.0) + b_stage2[i] * u);
    for (std::size_t i = 0; i < 6; ++i)
      x[i] += 0.5 * (k1[i] + k2[i]);
    return x[0] + bn * u;
  }
};

TEST(Ofil3Errata, PrintedP2N6InBlockC2WouldTiltForeverUnderSustainedSway) {
  // C3: P4N6 == R4N6, so the slip changes nothing there.
  static_assert(kSurgeAccelFilter.num[0] == kSwayAccelFilter.num[0]);
  // C2: P2N6 = -R2N6.
  ASSERT_EQ(kSurgeToPitchTiltFilter.num[0], -kSwayToRollTiltFilter.num[0]);

  const auto& w = kSwayToRollTiltFilter;
  ListingRk2 ours, printed;
  const double r2n6 = static_cast<double>(w.num[0]);
  const double p2n6 = static_cast<double>(kSurgeToPitchTiltFilter.num[0]);
  for (std::size_t i = 0; i < 6; ++i) {
    const double ai = static_cast<double>(w.den[i]);
    const double bi = static_cast<double>(w.num[i + 1]);
    ours.a[i] = printed.a[i] = ai;
    ours.b_stage1[i] = ours.b_stage2[i] = printed.b_stage2[i] = bi - ai * r2n6;
    // E1, F1, G1 (rows 4..6) as printed: R2Nk - R1Dk*P2N6.
    printed.b_stage1[i] = bi - ai * (i >= 3 ? p2n6 : r2n6);
  }
  ours.bn = printed.bn = r2n6;
  // Sustained sway acceleration A2N(2) = 1 m/s^2 for 300 s; tilt angle = integral of BSDT(1).
  const double dt = static_cast<double>(kDt);
  double angle_ours = 0.0, angle_printed = 0.0, rate_ours = 0.0, rate_printed = 0.0;
  double u_old = 0.0;
  for (int k = 0; k < static_cast<int>(300.0 / dt); ++k) {
    const double ro = ours.step(u_old, 1.0, dt), rp = printed.step(u_old, 1.0, dt);
    angle_ours += dt * 0.5 * (ro + rate_ours);
    angle_printed += dt * 0.5 * (rp + rate_printed);
    rate_ours = ro;
    rate_printed = rp;
    u_old = 1.0;
  }
  const double expected_angle =
      static_cast<double>(w.num[5]) / static_cast<double>(w.den[5]);  // R2N1/R1D0
  std::printf(
      "C2 erratum, 300 s of 1 m/s^2 sway: R2N6 (ours) tilt %.5f rad, rate %.3g rad/s; "
      "P2N6 (printed) tilt %.5f rad, rate %.3g rad/s (%.3g deg/min); DC R2N1/R1D0 = %.5f\n",
      angle_ours, rate_ours, angle_printed, rate_printed,
      rate_printed * 60.0 * 180.0 / std::numbers::pi, expected_angle);
  EXPECT_NEAR(angle_ours, expected_angle, 1e-3 * std::abs(expected_angle));
  EXPECT_LT(std::abs(rate_ours), 1e-7);
  EXPECT_GT(std::abs(rate_printed), 1e-4);  // the printed lines would leave a steady tilt rate
}

}  // namespace
}  // namespace mcc::algo::optimal

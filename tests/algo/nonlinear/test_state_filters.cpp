// STATE4 against a double-precision transcription of the listing's loops (K partitions and
// the XXI1/XXI2 Runge-Kutta stages written out as the listing reads), with the coded P.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mcc/algo/nonlinear/state_filters.hpp"
#include "reference.hpp"

namespace {

using namespace mcc::algo::nonlinear;
using mcc::test::nl::column_major;
using mcc::test::nl::Md;
using mcc::test::nl::unpack_1based;

constexpr double kDt = 0.016;

double input_at(int k) {
  // A step, a doublet and a sine (A2N-like, m/s^2).
  const double t = kDt * k;
  return (t < 2.0 ? 1.0 : 0.0) + (t > 4.0 && t < 5.0 ? -2.0 : 0.0) + 0.5 * std::sin(1.3 * t);
}

// The surge/sway block of STATE4, in double, 1-based arrays as in the listing.
struct ListingTiltChannel {
  double k1[3][7], k2[3][4], k3[3], abk1[7][7], bk2[7][4], bk3[7], xo[10];
  ListingTiltChannel(const RiccatiChannelData<11>& ric, const TiltChannelFilterData& f) {
    const Md p0 = unpack_1based(ric.initial_solution, 11);
    const Md avm = column_major(f.vestibular_matrix, 6, 6);
    const Md bvm = column_major(f.vestibular_input, 6, 2);
    auto P = [&](int i, int j) { return p0(i - 1, j - 1); };
    auto AV = [&](int i, int j) { return avm(i - 1, j - 1); };
    auto BV = [&](int i, int j) { return bvm(i - 1, j - 1); };
    const double r2i1 = static_cast<double>(f.control_weight_inverse[0]);
    const double r2i2 = static_cast<double>(f.control_weight_inverse[1]);
    for (int I = 1; I <= 6; ++I) {
      for (int J = 1; J <= 6; ++J) {
        k1[1][J] = r2i1 * (BV(1, 1) * P(1, J) + BV(2, 1) * P(2, J) + BV(3, 1) * P(3, J) +
                           BV(4, 1) * P(4, J) + BV(5, 1) * P(5, J) + BV(6, 1) * P(6, J) +
                           static_cast<double>(f.cross_weight[static_cast<std::size_t>(J - 1)]));
        k1[2][J] = r2i2 * (BV(1, 2) * P(1, J) + BV(2, 2) * P(2, J) + BV(3, 2) * P(3, J) +
                           BV(4, 2) * P(4, J) + BV(5, 2) * P(5, J) + BV(6, 2) * P(6, J) + P(9, J));
        abk1[I][J] = AV(I, J) - BV(I, 1) * k1[1][J] - BV(I, 2) * k1[2][J];
      }
    }
    for (int I = 1; I <= 6; ++I) {
      for (int J = 1; J <= 3; ++J) {
        k2[1][J] =
            r2i1 * (BV(1, 1) * P(1, J + 6) + BV(2, 1) * P(2, J + 6) + BV(3, 1) * P(3, J + 6) +
                    BV(4, 1) * P(4, J + 6) + BV(5, 1) * P(5, J + 6) + BV(6, 1) * P(6, J + 6));
        k2[2][J] = r2i2 * (BV(1, 2) * P(1, J + 6) + BV(2, 2) * P(2, J + 6) +
                           BV(3, 2) * P(3, J + 6) + BV(4, 2) * P(4, J + 6) +
                           BV(5, 2) * P(5, J + 6) + BV(6, 2) * P(6, J + 6) + P(9, J + 6));
        bk2[I][J] = BV(I, 1) * k2[1][J] + BV(I, 2) * k2[2][J];
      }
    }
    k3[1] = r2i1 * (BV(1, 1) * P(1, 11) + BV(2, 1) * P(2, 11) + BV(3, 1) * P(3, 11) +
                    BV(4, 1) * P(4, 11) + BV(5, 1) * P(5, 11) + BV(6, 1) * P(6, 11));
    k3[2] = r2i2 * (BV(1, 2) * P(1, 11) + BV(2, 2) * P(2, 11) + BV(3, 2) * P(3, 11) +
                    BV(4, 2) * P(4, 11) + BV(5, 2) * P(5, 11) + BV(6, 2) * P(6, 11) + P(9, 11));
    for (int I = 1; I <= 6; ++I)
      bk3[I] = BV(I, 1) * k3[1] + BV(I, 2) * (1.0 + k3[2]);
    for (double& x : xo)
      x = 0.0;
  }
  void step(double a2no, double a2n) {
    double xi1[10], xi2[10];
    for (int I = 1; I <= 6; ++I) {
      xi1[I] = kDt * (abk1[I][1] * xo[1] + abk1[I][2] * xo[2] + abk1[I][3] * xo[3] +
                      abk1[I][4] * xo[4] + abk1[I][5] * xo[5] + abk1[I][6] * xo[6] -
                      bk2[I][1] * xo[7] - bk2[I][2] * xo[8] - bk2[I][3] * xo[9] - bk3[I] * a2no);
    }
    xi1[7] = kDt * xo[8];
    xi1[8] = kDt * xo[9];
    xi1[9] = kDt * (-k1[2][1] * xo[1] - k1[2][2] * xo[2] - k1[2][3] * xo[3] - k1[2][4] * xo[4] -
                    k1[2][5] * xo[5] - k1[2][6] * xo[6] - k2[2][1] * xo[7] - k2[2][2] * xo[8] -
                    k2[2][3] * xo[9] - k3[2] * a2no);
    double y[10];
    for (int I = 1; I <= 9; ++I)
      y[I] = xo[I] + xi1[I];
    for (int I = 1; I <= 6; ++I) {
      xi2[I] = kDt * (abk1[I][1] * y[1] + abk1[I][2] * y[2] + abk1[I][3] * y[3] +
                      abk1[I][4] * y[4] + abk1[I][5] * y[5] + abk1[I][6] * y[6] - bk2[I][1] * y[7] -
                      bk2[I][2] * y[8] - bk2[I][3] * y[9] - bk3[I] * a2n);
    }
    xi2[7] = kDt * y[8];
    xi2[8] = kDt * y[9];
    xi2[9] = kDt * (-k1[2][1] * y[1] - k1[2][2] * y[2] - k1[2][3] * y[3] - k1[2][4] * y[4] -
                    k1[2][5] * y[5] - k1[2][6] * y[6] - k2[2][1] * y[7] - k2[2][2] * y[8] -
                    k2[2][3] * y[9] - k3[2] * a2n);
    for (int I = 1; I <= 9; ++I)
      xo[I] = xo[I] + 0.5 * (xi1[I] + xi2[I]);
  }
  // INTEG4: ASI(1) and BSDT(2) of the surge channel.
  double accel(double a2n) const {
    double s = -k3[2] * a2n;
    for (int J = 1; J <= 6; ++J)
      s -= k1[2][J] * xo[J];
    for (int J = 1; J <= 3; ++J)
      s -= k2[2][J] * xo[J + 6];
    return s;
  }
  double tilt_rate(double a2n) const {
    double s = -k3[1] * a2n;
    for (int J = 1; J <= 6; ++J)
      s -= k1[1][J] * xo[J];
    for (int J = 1; J <= 3; ++J)
      s -= k2[1][J] * xo[J + 6];
    return s;
  }
};

void check_tilt_channel(const RiccatiChannelData<11>& ric, const TiltChannelFilterData& f,
                        const char* name) {
  ListingTiltChannel ref(ric, f);
  TiltChannelFilter code(f);
  Eigen::Matrix<float, 12, 12> p = Eigen::Matrix<float, 12, 12>::Zero();
  p.topLeftCorner<11, 11>() = unpack_1based(ric.initial_solution, 11).cast<float>();
  code.update_gains(p);
  double peak = 0.0, err = 0.0, peak_out = 0.0, err_out = 0.0;
  for (int k = 1; k < 600; ++k) {
    ref.step(input_at(k - 1), input_at(k));
    code.step(static_cast<float>(input_at(k - 1)), static_cast<float>(input_at(k)), 0.016f);
    for (int i = 0; i < 9; ++i) {
      peak = std::max(peak, std::abs(ref.xo[i + 1]));
      err = std::max(err, std::abs(ref.xo[i + 1] - static_cast<double>(code.state()(i))));
    }
    const mcc::algo::Vec2 u = code.control(static_cast<float>(input_at(k)));
    peak_out = std::max(
        {peak_out, std::abs(ref.accel(input_at(k))), std::abs(ref.tilt_rate(input_at(k)))});
    err_out = std::max({err_out, std::abs(ref.tilt_rate(input_at(k)) - static_cast<double>(u(0))),
                        std::abs(ref.accel(input_at(k)) - static_cast<double>(u(1)))});
  }
  std::printf(
      "[ figures ] %s STATE4: max state error %.2e of peak %.3f; output error %.2e of %.3f\n", name,
      err, peak, err_out, peak_out);
  EXPECT_GT(peak, 0.1);
  EXPECT_LT(err, 1e-4 * peak);
  EXPECT_LT(err_out, 1e-4 * peak_out);
}

TEST(State4, SurgeAndSwayFiltersMatchTheListingTranscription) {
  check_tilt_channel(kSurgeRiccati, kSurgeFilter, "surge");
  check_tilt_channel(kSwayRiccati, kSwayFilter, "sway");
}

TEST(State4, HeaveFilterMatchesTheListingTranscription) {
  const Md pz = unpack_1based(kHeaveRiccati.initial_solution, 6);
  auto P = [&](int i, int j) { return pz(i - 1, j - 1); };
  const Md avz = column_major(kHeaveFilter.vestibular_matrix, 2, 2);
  const double bvz[3] = {0.0, static_cast<double>(kHeaveFilter.vestibular_input[0]),
                         static_cast<double>(kHeaveFilter.vestibular_input[1])};
  const double k1z[3] = {0.0, bvz[1] * P(1, 1) + bvz[2] * P(2, 1) + P(5, 1),
                         bvz[1] * P(1, 2) + bvz[2] * P(2, 2) + P(5, 2)};
  const double k2z[4] = {0.0, bvz[1] * P(1, 3) + bvz[2] * P(2, 3) + P(5, 3),
                         bvz[1] * P(1, 4) + bvz[2] * P(2, 4) + P(5, 4),
                         bvz[1] * P(1, 5) + bvz[2] * P(2, 5) + P(5, 5)};
  const double k3z = bvz[1] * P(1, 6) + bvz[2] * P(2, 6) + P(5, 6);
  double xo[6] = {0, 0, 0, 0, 0, 0};
  auto f = [&](const double* x, double u, double* d) {
    for (int I = 1; I <= 2; ++I) {
      d[I] = (avz(I - 1, 0) - bvz[I] * k1z[1]) * x[1] + (avz(I - 1, 1) - bvz[I] * k1z[2]) * x[2] -
             bvz[I] * (k2z[1] * x[3] + k2z[2] * x[4] + k2z[3] * x[5]) - bvz[I] * (1 + k3z) * u;
    }
    d[3] = x[4];
    d[4] = x[5];
    d[5] = -k1z[1] * x[1] - k1z[2] * x[2] - k2z[1] * x[3] - k2z[2] * x[4] - k2z[3] * x[5] - k3z * u;
  };
  HeaveFilter code(kHeaveFilter);
  code.update_gains(pz.cast<float>());
  double peak = 0.0, err = 0.0;
  for (int k = 1; k < 600; ++k) {
    double d1[6], d2[6], y[6];
    f(xo, input_at(k - 1), d1);
    for (int i = 1; i <= 5; ++i)
      y[i] = xo[i] + kDt * d1[i];
    f(y, input_at(k), d2);
    for (int i = 1; i <= 5; ++i)
      xo[i] += 0.5 * (kDt * d1[i] + kDt * d2[i]);
    code.step(static_cast<float>(input_at(k - 1)), static_cast<float>(input_at(k)), 0.016f);
    for (int i = 0; i < 5; ++i) {
      peak = std::max(peak, std::abs(xo[i + 1]));
      err = std::max(err, std::abs(xo[i + 1] - static_cast<double>(code.state()(i))));
    }
  }
  std::printf("[ figures ] heave STATE4: max state error %.2e of peak %.3f\n", err, peak);
  EXPECT_GT(peak, 0.1);
  EXPECT_LT(err, 1e-4 * peak);
}

TEST(State4, YawFilterMatchesTheListingTranscription) {
  const Md pr = unpack_1based(kYawRiccati.initial_solution, 5);
  auto P = [&](int i, int j) { return pr(i - 1, j - 1); };
  const Md avr = column_major(kYawFilter.vestibular_matrix, 3, 3);
  double bvr[4] = {0.0};
  for (int i = 1; i <= 3; ++i)
    bvr[i] = static_cast<double>(kYawFilter.vestibular_input[static_cast<std::size_t>(i - 1)]);
  const double r2ir = static_cast<double>(kYawFilter.control_weight_inverse);
  double k1r[4] = {0.0};
  for (int I = 1; I <= 3; ++I) {
    k1r[I] = r2ir * (bvr[1] * P(1, I) + bvr[2] * P(2, I) + bvr[3] * P(3, I) + P(4, I) +
                     static_cast<double>(kYawFilter.cross_weight[static_cast<std::size_t>(I - 1)]));
  }
  const double k2r = r2ir * (bvr[1] * P(1, 4) + bvr[2] * P(2, 4) + bvr[3] * P(3, 4) + P(4, 4));
  const double k3r = r2ir * (bvr[1] * P(1, 5) + bvr[2] * P(2, 5) + bvr[3] * P(3, 5) + P(4, 5) -
                             static_cast<double>(kYawFilter.input_cross_weight));
  double xo[5] = {0, 0, 0, 0, 0};
  auto f = [&](const double* x, double u, double* d) {
    for (int I = 1; I <= 3; ++I) {
      d[I] = (avr(I - 1, 0) - bvr[I] * k1r[1]) * x[1] + (avr(I - 1, 1) - bvr[I] * k1r[2]) * x[2] +
             (avr(I - 1, 2) - bvr[I] * k1r[3]) * x[3] - bvr[I] * k2r * x[4] -
             bvr[I] * (1 + k3r) * u;
    }
    d[4] = -k1r[1] * x[1] - k1r[2] * x[2] - k1r[3] * x[3] - k2r * x[4] - k3r * u;
  };
  YawFilter code(kYawFilter);
  code.update_gains(pr.cast<float>());
  double peak = 0.0, err = 0.0;
  for (int k = 1; k < 600; ++k) {
    const double u0 = 0.2 * input_at(k - 1), u1 = 0.2 * input_at(k);  // BADN(3), rad/s
    double d1[5], d2[5], y[5];
    f(xo, u0, d1);
    for (int i = 1; i <= 4; ++i)
      y[i] = xo[i] + kDt * d1[i];
    f(y, u1, d2);
    for (int i = 1; i <= 4; ++i)
      xo[i] += 0.5 * (kDt * d1[i] + kDt * d2[i]);
    code.step(static_cast<float>(u0), static_cast<float>(u1), 0.016f);
    for (int i = 0; i < 4; ++i) {
      peak = std::max(peak, std::abs(xo[i + 1]));
      err = std::max(err, std::abs(xo[i + 1] - static_cast<double>(code.state()(i))));
    }
  }
  std::printf("[ figures ] yaw STATE4: max state error %.2e of peak %.3f\n", err, peak);
  EXPECT_GT(peak, 0.01);
  EXPECT_LT(err, 1e-4 * peak);
}

}  // namespace

// WINIT4 data checks that would catch a transcription slip: packing, the excitatory vectors,
// Table 5.1, the listing's sparsity, S = B R2^-1 B^T, the algebraic Riccati equation (4.2) at
// alpha = 0 and the stability of the Eq. (4.10) closed loop.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <Eigen/Eigenvalues>

#include "mcc/algo/nonlinear/nonlinear_params.hpp"
#include "mcc/algo/nonlinear/state_filters.hpp"
#include "reference.hpp"

namespace {

using namespace mcc::algo::nonlinear;
using mcc::test::nl::ChannelRef;
using mcc::test::nl::column_major;
using mcc::test::nl::Md;
using mcc::test::nl::unpack_1based;

TEST(NonlinearData, ConstexprUnpackMatchesWinit4IndexFormula) {
  const auto dense = unpack_symmetric<11>(kSurgeRiccati.initial_solution);
  const Md ref = unpack_1based(kSurgeRiccati.initial_solution, 11);
  for (int j = 0; j < 11; ++j) {
    for (int i = 0; i < 11; ++i) {
      EXPECT_EQ(static_cast<double>(dense[static_cast<std::size_t>(j * 11 + i)]), ref(i, j));
    }
  }
  // Spot values from the printed PXVEC: PX(1,1), PX(11,1) (last of column 1), PX(11,11).
  EXPECT_FLOAT_EQ(static_cast<float>(ref(0, 0)), 8.30351624f);
  EXPECT_FLOAT_EQ(static_cast<float>(ref(10, 0)), -6.16084104f);
  EXPECT_FLOAT_EQ(static_cast<float>(ref(0, 10)), -6.16084104f);
  EXPECT_FLOAT_EQ(static_cast<float>(ref(10, 10)), 5.06794969f);
  // DATA APX fills columns: the printed "row" 11 ends with -3.14159265 = APX(11,11), and
  // APX(7,8) = 1 (x7' = x8: the integral of the position).
  const Md a = column_major(kSurgeRiccati.system_matrix, 11, 11);
  EXPECT_FLOAT_EQ(static_cast<float>(a(10, 10)), -3.14159265f);
  EXPECT_EQ(a(6, 7), 1.0);
  EXPECT_EQ(a(7, 6), 0.0);
  EXPECT_FLOAT_EQ(static_cast<float>(a(0, 10)), -1.33333333f);
}

// The pattern every surviving column of ZXVEC/ZYVEC follows; ZZVEC/ZRVEC are plain Eq. (4.4).
double z_pattern(int n, int i, int j, bool row11_rule) {
  if (i == j)
    return 1.0;
  const int r = std::max(i, j), c = std::min(i, j);
  if (row11_rule && r == n - 1)
    return c <= 5 ? 1.0 : -1.0;
  return -1.0;
}

TEST(NonlinearData, ExcitatoryVectorsFollowThePattern) {
  const Md zx = unpack_1based(kSurgeRiccati.excitatory, 11);
  const Md zy = unpack_1based(kSwayRiccati.excitatory, 11);
  const Md zz = unpack_1based(kHeaveRiccati.excitatory, 6);
  const Md zr = unpack_1based(kYawRiccati.excitatory, 5);
  for (int i = 0; i < 11; ++i) {
    for (int j = 0; j < 11; ++j) {
      EXPECT_EQ(zx(i, j), z_pattern(11, i, j, true)) << i << "," << j;
      EXPECT_EQ(zy(i, j), z_pattern(11, i, j, true)) << i << "," << j;
    }
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_EQ(zz(i, j), z_pattern(6, i, j, false));
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      EXPECT_EQ(zr(i, j), z_pattern(5, i, j, false));
  // Row 1 (first presentation) of the surge channel: (1, -1 x 9, +1), not Eq. (4.4)'s -1 end.
  EXPECT_EQ(zx(0, 10), 1.0);
  EXPECT_EQ(zx(6, 10), -1.0);
  // Eq. (4.4) asks for linearly independent vectors.
  EXPECT_EQ(Eigen::FullPivLU<Md>(zx).rank(), 11);
  EXPECT_EQ(Eigen::FullPivLU<Md>(zz).rank(), 6);
  EXPECT_EQ(Eigen::FullPivLU<Md>(zr).rank(), 5);
}

// ZXVEC / ZYVEC as printed in the listing (OCR-damaged), in order.
// clang-format off
constexpr float kPrintedZx[59] = {
    1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 1,   1, -1, -1, -1, -1, -1, -1, -1, -1, 1,
    1, -1, -1, -1, -1, -1, -1, -1, 1,           1, -1, -1, -1, -1, -1, -1, 1,
    1, -1, -1, -1, -1, 1,   1, -1, -1, -1, -1,   1, -1, -1, -1,   1, -1, -1,   1, -1,   1};
constexpr float kPrintedZy[47] = {
    1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 1,   1, -1, -1, -1, -1, -1, -1, -1, -1, 1,
    1, -1, -1, -1, -1, -1, -1, 1,
    1, -1, -1, -1, -1, 1,   1, -1, -1, -1, -1,   1, -1, -1, -1,   1, -1,   1};
// clang-format on

// The coded vectors keep every printed value and fill only the gaps: removing the restored
// entries gives back the printed sequence.
TEST(NonlinearData, ExcitatoryVectorsKeepThePrintedValues) {
  auto drop = [](const PackedSymmetric<11>& coded, const std::vector<int>& restored) {
    std::vector<float> kept;
    for (int k = 0; k < packed_size(11); ++k) {
      if (std::find(restored.begin(), restored.end(), k) == restored.end())
        kept.push_back(coded[static_cast<std::size_t>(k)]);
    }
    return kept;
  };
  std::vector<int> zx_restored;  // column 5, rows 5..11
  for (int i = 4; i < 11; ++i)
    zx_restored.push_back(packed_index(11, i, 4));
  std::vector<int> zy_restored{packed_index(11, 3, 2)};  // one -1 of column 3
  for (int c : {3, 4, 8})
    for (int i = c; i < 11; ++i)
      zy_restored.push_back(packed_index(11, i, c));
  const auto zx = drop(kSurgeRiccati.excitatory, zx_restored);
  const auto zy = drop(kSwayRiccati.excitatory, zy_restored);
  ASSERT_EQ(zx.size(), 59u);
  ASSERT_EQ(zy.size(), 47u);
  for (std::size_t k = 0; k < zx.size(); ++k)
    EXPECT_EQ(zx[k], kPrintedZx[k]) << k;
  for (std::size_t k = 0; k < zy.size(); ++k)
    EXPECT_EQ(zy[k], kPrintedZy[k]) << k;
}

// Table 5.1, nonlinear algorithm column.
TEST(NonlinearData, Table51NonlinearColumnEqualsCodedGains) {
  struct Row {
    const mcc::algo::CubicGain& g;
    float c1, c2, c3;
  };
  const Row rows[] = {{kInputScaling.surge, 0.5f, -0.05f, 0.002f},
                      {kInputScaling.sway, 0.4f, -0.035f, 0.001f},
                      {kInputScaling.heave_in_air, 0.6f, -0.082f, 0.0038f},
                      {kInputScaling.heave_on_ground, 2.0f, -0.05f, 0.0f},
                      {kInputScaling.roll, 0.3f, -0.3f, 0.1f},
                      {kInputScaling.pitch, 0.3f, -0.3f, 0.1f},
                      {kInputScaling.yaw, 1.1f, -1.46f, 0.64f}};
  for (const Row& r : rows) {
    EXPECT_EQ(r.g.c1, r.c1);
    EXPECT_EQ(r.g.c2, r.c2);
    EXPECT_EQ(r.g.c3, r.c3);
  }
  EXPECT_EQ(kInputScaling.accel_limit_in_air_mps2, 10.0f);     // AMX40
  EXPECT_EQ(kInputScaling.accel_limit_on_ground_mps2, 20.0f);  // AMX4S
  EXPECT_EQ(kInputScaling.rate_limit_radps, 1.0f);             // BMX4
  EXPECT_EQ(kTurbulence.gain, 1.2f);                           // GT4
}

// The listing's NFIL* loops skip products with entries of A' and S it knows to be zero; the
// dense form used here equals the listing only if those entries are zero in the data.
TEST(NonlinearData, ListingSparsityHoldsInTheData) {
  for (const auto* d : {&kSurgeRiccati, &kSwayRiccati}) {
    const ChannelRef<11> c(*d);
    for (int i = 0; i < 11; ++i) {
      for (int j = 0; j < 11; ++j) {
        // S: only rows/columns 1..6 and 9 (SPX loops).
        const bool s_used = (i < 6 || i == 8) && (j < 6 || j == 8);
        if (!s_used) {
          EXPECT_EQ(c.s(i, j), 0.0) << i << "," << j;
        }
        // A': columns 1..6 from rows 1..6; 7: (7,7); 8: (7,8),(8,8); 9: (8,9),(9,9);
        // 10, 11: rows 1..6 and the diagonal (PAPX loops).
        bool a_used = false;
        if (j < 6)
          a_used = i < 6;
        if (j == 6)
          a_used = i == 6;
        if (j == 7)
          a_used = i == 6 || i == 7;
        if (j == 8)
          a_used = i == 7 || i == 8;
        if (j >= 9)
          a_used = i < 6 || i == j;
        if (!a_used) {
          EXPECT_EQ(c.a(i, j), 0.0) << i << "," << j;
        }
      }
    }
  }
  const ChannelRef<6> z(kHeaveRiccati);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const bool s_used = (i < 2 || i == 4) && (j < 2 || j == 4);
      if (!s_used) {
        EXPECT_EQ(z.s(i, j), 0.0);
      }
      bool a_used = false;  // PAPZ
      if (j < 2)
        a_used = i < 2;
      if (j == 2)
        a_used = i == 2;
      if (j == 3)
        a_used = i == 2 || i == 3;
      if (j == 4)
        a_used = i == 3 || i == 4;
      if (j == 5)
        a_used = i < 2 || i == 5;
      if (!a_used) {
        EXPECT_EQ(z.a(i, j), 0.0);
      }
    }
  }
  const ChannelRef<5> r(kYawRiccati);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      if (i == 4 || j == 4) {
        EXPECT_EQ(r.s(i, j), 0.0);  // UPBR: J, K = 1..4
      }
      bool a_used = j == 0 || j == 2 || j == 4;  // PAPR columns 1, 3, 5 full
      if (j == 1)
        a_used = i < 2;
      if (j == 3)
        a_used = i == 3;
      // APUR: rows 1, 2 skip column 4; rows 3, 4 skip column 2; row 5 only (5,5).
      if (i < 2 && j == 3)
        a_used = false;
      if ((i == 2 || i == 3) && j == 1)
        a_used = false;
      if (i == 4)
        a_used = j == 4;
      if (!a_used) {
        EXPECT_EQ(r.a(i, j), 0.0) << i << "," << j;
      }
    }
  }
}

// S = B R2^-1 B^T with B = [B_v; B_d; 0] as STATE4 uses them (B_d = e_9 on the acceleration
// control for X/Y, e_5 for heave, e_4 for yaw): ties BRB*VEC to BV* and R2I*.
TEST(NonlinearData, ControlWeightIsBR2InverseBT) {
  struct Case {
    const RiccatiChannelData<11>& ric;
    const TiltChannelFilterData& f;
  };
  for (const Case& c : {Case{kSurgeRiccati, kSurgeFilter}, Case{kSwayRiccati, kSwayFilter}}) {
    Md b = Md::Zero(11, 2);
    b.topRows(6) = column_major(c.f.vestibular_input, 6, 2);
    b(8, 1) = 1.0;
    const Md r2i = Eigen::Vector2d(static_cast<double>(c.f.control_weight_inverse[0]),
                                   static_cast<double>(c.f.control_weight_inverse[1]))
                       .asDiagonal();
    const Md s = unpack_1based(c.ric.control_weight, 11);
    EXPECT_LT((b * r2i * b.transpose() - s).cwiseAbs().maxCoeff(), 2e-5);
  }
  Md bz = Md::Zero(6, 1);
  bz(0, 0) = static_cast<double>(kHeaveFilter.vestibular_input[0]);
  bz(1, 0) = static_cast<double>(kHeaveFilter.vestibular_input[1]);
  bz(4, 0) = 1.0;
  EXPECT_LT(
      (bz * bz.transpose() - unpack_1based(kHeaveRiccati.control_weight, 6)).cwiseAbs().maxCoeff(),
      2e-5);
  Md br = Md::Zero(5, 1);
  for (int i = 0; i < 3; ++i)
    br(i, 0) = static_cast<double>(kYawFilter.vestibular_input[static_cast<std::size_t>(i)]);
  br(3, 0) = 1.0;
  const double r2ir = static_cast<double>(kYawFilter.control_weight_inverse);
  EXPECT_LT((r2ir * br * br.transpose() - unpack_1based(kYawRiccati.control_weight, 5))
                .cwiseAbs()
                .maxCoeff(),
            2e-5);
}

struct ResidualFigures {
  double vs_r1;     // ||res||_F / ||R1'||_F
  double vs_terms;  // ||res||_F / (||A'^T P|| + ||P A'|| + ||P S P|| + ||R1'||)
};

template <int N>
ResidualFigures residual_figures(const RiccatiChannelData<N>& d, const char* name) {
  const ChannelRef<N> c(d);
  const Md res = mcc::test::nl::riccati_residual(c.a, c.s, c.r1, c.p0, 0.0);
  // The normwise relative residual of the ARE (its four terms cancel): the scale the printed
  // precision of the data acts on.
  const double terms =
      2.0 * (c.a.transpose() * c.p0).norm() + (c.p0 * c.s * c.p0).norm() + c.r1.norm();
  const ResidualFigures f{res.norm() / c.r1.norm(), res.norm() / terms};
  std::printf("[ figures ] %s: ||ARE residual||_F / ||R1'||_F = %.3e, / term scale = %.3e\n", name,
              f.vs_r1, f.vs_terms);
  return f;
}

// Eq. (4.2) at alpha = 0: the coded initial P solves the ARE with the coded A', S, R1'.
// Heave: relative to ||R1'|| its residual is 2.3e-3. PZVEC is large (||P|| ~ 2.7e3) and S is
// printed with 7 significant digits, so the P S P term alone carries ~ ||P||^2 * 5e-7 ~ 1 of
// rounding (||R1'|| = 566): setting S and A' column 6 to the exact B_v = 2 -+ 0.2*sqrt(2) gives
// 8e-6. The normwise residual (against the terms that cancel) is below 1e-3 for every channel.
TEST(NonlinearData, InitialSolutionSolvesTheRiccatiEquation) {
  const ResidualFigures x = residual_figures(kSurgeRiccati, "surge");
  const ResidualFigures y = residual_figures(kSwayRiccati, "sway");
  const ResidualFigures z = residual_figures(kHeaveRiccati, "heave");
  const ResidualFigures r = residual_figures(kYawRiccati, "yaw");
  EXPECT_LT(x.vs_r1, 1e-3);
  EXPECT_LT(y.vs_r1, 1e-3);
  EXPECT_LT(r.vs_r1, 1e-3);
  EXPECT_LT(z.vs_r1, 3e-3);
  for (const ResidualFigures& f : {x, y, z, r})
    EXPECT_LT(f.vs_terms, 1e-3);
}

// The exact stabilising ARE solution (Newton-Kleinman from P0, Lyapunov equations solved by
// Kronecker products, in double) lies within 1e-3 (relative, Frobenius) of the coded P.
template <int N>
double distance_to_exact_solution(const RiccatiChannelData<N>& d, const char* name) {
  const ChannelRef<N> c(d);
  Md p = c.p0;
  const Md eye = Md::Identity(N, N);
  for (int it = 0; it < 20; ++it) {
    const Md acl = c.a - c.s * p;
    // acl^T X + X acl = -(R1' + P S P):  (I (x) acl^T + acl^T (x) I) vec(X) = vec(rhs).
    Md k = Md::Zero(N * N, N * N);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        for (int q = 0; q < N; ++q)
          for (int l = 0; l < N; ++l)
            k(i * N + q, j * N + l) = eye(i, j) * acl(l, q) + acl(j, i) * eye(q, l);
    Md rhs = -(c.r1 + p * c.s * p);
    const Eigen::VectorXd x =
        k.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), N * N));
    p = Eigen::Map<const Md>(x.data(), N, N);
    p = 0.5 * (p + p.transpose()).eval();
  }
  EXPECT_LT(mcc::test::nl::riccati_residual(c.a, c.s, c.r1, p, 0.0).norm(), 1e-6);
  const Eigen::EigenSolver<Md> es(c.a - c.s * p);
  EXPECT_LT(es.eigenvalues().real().maxCoeff(), 0.0);  // the stabilising solution
  const double rel = (p - c.p0).norm() / c.p0.norm();
  std::printf("[ figures ] %s: ||P_exact - P_coded||_F / ||P_coded||_F = %.3e\n", name, rel);
  return rel;
}

TEST(NonlinearData, InitialSolutionIsNearTheExactStabilisingSolution) {
  EXPECT_LT(distance_to_exact_solution(kSurgeRiccati, "surge"), 1e-3);
  EXPECT_LT(distance_to_exact_solution(kSwayRiccati, "sway"), 1e-3);
  EXPECT_LT(distance_to_exact_solution(kHeaveRiccati, "heave"), 1e-3);
  EXPECT_LT(distance_to_exact_solution(kYawRiccati, "yaw"), 1e-3);
}

// Eq. (4.9) as STATE4 computes it, in double, and the Eq. (4.10) closed-loop matrix.
Md tilt_channel_closed_loop(const RiccatiChannelData<11>& ric, const TiltChannelFilterData& f) {
  const Md p = unpack_1based(ric.initial_solution, 11);
  const Md av = column_major(f.vestibular_matrix, 6, 6);
  const Md bv = column_major(f.vestibular_input, 6, 2);
  const double r2i[2] = {static_cast<double>(f.control_weight_inverse[0]),
                         static_cast<double>(f.control_weight_inverse[1])};
  Md k1(2, 6), k2(2, 3);
  for (int j = 0; j < 6; ++j) {
    double s0 = 0.0, s1 = 0.0;
    for (int i = 0; i < 6; ++i) {
      s0 += bv(i, 0) * p(i, j);
      s1 += bv(i, 1) * p(i, j);
    }
    k1(0, j) = r2i[0] * (s0 + static_cast<double>(f.cross_weight[static_cast<std::size_t>(j)]));
    k1(1, j) = r2i[1] * (s1 + p(8, j));
  }
  for (int j = 0; j < 3; ++j) {
    double s0 = 0.0, s1 = 0.0;
    for (int i = 0; i < 6; ++i) {
      s0 += bv(i, 0) * p(i, j + 6);
      s1 += bv(i, 1) * p(i, j + 6);
    }
    k2(0, j) = r2i[0] * s0;
    k2(1, j) = r2i[1] * (s1 + p(8, j + 6));
  }
  Md ad = Md::Zero(3, 3);
  ad(0, 1) = 1.0;
  ad(1, 2) = 1.0;
  Md bd = Md::Zero(3, 2);
  bd(2, 1) = 1.0;
  Md acl(9, 9);
  acl.topLeftCorner(6, 6) = av - bv * k1;
  acl.topRightCorner(6, 3) = -bv * k2;
  acl.bottomLeftCorner(3, 6) = -bd * k1;
  acl.bottomRightCorner(3, 3) = ad - bd * k2;
  // The float gains of the code under test agree with this double transcription.
  TiltChannelFilter filter(f);
  filter.update_gains(unpack_1based(ric.initial_solution, 11).cast<float>());
  EXPECT_LT((filter.k1().cast<double>() - k1).cwiseAbs().maxCoeff(),
            1e-4 * k1.cwiseAbs().maxCoeff());
  EXPECT_LT((filter.k2().cast<double>() - k2).cwiseAbs().maxCoeff(),
            1e-4 * k2.cwiseAbs().maxCoeff());
  return acl;
}

double max_real_part(const Md& a, const char* name) {
  const Eigen::EigenSolver<Md> es(a);
  const double m = es.eigenvalues().real().maxCoeff();
  std::printf("[ figures ] %s closed loop (Eq. 4.10): max Re(lambda) = %.4f\n", name, m);
  return m;
}

TEST(NonlinearData, ClosedLoopOfEq410IsStable) {
  EXPECT_LT(max_real_part(tilt_channel_closed_loop(kSurgeRiccati, kSurgeFilter), "surge"), 0.0);
  EXPECT_LT(max_real_part(tilt_channel_closed_loop(kSwayRiccati, kSwayFilter), "sway"), 0.0);

  {  // Heave: x_e(2), x_d(3); K1Z, K2Z(3), R2 = 1.
    const Md p = unpack_1based(kHeaveRiccati.initial_solution, 6);
    const Md av = column_major(kHeaveFilter.vestibular_matrix, 2, 2);
    Md bv(2, 1);
    bv << static_cast<double>(kHeaveFilter.vestibular_input[0]),
        static_cast<double>(kHeaveFilter.vestibular_input[1]);
    Md k1(1, 2), k2(1, 3);
    for (int j = 0; j < 2; ++j)
      k1(0, j) = bv(0, 0) * p(0, j) + bv(1, 0) * p(1, j) + p(4, j);
    for (int j = 0; j < 3; ++j)
      k2(0, j) = bv(0, 0) * p(0, j + 2) + bv(1, 0) * p(1, j + 2) + p(4, j + 2);
    Md acl = Md::Zero(5, 5);
    acl.topLeftCorner(2, 2) = av - bv * k1;
    acl.topRightCorner(2, 3) = -bv * k2;
    acl(2, 3) = 1.0;
    acl(3, 4) = 1.0;
    acl.block(4, 0, 1, 2) = -k1;
    acl.block(4, 2, 1, 3) = -k2;
    EXPECT_LT(max_real_part(acl, "heave"), 0.0);
    HeaveFilter filter(kHeaveFilter);
    filter.update_gains(p.cast<float>());
    EXPECT_NEAR(static_cast<double>(filter.k2()(2)), k2(0, 2), 1e-4 * std::abs(k2(0, 2)));
  }
  {  // Yaw: x_e(3), x_d = psi; K1R with DQCR, R2IR.
    const Md p = unpack_1based(kYawRiccati.initial_solution, 5);
    const Md av = column_major(kYawFilter.vestibular_matrix, 3, 3);
    Md bv(3, 1);
    for (int i = 0; i < 3; ++i)
      bv(i, 0) = static_cast<double>(kYawFilter.vestibular_input[static_cast<std::size_t>(i)]);
    const double r2i = static_cast<double>(kYawFilter.control_weight_inverse);
    Md k1(1, 3);
    for (int j = 0; j < 3; ++j)
      k1(0, j) = r2i * (bv(0, 0) * p(0, j) + bv(1, 0) * p(1, j) + bv(2, 0) * p(2, j) + p(3, j) +
                        static_cast<double>(kYawFilter.cross_weight[static_cast<std::size_t>(j)]));
    const double k2 =
        r2i * (bv(0, 0) * p(0, 3) + bv(1, 0) * p(1, 3) + bv(2, 0) * p(2, 3) + p(3, 3));
    Md acl = Md::Zero(4, 4);
    acl.topLeftCorner(3, 3) = av - bv * k1;
    acl.topRightCorner(3, 1) = -bv * k2;
    acl.block(3, 0, 1, 3) = -k1;
    acl(3, 3) = -k2;
    EXPECT_LT(max_real_part(acl, "yaw"), 0.0);
    YawFilter filter(kYawFilter);
    filter.update_gains(p.cast<float>());
    EXPECT_NEAR(static_cast<double>(filter.k2()), k2, 1e-4 * std::abs(k2));
  }
}

}  // namespace

#pragma once
// Double-precision references for the nonlinear-algorithm tests: the WINIT4 data unpacked
// independently of the code under test (straight from the packed index formula), and a
// dense transcription of the listing's NFIL* loop.

#include <cmath>

#include <Eigen/Dense>

#include "mcc/algo/nonlinear/nonlinear_params.hpp"

namespace mcc::test::nl {

using Md = Eigen::MatrixXd;
using Vd = Eigen::VectorXd;

// WINIT4: X(I,J) = XVEC((J-1)*N-J*(J-1)/2+I) for I >= J, X(J,I) = X(I,J) (1-based).
template <std::size_t K>
Md unpack_1based(const std::array<float, K>& packed, int n) {
  Md m(n, n);
  for (int J = 1; J <= n; ++J) {
    for (int I = J; I <= n; ++I) {
      const int idx = (J - 1) * n - J * (J - 1) / 2 + I;
      m(I - 1, J - 1) = static_cast<double>(packed[static_cast<std::size_t>(idx - 1)]);
      m(J - 1, I - 1) = m(I - 1, J - 1);
    }
  }
  return m;
}

// DATA fills column by column: element (I,J) is entry (J-1)*rows + I.
template <std::size_t K>
Md column_major(const std::array<float, K>& data, int rows, int cols) {
  Md m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) {
      m(i, j) = static_cast<double>(data[static_cast<std::size_t>(j * rows + i)]);
    }
  }
  return m;
}

template <int N>
struct ChannelRef {
  Md a, s, r1, p0, z;
  double mu, alpha_max;
  explicit ChannelRef(const algo::nonlinear::RiccatiChannelData<N>& d)
      : a(column_major(d.system_matrix, N, N)),
        s(unpack_1based(d.control_weight, N)),
        r1(unpack_1based(d.state_weight, N)),
        p0(unpack_1based(d.initial_solution, N)),
        z(unpack_1based(d.excitatory, N)),
        mu(static_cast<double>(d.learning_rate)),
        alpha_max(static_cast<double>(d.alpha_max)) {}
};

// Eq. (4.2): (A'+aI)^T P + P (A'+aI) - P S P + R1'.
inline Md riccati_residual(const Md& a, const Md& s, const Md& r1, const Md& p, double alpha) {
  const Md aa = a + alpha * Md::Identity(a.rows(), a.cols());
  return aa.transpose() * p + p * aa - p * s * p + r1;
}

// The listing's NFIL* loop, dense, as it reads (APX(I,I) = APXO(I) + ALPX; per presentation
// SP = S P, PA = P A', E = P (S P) - PA^T - PA - R1', v = E z, p = P z, APU = A' v z^T,
// UAP = v z^T A', UPB = v p^T S, P(I,J) += MU*(SUMP + SUMPT) for I <= J, mirrored).
inline void listing_nfil(Md& p, const Md& a0, const Md& s, const Md& r1, const Md& zmat, double mu,
                         double alpha, int presentations) {
  const int n = static_cast<int>(p.rows());
  Md a = a0;
  for (int i = 0; i < n; ++i)
    a(i, i) = a0(i, i) + alpha;
  for (int l = 0; l < presentations; ++l) {
    const Vd z = zmat.row(l).transpose();
    const Md sp = s * p;
    const Md pa = p * a;
    Md e(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = i; j < n; ++j) {
        double sum = 0.0;
        for (int k = 0; k < n; ++k)
          sum += p(i, k) * sp(k, j);
        e(i, j) = sum - pa(j, i) - pa(i, j) - r1(i, j);
        e(j, i) = e(i, j);
      }
    }
    const Vd u = e * z;   // UX: the error signal v
    const Vd pz = p * z;  // PZX
    const Md apu = (a * u) * z.transpose();
    const Md uap = u * (z.transpose() * a);
    const Md upb = u * (pz.transpose() * s);
    for (int i = 0; i < n; ++i) {
      for (int j = i; j < n; ++j) {
        const double sump = apu(i, j) + uap(i, j) - upb(i, j);
        const double sumpt = i != j ? apu(j, i) + uap(j, i) - upb(j, i) : sump;
        p(i, j) = p(i, j) + mu * (sump + sumpt);
        p(j, i) = p(i, j);
      }
    }
  }
}

}  // namespace mcc::test::nl

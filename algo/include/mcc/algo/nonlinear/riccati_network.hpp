#pragma once
// Real-time neurocomputing solver of the Riccati equation (NFILX / NFILY / NFILZ / NFILR,
// listings 8.9-8.12; Section 4.1, Eq. 4.2-4.6; the structured neural network of Ham and Collins).
//
// Per step, with the prescribed nonlinearity alpha (Eq. 4.1, computed and clamped by the
// caller), A'_a = A' + alpha*I, and for presentations L = 1..n_p of the excitatory vector z =
// row L of Z:
//   p  = P z
//   v  = [P S P - A'_a^T P - P A'_a - R1'] z                                   (Eq. 4.3)
//   dP = A'_a v z^T + v z^T A'_a - v p^T S                                     (Eq. 4.5)
//   P <- P + MU (dP + dP^T)        (the listing adds SUMP + SUMPT for I <= J and mirrors P)
//
// The listing forms the error matrix E and the products S P, P A', A' v z^T, v z^T A', v p^T S
// (O(n^3) per presentation, with hand-coded sparsity). E z never needs E:
//   v  = P (S p - A'_a z) - A'_a^T p - R1' z
//   w  = A'_a v,  u = A'_a^T z - S p
//   dP + dP^T = w z^T + z w^T + v u^T + u v^T
// which is O(n^2). A'z, A'^T z and R1'z depend only on the (constant) excitatory vectors and are
// tabulated once; alpha enters as alpha*z, alpha*p and alpha*v. The update is evaluated as
// (w_i z_j + z_i w_j) + (v_i u_j + u_i v_j), which is bit-symmetric in (i, j) (the listing
// enforces symmetry by mirroring).
//
// Storage: Np >= N rows/columns. The padding (11 -> 12 for the surge and sway channels) lets the
// fixed-size Eigen kernels use whole SSE packets. Padding rows and columns of A', S, R1', Z and
// P are zero, alpha is added to the first N diagonal entries only, and every padded entry of
// p, v, w, u is then exactly zero, so the padding of P stays exactly zero (tested).

#include <algorithm>
#include <array>

#include <Eigen/Core>

#include "mcc/algo/nonlinear/nonlinear_params.hpp"

namespace mcc::algo::nonlinear {

template <int N, int Np = N>
class RiccatiNetwork {
  static_assert(Np >= N, "padding cannot remove states");

 public:
  static constexpr int kStates = N;
  static constexpr int kStorage = Np;
  using Matrix = Eigen::Matrix<float, Np, Np>;
  using Vector = Eigen::Matrix<float, Np, 1>;

  // learning_rate: MU at the configured DT (learning_rate_at). P starts at the data's P(0).
  RiccatiNetwork(const RiccatiChannelData<N>& data, float learning_rate) noexcept
      : mu_(learning_rate) {
    constexpr auto n = static_cast<std::size_t>(N);
    const ColumnMajor<N> s = unpack_symmetric<N>(data.control_weight);
    const ColumnMajor<N> r1 = unpack_symmetric<N>(data.state_weight);
    const ColumnMajor<N> p0 = unpack_symmetric<N>(data.initial_solution);
    const ColumnMajor<N> z = unpack_symmetric<N>(data.excitatory);
    a_.setZero();
    s_.setZero();
    r1_.setZero();
    p0_.setZero();
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        const auto r = static_cast<Eigen::Index>(i), c = static_cast<Eigen::Index>(j);
        a_(r, c) = data.system_matrix[j * n + i];
        s_(r, c) = s[j * n + i];
        r1_(r, c) = r1[j * n + i];
        p0_(r, c) = p0[j * n + i];
      }
    }
    at_ = a_.transpose();
    for (std::size_t l = 0; l < n; ++l) {
      Vector zl = Vector::Zero();
      // Row L of Z (ZX(L,J), J = 1..N).
      for (std::size_t j = 0; j < n; ++j)
        zl(static_cast<Eigen::Index>(j)) = z[j * n + l];
      z_[l] = zl;
      a_z_[l] = a_ * zl;
      at_z_[l] = at_ * zl;
      r1_z_[l] = r1_ * zl;
    }
    p_ = p0_;
  }

  // RESET: P from the P*VEC data (NEWOPT4 MODE 1).
  void reset() noexcept { p_ = p0_; }

  // Number of presentations actually used for a request (>= 1): clamped to N.
  static constexpr int clamp_presentations(int requested) noexcept {
    return std::min(std::max(requested, 1), N);
  }

  // One NFIL* call with alpha already clamped. presentations must be in 1..N.
  void update(float alpha, int presentations) noexcept {
    const int count = clamp_presentations(presentations);
    for (int l = 0; l < count; ++l) {
      const auto li = static_cast<std::size_t>(l);
      const Vector& z = z_[li];
      const Vector p = p_ * z;
      const Vector sp = s_ * p;
      // A'_a z = A'z + alpha z;  v = P(S p - A'_a z) - (A'^T p + alpha p) - R1' z.
      const Vector sp_minus_az = sp - (a_z_[li] + alpha * z);
      const Vector v = p_ * sp_minus_az - (at_ * p + alpha * p) - r1_z_[li];
      const Vector w = a_ * v + alpha * v;
      const Vector u = (at_z_[li] + alpha * z) - sp;
      for (int j = 0; j < N; ++j) {
        const float zj = z(j), wj = w(j), uj = u(j), vj = v(j);
        p_.col(j) += mu_ * ((w * zj + z * wj) + (v * uj + u * vj));
      }
    }
  }

  const Matrix& solution() const noexcept { return p_; }
  const Matrix& initial_solution() const noexcept { return p0_; }
  // A' at alpha = 0, S, R1' and the excitatory vector of presentation l (0-based), padded.
  const Matrix& system_matrix() const noexcept { return a_; }
  const Matrix& control_weight() const noexcept { return s_; }
  const Matrix& state_weight() const noexcept { return r1_; }
  const Vector& excitatory(int l) const noexcept { return z_[static_cast<std::size_t>(l)]; }
  float learning_rate() const noexcept { return mu_; }

  // For tests: start from an arbitrary (symmetric, padding-zero) P.
  void set_solution(const Matrix& p) noexcept { p_ = p; }

 private:
  Matrix a_, at_, s_, r1_, p0_, p_;
  std::array<Vector, static_cast<std::size_t>(N)> z_, a_z_, at_z_, r1_z_;
  float mu_;
};

}  // namespace mcc::algo::nonlinear

#pragma once
// One optimal motion-cueing filter W(s) of OFIL3 (listing 8.13): Eq. (3.1) realised in the
// observable canonical form of Eq. (3.2) and integrated with the listing's 2nd-order
// Runge-Kutta scheme.
//
//   W(s) = (b_n s^n + ... + b_1 s + b_0) / (s^n + a_{n-1} s^{n-1} + ... + a_0)
//   x_i' = -a_{n-i} x_1 + x_{i+1} + (b_{n-i} - a_{n-i} b_n) u      (x_{n+1} = 0)
//   y    = x_1 + b_n u
//
// The listing's step (blocks C1..C8), with XO the old state, UO the old input (A2NO/BADNO)
// and U the new one (A2N/BADN):
//   stage 1 (B1, C1, ...): k1 = DT * f(XO, UO)
//   stage 2 (B2, C2, ...): k2 = DT * f(XO + k1, U)
//   X = XO + 0.5 * (k1 + k2)
// i.e. Heun's method with the input taken at both ends of the step. The floating-point
// operations are performed in the listing's order (left to right), so a float build gives
// the same numbers as the single-precision listing.

#include <array>
#include <cstddef>

namespace mcc::algo {

// Coefficients of Eq. (3.1) in the listing's order: numerator b_n..b_0 (e.g. R1N6..R1N0),
// monic denominator a_{n-1}..a_0 (e.g. R1D5..R1D0).
template <std::size_t N>
struct TransferFunction {
  static constexpr std::size_t order = N;
  std::array<float, N + 1> num;  // b_n, b_{n-1}, ..., b_0
  std::array<float, N> den;      // a_{n-1}, ..., a_0

  float feedthrough() const noexcept { return num[0]; }  // b_n (R1N6, ..., H1N4)
};

// The input vector B of Eq. (3.2), B_i = b_{n-1-i} - a_{n-1-i} * b_n (e.g. R1N5-R1D5*R1N6),
// in float, exactly as the listing forms it on every line.
template <std::size_t N>
constexpr std::array<float, N> input_vector(const TransferFunction<N>& w) noexcept {
  std::array<float, N> b{};
  for (std::size_t i = 0; i < N; ++i)
    b[i] = w.num[i + 1] - w.den[i] * w.num[0];
  return b;
}

template <std::size_t N>
class ObservableCanonicalFilter {
 public:
  static_assert(N >= 1, "a filter has at least one state");

  constexpr explicit ObservableCanonicalFilter(const TransferFunction<N>& w) noexcept
      : a_(w.den), b_(input_vector(w)), bn_(w.num[0]) {}

  // The RESET branch of WASHOPT3: X1O..X6O = 0 (the old input is zeroed by the caller's
  // A2NO/BADNO, passed in as u_old).
  constexpr void reset() noexcept { x_ = {}; }

  // One OFIL3 block: advances the state from (u_old, x) to (u, x') and returns
  // y = XX1 + b_n * u. The caller keeps UO (the listing's shared A2NO / BADNO).
  float step(float u_old, float u, float dt) noexcept {
    std::array<float, N> k1;
    for (std::size_t i = 0; i + 1 < N; ++i)
      k1[i] = dt * (-(a_[i] * x_[0]) + x_[i + 1] + b_[i] * u_old);
    k1[N - 1] = dt * (-(a_[N - 1] * x_[0]) + b_[N - 1] * u_old);

    const float x0_pred = x_[0] + k1[0];  // X1O + B1
    std::array<float, N> k2;
    for (std::size_t i = 0; i + 1 < N; ++i) {
      k2[i] = dt * (-(a_[i] * x0_pred) + x_[i + 1] + k1[i + 1] + b_[i] * u);
    }
    k2[N - 1] = dt * (-(a_[N - 1] * x0_pred) + b_[N - 1] * u);

    for (std::size_t i = 0; i < N; ++i)
      x_[i] = x_[i] + 0.5f * (k1[i] + k2[i]);
    return x_[0] + bn_ * u;
  }

  const std::array<float, N>& state() const noexcept { return x_; }

 private:
  std::array<float, N> a_;    // a_{n-1} .. a_0
  std::array<float, N> b_;    // B of Eq. (3.2)
  float bn_;                  // b_n: direct feedthrough
  std::array<float, N> x_{};  // X1O .. XnO (after a step: XX1 .. Xn, the same storage)
};

}  // namespace mcc::algo

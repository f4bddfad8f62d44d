#pragma once
// STATE4 (listing 8.16): the feedback partitions K1, K2, K3 of Eq. (4.9) from the present
// Riccati solution P, and the state equations of Eq. (4.10), integrated with the listing's
// 2nd-order Runge-Kutta (Heun) scheme:
//   XI1 = DT * f(XO,       A2NO)        (input of the previous step)
//   XI2 = DT * f(XO + XI1, A2N)         (input of this step)
//   X   = XO + 0.5 * (XI1 + XI2)
// The platform part x_d of each channel is a chain of integrators driven by the platform
// command u_s of Eq. (4.7): for the translational channels x_d = (integral of position,
// position, velocity) with x_d' = A_d x_d + B_d u_s, A_d = [0 1 0; 0 0 1; 0 0 0],
// B_d = [0 0; 0 0; 0 1] (only the acceleration, control 2, enters); for yaw x_d = angle,
// A_d = 0, B_d = 1.
//
// Eq. (4.9) as the listing computes it (K = R2^-1 [B_v^T P_1. + B_d^T P_2. + ...]):
//  - surge/pitch, sway/roll: K1 row 1 (tilt rate) carries D_v^T Q C_v (DQC*); row 2
//    (acceleration) carries P(9, .) through B_d. K3 has NO -D_v^T Q C_v term: Eq. (4.9) writes
//    one, the listing omits it for X and Y (the listing wins, as its gains were the ones
//    flown; the closed loop built from these partitions is stable, see the tests).
//  - heave: no R2 in the listing (unity) and no D_v terms.
//  - yaw: K1 with +DQCR, K3 with -DQDR (D_v^T Q D_v), scaled by R2IR.
// Eq. (4.10) uses -B_v (I + K3) u_A; the "I" is the unit vector of the acceleration control
// (BK3X = BVX(.,1)*K3X(1) + BVX(.,2)*(1 + K3X(2))), a scalar 1 for heave and yaw.

#include <Eigen/Core>

#include "mcc/algo/nonlinear/nonlinear_params.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo::nonlinear {

// The 9th-order surge/pitch (XX) or sway/roll (XY) filter of STATE4.
class TiltChannelFilter {
 public:
  using State = Eigen::Matrix<float, 9, 1>;
  using Mat6 = Eigen::Matrix<float, 6, 6>;
  using Vec6 = Eigen::Matrix<float, 6, 1>;

  explicit TiltChannelFilter(const TiltChannelFilterData& d) noexcept
      : av_(Eigen::Map<const Mat6>(d.vestibular_matrix.data())),
        bv_(Eigen::Map<const Eigen::Matrix<float, 6, 2>>(d.vestibular_input.data())),
        dqc_(Eigen::Map<const Vec6>(d.cross_weight.data())),
        r2i_(d.control_weight_inverse[0], d.control_weight_inverse[1]) {}

  // RESET: XXO / XYO = 0.
  void reset() noexcept { x_.setZero(); }

  // Eq. (4.9) from P (11x11, or its padded storage): K1X, K2X, K3X and ABK1X, BK2X, BK3X.
  template <class Derived>
  void update_gains(const Eigen::MatrixBase<Derived>& p) noexcept {
    // K1(1,J) = R2I(1)*(BV(.,1)^T P(1:6,J) + DQC(J));  K1(2,J) = R2I(2)*(BV(.,2)^T P(1:6,J) +
    // P(9,J))
    Eigen::Matrix<float, 2, 6> k1 = bv_.transpose() * p.template block<6, 6>(0, 0);
    k1.row(0) += dqc_.transpose();
    k1.row(1) += p.template block<1, 6>(8, 0);
    k1_ = r2i_.asDiagonal() * k1;
    Eigen::Matrix<float, 2, 3> k2 = bv_.transpose() * p.template block<6, 3>(0, 6);
    k2.row(1) += p.template block<1, 3>(8, 6);
    k2_ = r2i_.asDiagonal() * k2;
    Vec2 k3 = bv_.transpose() * p.template block<6, 1>(0, 10);
    k3(1) += p(8, 10);
    k3_ = r2i_.asDiagonal() * k3;
    abk1_ = av_ - bv_ * k1_;
    bk2_ = bv_ * k2_;
    bk3_ = bv_.col(0) * k3_(0) + bv_.col(1) * (1.0f + k3_(1));
  }

  // Eq. (4.10), one RK2 step with the previous input u_old (A2NO) and the present one (A2N).
  void step(float u_old, float u, float dt) noexcept {
    const State xi1 = dt * derivative(x_, u_old);
    const State xi2 = dt * derivative(x_ + xi1, u);
    x_ = x_ + 0.5f * (xi1 + xi2);
  }

  // Eq. (4.7), INTEG4: u_s = -K1 x_e - K2 x_d - K3 u_A. Element 0 is the tilt rate (BSDT),
  // element 1 the platform acceleration (ASI).
  Vec2 control(float u) const noexcept {
    return -k1_ * x_.head<6>() - k2_ * x_.tail<3>() - k3_ * u;
  }

  const State& state() const noexcept { return x_; }
  const Eigen::Matrix<float, 2, 6>& k1() const noexcept { return k1_; }
  const Eigen::Matrix<float, 2, 3>& k2() const noexcept { return k2_; }
  const Vec2& k3() const noexcept { return k3_; }

 private:
  State derivative(const State& x, float u) const noexcept {
    State d;
    d.head<6>() = abk1_ * x.head<6>() - bk2_ * x.tail<3>() - bk3_ * u;
    d(6) = x(7);
    d(7) = x(8);
    d(8) = -k1_.row(1).dot(x.head<6>()) - k2_.row(1).dot(x.tail<3>()) - k3_(1) * u;
    return d;
  }

  Mat6 av_;                                                              // AV*
  Eigen::Matrix<float, 6, 2> bv_;                                        // BV*
  Vec6 dqc_;                                                             // DQC*
  Vec2 r2i_;                                                             // R2I*
  Eigen::Matrix<float, 2, 6> k1_ = Eigen::Matrix<float, 2, 6>::Zero();   // K1*
  Eigen::Matrix<float, 2, 3> k2_ = Eigen::Matrix<float, 2, 3>::Zero();   // K2*
  Vec2 k3_ = Vec2::Zero();                                               // K3*
  Mat6 abk1_ = Mat6::Zero();                                             // ABK1*
  Eigen::Matrix<float, 6, 3> bk2_ = Eigen::Matrix<float, 6, 3>::Zero();  // BK2*
  Vec6 bk3_ = Vec6::Zero();                                              // BK3*
  State x_ = State::Zero();  // XX / XY (= XXO after STATE4)
};

// The 5th-order heave filter of STATE4 (XZ): x_e(2), x_d = (integral of z, z, zd).
class HeaveFilter {
 public:
  using State = Eigen::Matrix<float, 5, 1>;

  explicit HeaveFilter(const HeaveFilterData& d) noexcept
      : av_(Eigen::Map<const Eigen::Matrix2f>(d.vestibular_matrix.data())),
        bv_(d.vestibular_input[0], d.vestibular_input[1]) {}

  void reset() noexcept { x_.setZero(); }

  // K1Z(J) = BVZ^T PZ(1:2,J) + PZ(5,J); K2Z (3 elements: the listing declares 2), K3Z.
  template <class Derived>
  void update_gains(const Eigen::MatrixBase<Derived>& p) noexcept {
    k1_ =
        (bv_.transpose() * p.template block<2, 2>(0, 0) + p.template block<1, 2>(4, 0)).transpose();
    k2_ =
        (bv_.transpose() * p.template block<2, 3>(0, 2) + p.template block<1, 3>(4, 2)).transpose();
    k3_ = bv_.dot(p.template block<2, 1>(0, 5)) + p(4, 5);
    abk1_ = av_ - bv_ * k1_.transpose();
  }

  void step(float u_old, float u, float dt) noexcept {
    const State xi1 = dt * derivative(x_, u_old);
    const State xi2 = dt * derivative(x_ + xi1, u);
    x_ = x_ + 0.5f * (xi1 + xi2);
  }

  // ASI(3) = -K1Z x_e - K2Z x_d - K3Z A2N(3).
  float control(float u) const noexcept {
    return -k1_.dot(x_.head<2>()) - k2_.dot(x_.tail<3>()) - k3_ * u;
  }

  const State& state() const noexcept { return x_; }
  const Vec2& k1() const noexcept { return k1_; }
  const Vec3& k2() const noexcept { return k2_; }
  float k3() const noexcept { return k3_; }

 private:
  State derivative(const State& x, float u) const noexcept {
    State d;
    d.head<2>() = abk1_ * x.head<2>() - bv_ * (k2_.dot(x.tail<3>())) - bv_ * ((1.0f + k3_) * u);
    d(2) = x(3);
    d(3) = x(4);
    d(4) = -k1_.dot(x.head<2>()) - k2_.dot(x.tail<3>()) - k3_ * u;
    return d;
  }

  Eigen::Matrix2f av_;      // AVZ
  Vec2 bv_;                 // BVZ
  Vec2 k1_ = Vec2::Zero();  // K1Z
  Vec3 k2_ = Vec3::Zero();  // K2Z
  float k3_ = 0.0f;         // K3Z
  Eigen::Matrix2f abk1_ = Eigen::Matrix2f::Zero();
  State x_ = State::Zero();  // XZ
};

// The 4th-order yaw filter of STATE4 (XR): x_e(3), x_d = psi.
class YawFilter {
 public:
  using State = Eigen::Matrix<float, 4, 1>;

  explicit YawFilter(const YawFilterData& d) noexcept
      : av_(Eigen::Map<const Mat3>(d.vestibular_matrix.data())),
        bv_(d.vestibular_input[0], d.vestibular_input[1], d.vestibular_input[2]),
        dqc_(d.cross_weight[0], d.cross_weight[1], d.cross_weight[2]),
        dqd_(d.input_cross_weight),
        r2i_(d.control_weight_inverse) {}

  void reset() noexcept { x_.setZero(); }

  // K1R(I) = R2IR*(BVR^T PR(1:3,I) + PR(4,I) + DQCR(I)); K2R; K3R with -DQDR.
  template <class Derived>
  void update_gains(const Eigen::MatrixBase<Derived>& p) noexcept {
    k1_ = r2i_ * ((bv_.transpose() * p.template block<3, 3>(0, 0) + p.template block<1, 3>(3, 0))
                      .transpose() +
                  dqc_);
    k2_ = r2i_ * (bv_.dot(p.template block<3, 1>(0, 3)) + p(3, 3));
    k3_ = r2i_ * (bv_.dot(p.template block<3, 1>(0, 4)) + p(3, 4) - dqd_);
    abk1_ = av_ - bv_ * k1_.transpose();
  }

  void step(float u_old, float u, float dt) noexcept {
    const State xi1 = dt * derivative(x_, u_old);
    const State xi2 = dt * derivative(x_ + xi1, u);
    x_ = x_ + 0.5f * (xi1 + xi2);
  }

  // BSDR(3) = -K1R x_e - K2R psi - K3R BADN(3).
  float control(float u) const noexcept { return -k1_.dot(x_.head<3>()) - k2_ * x_(3) - k3_ * u; }

  const State& state() const noexcept { return x_; }
  const Vec3& k1() const noexcept { return k1_; }
  float k2() const noexcept { return k2_; }
  float k3() const noexcept { return k3_; }

 private:
  State derivative(const State& x, float u) const noexcept {
    State d;
    d.head<3>() = abk1_ * x.head<3>() - bv_ * (k2_ * x(3)) - bv_ * ((1.0f + k3_) * u);
    d(3) = -k1_.dot(x.head<3>()) - k2_ * x(3) - k3_ * u;
    return d;
  }

  Mat3 av_;                 // AVR
  Vec3 bv_;                 // BVR
  Vec3 dqc_;                // DQCR
  float dqd_;               // DQDR
  float r2i_;               // R2IR
  Vec3 k1_ = Vec3::Zero();  // K1R
  float k2_ = 0.0f;         // K2R
  float k3_ = 0.0f;         // K3R
  Mat3 abk1_ = Mat3::Zero();
  State x_ = State::Zero();  // XR
};

}  // namespace mcc::algo::nonlinear

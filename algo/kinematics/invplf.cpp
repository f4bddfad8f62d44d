#include "mcc/algo/kinematics/invplf.hpp"

#include <algorithm>
#include <cmath>

namespace mcc::algo {

namespace {

// Residual and Jacobian of INVPLF's loop 17, for all six legs. `norms2` = |M|^2 + |S|^2.
void build_system(const PlatformGeometry& g, const LegVector& norms2, const Vec3& r,
                  const Vec3& euler, const LegVector& rli, Vec6& f, Mat6& jac) noexcept {
  const float p = euler.x(), t = euler.y(), s = euler.z();  // P = PHI, T = THETA, S = PSI
  const float sp = std::sin(p), cp = std::cos(p);
  const float st = std::sin(t), ct = std::cos(t);
  const float ss = std::sin(s), cs = std::cos(s);
  // L_SI (Eq. 2.1) = the transpose of the listing's A(3,3) (A(I,K) = L_SI(K,I)).
  Mat3 l;
  l << cs * ct, cs * st * sp - ss * cp, cs * st * cp + ss * sp,  //
      ss * ct, ss * st * sp + cs * cp, ss * st * cp - cs * sp,   //
      -st, ct * sp, ct * cp;
  const float x = r.x(), y = r.y(), z = r.z();
  const float r2 = x * x + y * y + z * z;
  for (int i = 0; i < 6; ++i) {
    const float xm = g.upper_bearings_s_m(0, i), ym = g.upper_bearings_s_m(1, i),
                zm = g.upper_bearings_s_m(2, i);
    const float xs = g.lower_bearings_i_m(0, i), ys = g.lower_bearings_i_m(1, i),
                zs = g.lower_bearings_i_m(2, i);
    // L*M: XM*A(1,K) + YM*A(2,K) + ZM*A(3,K), K = 1..3
    const float lm1 = xm * l(0, 0) + ym * l(0, 1) + zm * l(0, 2);
    const float lm2 = xm * l(1, 0) + ym * l(1, 1) + zm * l(1, 2);
    const float lm3 = xm * l(2, 0) + ym * l(2, 1) + zm * l(2, 2);
    const float dx = x - xs, dy = y - ys, dz = z - zs;
    const float raml = rli(i) + g.neutral_length_m;  // RAML = RLI + LENEUT
    f(i) = norms2(i) + r2 - raml * raml + 2.0f * dx * lm1 + 2.0f * dy * lm2 + 2.0f * dz * lm3 -
           2.0f * (x * xs + y * ys + z * zs);
    jac(i, 0) = 2.0f * (x + lm1 - xs);               // PFX
    jac(i, 1) = 2.0f * (y + lm2 - ys);               // PFY
    jac(i, 2) = 2.0f * (z + lm3 - zs);               // PFZ
    jac(i, 3) = -2.0f * dx * lm2 + 2.0f * dy * lm1;  // PFS (psi)
    const float u = -xm * st + ym * sp * ct + zm * cp * ct;
    jac(i, 4) = 2.0f * dx * (u * cs) + 2.0f * dy * (u * ss) -
                2.0f * dz * (xm * ct + ym * sp * st + zm * cp * st);  // PFT (theta)
    jac(i, 5) = 2.0f * dx * (ym * l(0, 2) - zm * l(0, 1)) +
                2.0f * dy * (ym * l(1, 2) - zm * l(1, 1)) +
                2.0f * dz * (ym * l(2, 2) - zm * l(2, 1));  // PFP (phi)
  }
}

LegVector bearing_norms2(const PlatformGeometry& g) noexcept {
  LegVector n;
  for (int i = 0; i < 6; ++i) {
    n(i) = g.upper_bearings_s_m.col(i).squaredNorm() + g.lower_bearings_i_m.col(i).squaredNorm();
  }
  return n;
}

bool all_finite(const LegVector& v) noexcept {
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v(i)))
      return false;
  }
  return true;
}

}  // namespace

bool solve6_partial_pivot(Mat6& a, Vec6& b, float relative_threshold) noexcept {
  const float scale = a.cwiseAbs().maxCoeff();
  const float threshold = relative_threshold * scale;
  if (!(scale > 0.0f) || !std::isfinite(scale))
    return false;
  for (int k = 0; k < 6; ++k) {
    int pivot_row = k;
    float pivot_abs = std::abs(a(k, k));
    for (int i = k + 1; i < 6; ++i) {
      const float v = std::abs(a(i, k));
      if (v > pivot_abs) {  // SIMQ: the first largest
        pivot_abs = v;
        pivot_row = i;
      }
    }
    if (!(pivot_abs > threshold))
      return false;  // also catches a NaN pivot
    if (pivot_row != k) {
      a.row(k).swap(a.row(pivot_row));
      std::swap(b(k), b(pivot_row));
    }
    const float inv = 1.0f / a(k, k);
    for (int i = k + 1; i < 6; ++i) {
      const float m = a(i, k) * inv;
      for (int c = k + 1; c < 6; ++c)
        a(i, c) -= m * a(k, c);
      b(i) -= m * b(k);
    }
  }
  for (int k = 5; k >= 0; --k) {
    float acc = b(k);
    for (int c = k + 1; c < 6; ++c)
      acc -= a(k, c) * b(c);
    b(k) = acc / a(k, k);
  }
  return true;
}

InvplfSystem invplf_system(const PlatformGeometry& geometry, const PlatformPose& pose,
                           const LegVector& extensions_m) noexcept {
  InvplfSystem sys;
  build_system(geometry, bearing_norms2(geometry), pose.position_m, pose.euler_rad, extensions_m,
               sys.residual_m2, sys.jacobian);
  return sys;
}

Invplf::Invplf(const PlatformGeometry& geometry, const InvplfParams& params) noexcept
    : geometry_(geometry), params_(params), bearing_norms2_(bearing_norms2(geometry)) {}

void Invplf::reset(const PlatformPose& start) noexcept {
  pose_ = start;
  last_ = InvplfResult{};
}

InvplfResult Invplf::solve(const LegVector& rli) noexcept {
  InvplfResult res;
  if (!all_finite(rli)) {
    res.status = InvplfStatus::InvalidInput;
    last_ = res;
    return res;
  }
  Vec3 r = pose_.position_m;
  Vec3 e = pose_.euler_rad;  // (P, T, S)
  Vec6 f;
  Mat6 jac;
  res.status = InvplfStatus::NotConverged;
  for (int it = 1; it <= params_.max_iterations; ++it) {
    build_system(geometry_, bearing_norms2_, r, e, rli, f, jac);
    if (!solve6_partial_pivot(jac, f, params_.relative_pivot_threshold)) {
      res.status = InvplfStatus::Singular;  // KS = 1
      break;
    }
    res.iterations = it;
    r.x() -= f(0);  // X = X - F(1)
    r.y() -= f(1);
    r.z() -= f(2);
    e.z() -= f(3);  // S = S - F(4)
    e.y() -= f(4);  // T = T - F(5)
    e.x() -= f(5);  // P = P - F(6)
    if (!r.allFinite() || !e.allFinite())
      break;  // diverged: NotConverged
    const float step_pos = std::max({std::abs(f(0)), std::abs(f(1)), std::abs(f(2))});
    const float step_ang = std::max({std::abs(f(3)), std::abs(f(4)), std::abs(f(5))});
    if (step_pos <= params_.position_tolerance_m && step_ang <= params_.angle_tolerance_rad) {
      res.status = InvplfStatus::Converged;
      pose_.position_m = r;
      pose_.euler_rad = e;
      break;
    }
  }
  last_ = res;
  return res;
}

}  // namespace mcc::algo

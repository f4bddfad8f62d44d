#pragma once
// LIBA (listing 8.7, Figure 2.4): aircraft body acceleration to the inertial frame (Eq. 2.1)
// and body angular velocity to Euler-angle rates (Eq. 2.2).

#include <cmath>

#include "mcc/algo/types.hpp"

namespace mcc::algo {

// L_SI of Eq. (2.1): V^I = L_SI * V^S for Euler angles (phi, theta, psi). LIBA's LIA and
// JACKDRVR's LLIS are this matrix.
inline Mat3 body_to_inertial(const Vec3& euler_rad) noexcept {
  const float sphi = std::sin(euler_rad.x()), cphi = std::cos(euler_rad.x());
  const float sth = std::sin(euler_rad.y()), cth = std::cos(euler_rad.y());
  const float spsi = std::sin(euler_rad.z()), cpsi = std::cos(euler_rad.z());
  Mat3 l;
  l << cpsi * cth, cpsi * sth * sphi - spsi * cphi, cpsi * sth * cphi + spsi * sphi,  //
      spsi * cth, spsi * sth * sphi + cpsi * cphi, spsi * sth * cphi - cpsi * sphi,   //
      -sth, cth * sphi, cth * cphi;
  return l;
}

// T_s of Eq. (2.2): Euler rates = T_s * (p, q, r).
inline Mat3 body_rates_to_euler_rates(const Vec3& euler_rad) noexcept {
  const float sphi = std::sin(euler_rad.x()), cphi = std::cos(euler_rad.x());
  const float sth = std::sin(euler_rad.y()), cth = std::cos(euler_rad.y());
  const float tth = sth / cth;
  Mat3 t;
  t << 1.0f, sphi * tth, cphi * tth,  //
      0.0f, cphi, -sphi,              //
      0.0f, sphi / cth, cphi / cth;
  return t;
}

struct LibaOutput {
  Vec3 accel_inertial_mps2;  // A2
  Vec3 euler_rates_radps;    // BETAAD
};

// LIBA: A2 = LIA * ACA, BETAAD = TA * WAA (both with the aircraft Euler angles BETAA).
inline LibaOutput liba(const AircraftInput& in) noexcept {
  const float sphi = std::sin(in.euler_rad.x()), cphi = std::cos(in.euler_rad.x());
  const float sth = std::sin(in.euler_rad.y()), cth = std::cos(in.euler_rad.y());
  const float spsi = std::sin(in.euler_rad.z()), cpsi = std::cos(in.euler_rad.z());
  const float tth = sth / cth;
  const Vec3& a = in.accel_mps2;
  const Vec3& w = in.omega_radps;
  LibaOutput out;
  out.accel_inertial_mps2 << cpsi * cth * a.x() + (cpsi * sth * sphi - spsi * cphi) * a.y() +
                                 (cpsi * sth * cphi + spsi * sphi) * a.z(),
      spsi * cth * a.x() + (spsi * sth * sphi + cpsi * cphi) * a.y() +
          (spsi * sth * cphi - cpsi * sphi) * a.z(),
      -sth * a.x() + cth * sphi * a.y() + cth * cphi * a.z();
  out.euler_rates_radps << w.x() + sphi * tth * w.y() + cphi * tth * w.z(),
      cphi * w.y() - sphi * w.z(), sphi / cth * w.y() + cphi / cth * w.z();
  return out;
}

}  // namespace mcc::algo

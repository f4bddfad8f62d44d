#include "maneuver_model.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross()

namespace mcc::maneuvers::detail {

namespace {
// L_SI of Eq. (2.1) (body to earth).
Eigen::Matrix3d body_to_earth(const Eigen::Vector3d& euler) {
  const double sphi = std::sin(euler.x()), cphi = std::cos(euler.x());
  const double sth = std::sin(euler.y()), cth = std::cos(euler.y());
  const double spsi = std::sin(euler.z()), cpsi = std::cos(euler.z());
  Eigen::Matrix3d l_si;
  l_si << cpsi * cth, cpsi * sth * sphi - spsi * cphi, cpsi * sth * cphi + spsi * sphi,  //
      spsi * cth, spsi * sth * sphi + cpsi * cphi, spsi * sth * cphi - cpsi * sphi,      //
      -sth, cth * sphi, cth * cphi;
  return l_si;
}
}  // namespace

Eigen::Vector3d offset_accel_inertial(const Eigen::Vector3d& euler_rad,
                                      const Eigen::Vector3d& omega_body,
                                      const Eigen::Vector3d& omega_dot_body,
                                      const Eigen::Vector3d& r_body) noexcept {
  const Eigen::Vector3d a_body =
      omega_dot_body.cross(r_body) + omega_body.cross(omega_body.cross(r_body));
  return body_to_earth(euler_rad) * a_body;
}

mcc::algo::AircraftInput to_aircraft_input(const FlightState& s) noexcept {
  const double sphi = std::sin(s.euler_rad.x()), cphi = std::cos(s.euler_rad.x());
  const double sth = std::sin(s.euler_rad.y()), cth = std::cos(s.euler_rad.y());
  const Eigen::Matrix3d l_si = body_to_earth(s.euler_rad);
  const Eigen::Vector3d accel_body = l_si.transpose() * s.accel_inertial_mps2;
  // Inverse of T_s (Eq. 2.2): p = phid - sin(theta) psid, q = cos(phi) thetad + sin(phi)
  // cos(theta) psid, r = -sin(phi) thetad + cos(phi) cos(theta) psid.
  const Eigen::Vector3d& bd = s.euler_rate_radps;
  const Eigen::Vector3d omega(bd.x() - sth * bd.z(), cphi * bd.y() + sphi * cth * bd.z(),
                              -sphi * bd.y() + cphi * cth * bd.z());
  mcc::algo::AircraftInput in;
  in.accel_mps2 = accel_body.cast<float>();
  in.omega_radps = omega.cast<float>();
  in.euler_rad = s.euler_rad.cast<float>();
  in.on_ground = s.on_ground;
  in.ground_speed_mps = static_cast<float>(s.ground_speed_mps);
  in.w_gust_mps = static_cast<float>(s.w_gust_mps);
  return in;
}

}  // namespace mcc::maneuvers::detail

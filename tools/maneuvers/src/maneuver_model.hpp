#pragma once
// The inertial description every built-in maneuver provides, and its conversion to the body-axis
// inputs of Table 1.2.

#include <memory>

#include <Eigen/Core>

#include "mcc/algo/types.hpp"

namespace mcc::maneuvers::detail {

// State of the motion-base centroid in the earth frame Fr_I (x forward along the runway, z down),
// in double precision.
struct FlightState {
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();            // BETAA: phi, theta, psi
  Eigen::Vector3d euler_rate_radps = Eigen::Vector3d::Zero();     // d/dt of BETAA
  Eigen::Vector3d accel_inertial_mps2 = Eigen::Vector3d::Zero();  // kinematic, no gravity
  bool on_ground = false;                                         // SQWASHI
  double ground_speed_mps = 0.0;                                  // VGSPD: horizontal speed
  double w_gust_mps = 0.0;                                        // WGUST
};

// ACA = L_IS a_I (L_IS = L_SI^T of Eq. 2.1) and WAA = T_s^-1 d(BETAA)/dt (inverse of Eq. 2.2).
mcc::algo::AircraftInput to_aircraft_input(const FlightState& s) noexcept;

class ManeuverModel {
 public:
  virtual ~ManeuverModel() = default;
  virtual double duration_s() const noexcept = 0;
  // State at t >= kOperateStartS. During RESET and HOLD the aircraft model is frozen at its
  // initial condition, state(kOperateStartS), which must therefore be steady (no rates).
  virtual FlightState state(double t_s) const noexcept = 0;
};

std::unique_ptr<ManeuverModel> make_rest();
std::unique_ptr<ManeuverModel> make_pitch_doublet();
std::unique_ptr<ManeuverModel> make_surge_step();
std::unique_ptr<ManeuverModel> make_takeoff();
std::unique_ptr<ManeuverModel> make_aggressive_liftoff();
std::unique_ptr<ManeuverModel> make_landing_turbulence();

inline constexpr double kDegToRad = 0.017453292519943295;

}  // namespace mcc::maneuvers::detail

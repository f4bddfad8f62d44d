#pragma once
// Plain data shared by every cueing algorithm: the inputs of Table 1.2 and the desired
// platform states of comint2.com (Section 7.1). Units are in the member names.

#include <cstdint>

#include <Eigen/Core>

namespace mcc::algo {

using Vec2 = Eigen::Matrix<float, 2, 1>;
using Vec3 = Eigen::Matrix<float, 3, 1>;
using Mat3 = Eigen::Matrix<float, 3, 3>;

// Mode flag sent by the real-time program (Section 1). Values are the listing's MODE.
enum class Mode : std::uint8_t { Reset = 1, Hold = 2, Operate = 3 };

// Aircraft states fed to the cueing algorithm each step (Table 1.2).
struct AircraftInput {
  // ACA: aircraft kinematic acceleration at the motion-base centroid, body axes, WITHOUT
  // gravity (zero at rest, in steady level flight and standing still on the ground).
  Vec3 accel_mps2 = Vec3::Zero();
  // WAA: body angular velocity p, q, r.
  Vec3 omega_radps = Vec3::Zero();
  // BETAA: Euler angles phi, theta, psi.
  Vec3 euler_rad = Vec3::Zero();
  // SQWASHI: in-air (false) / on-ground (true) flag.
  bool on_ground = false;
  // VGSPD: ground speed, drives the runway-roughness frequency.
  float ground_speed_mps = 0.0f;
  // WGUST: vertical (z-axis) gust velocity, input of the augmented turbulence channel.
  float w_gust_mps = 0.0f;
};

// Desired platform states (comint2.com): the cueing output and the input of JACKDRVR.
// X, Y, Z / XD, YD, ZD / XDD, YDD, ZDD / PHI, THE, PSI / PHID, THED, PSID.
struct PlatformCommand {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 accel_mps2 = Vec3::Zero();
  Vec3 euler_rad = Vec3::Zero();
  Vec3 euler_rate_radps = Vec3::Zero();
};

// A platform pose (translation in Fr_I, Euler angles of Fr_S): the INVPLF result.
struct PlatformPose {
  Vec3 position_m = Vec3::Zero();
  Vec3 euler_rad = Vec3::Zero();
};

}  // namespace mcc::algo

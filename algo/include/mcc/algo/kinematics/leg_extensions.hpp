#pragma once
// JACKDRVR's leg kinematics (listing 8.6, Section 2.5 Eq. 2.4-2.7): actuator extensions LI
// from the desired platform pose.
//
//   l_j = L_SI(phi, theta, psi) * A_j^S + R_I - B_j^I           (Eq. 2.6 with the listing's LLIS)
//   LI_j = |l_j| - LENEUT                                         (extension from neutral)
//
// L_SI is Eq. (2.1) (mcc::algo::body_to_inertial, LIBA's LIA): it carries Fr_S vectors into
// Fr_I. Eq. (2.6) prints "L_IS" but the listing's LLIS is entry for entry Eq. (2.1)'s L_SI,
// which is also the only matrix that makes the sum a vector of one frame (errata).
//
// API:  LegVector li = leg_extensions(geometry, pose);   // noexcept, no heap, float

#include "mcc/algo/kinematics/leg_limiter.hpp"
#include "mcc/algo/kinematics/platform_geometry.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo {

// LI (m): extension of each actuator from its neutral length for the pose
// (position_m = X, Y, Z in Fr_I; euler_rad = PHI, THE, PSI).
LegVector leg_extensions(const PlatformGeometry& geometry, const PlatformPose& pose) noexcept;

// The leg vectors l_j (Eq. 2.6) themselves, column j-1 for actuator j (Fr_I, m).
BearingMatrix leg_vectors(const PlatformGeometry& geometry, const PlatformPose& pose) noexcept;

// The platform pose a command describes (X, Y, Z and PHI, THE, PSI of comint2).
inline PlatformPose pose_of(const PlatformCommand& c) noexcept {
  return PlatformPose{c.position_m, c.euler_rad};
}

}  // namespace mcc::algo

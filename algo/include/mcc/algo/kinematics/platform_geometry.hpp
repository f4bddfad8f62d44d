#pragma once
// The geometry of a six-degree-of-freedom synergistic platform as the kinematics use it
// (Section 2.5, Figures 2.7-2.8; matrix1c.com AAIS, BBII, LENEUT).
//
// Frames: Fr_S is fixed to the moving platform at its centroid O_S, Fr_I is inertial with its
// origin where O_S sits at the neutral pose (R_I = 0 there, Eq. 2.7). Both are x forward,
// y right, z down, so the lower bearings have z > 0 (BBII(3,j) = 2.58064 m on langley-vms).
// Column j-1 holds actuator j, as the listing's AAIS(3,6) / BBII(3,6).

#include <Eigen/Core>

namespace mcc::algo {

using BearingMatrix = Eigen::Matrix<float, 3, 6>;

struct PlatformGeometry {
  BearingMatrix upper_bearings_s_m = BearingMatrix::Zero();  // AAIS: A_j^S, in Fr_S
  BearingMatrix lower_bearings_i_m = BearingMatrix::Zero();  // BBII: B_j^I, in Fr_I
  float neutral_length_m = 0.0f;  // LENEUT: leg length at the neutral pose (REAL, not INTEGER)
};

}  // namespace mcc::algo

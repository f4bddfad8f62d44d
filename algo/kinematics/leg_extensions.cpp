#include "mcc/algo/kinematics/leg_extensions.hpp"

#include <cmath>

#include "mcc/algo/common/liba.hpp"

namespace mcc::algo {

BearingMatrix leg_vectors(const PlatformGeometry& geometry, const PlatformPose& pose) noexcept {
  // JACKDRVR: LLIS (Eq. 2.1), then per jack VMULT(LLIS, AAIS(1,JACK)) + (X,Y,Z) - BBII(.,JACK).
  const Mat3 llis = body_to_inertial(pose.euler_rad);
  BearingMatrix l = llis * geometry.upper_bearings_s_m;
  l.colwise() += pose.position_m;
  l -= geometry.lower_bearings_i_m;
  return l;
}

LegVector leg_extensions(const PlatformGeometry& geometry, const PlatformPose& pose) noexcept {
  const BearingMatrix l = leg_vectors(geometry, pose);
  LegVector li;
  for (int j = 0; j < 6; ++j) {
    // LENGHTTOT(JACK) = SQRT(L1**2 + L2**2 + L3**2); LI(JACK) = LENGHTTOT(JACK) - LENEUT
    const float l1 = l(0, j), l2 = l(1, j), l3 = l(2, j);
    li(j) = std::sqrt(l1 * l1 + l2 * l2 + l3 * l3) - geometry.neutral_length_m;
  }
  return li;
}

}  // namespace mcc::algo

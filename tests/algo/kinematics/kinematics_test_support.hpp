#pragma once
// Shared helpers of the kinematics tests: the langley-vms geometry, an independent
// double-precision Eq. (2.6) built from elementary rotations, and random workspace poses.

#include <array>
#include <cmath>
#include <random>

#include <Eigen/Core>

#include "mcc/algo/kinematics/leg_limiter.hpp"
#include "mcc/algo/kinematics/platform_geometry.hpp"
#include "mcc/algo/types.hpp"
#include "mcc/boards/algo_params.hpp"
#include "mcc/boards/langley_vms.hpp"

namespace mcc::test {

using Mat3d = Eigen::Matrix3d;
using Vec3d = Eigen::Vector3d;
using Legs6d = std::array<double, 6>;

inline algo::PlatformGeometry langley_geometry() {
  return boards::geometry_of(boards::kLangleyVms);
}

// Elementary rotations (right-handed, active), composed yaw-pitch-roll: a vector of Fr_S is
// rolled about x, pitched about y, yawed about z into Fr_I. Written independently of Eq. 2.1.
inline Mat3d rot_x(double a) {
  Mat3d r;
  r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return r;
}
inline Mat3d rot_y(double a) {
  Mat3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
inline Mat3d rot_z(double a) {
  Mat3d r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}
inline Mat3d body_to_inertial_d(double phi, double theta, double psi) {
  return rot_z(psi) * rot_y(theta) * rot_x(phi);
}

// Eq. (2.6) in double: |L_SI A_j + R - B_j| - LENEUT.
inline Legs6d reference_legs(const algo::PlatformGeometry& g, const algo::PlatformPose& p) {
  const Mat3d l = body_to_inertial_d(p.euler_rad.x(), p.euler_rad.y(), p.euler_rad.z());
  const Vec3d r = p.position_m.cast<double>();
  Legs6d out{};
  for (int j = 0; j < 6; ++j) {
    const Vec3d a = g.upper_bearings_s_m.col(j).cast<double>();
    const Vec3d b = g.lower_bearings_i_m.col(j).cast<double>();
    out[static_cast<std::size_t>(j)] =
        (l * a + r - b).norm() - static_cast<double>(g.neutral_length_m);
  }
  return out;
}

// Random poses of the workspace: translations within +-0.4 m, angles within +-0.35 rad, and
// every leg (double reference) within 0.999 of the langley-vms stroke.
class WorkspaceSampler {
 public:
  explicit WorkspaceSampler(unsigned seed, double max_translation_m = 0.4,
                            double max_angle_rad = 0.35)
      : rng_(seed), t_(-max_translation_m, max_translation_m), a_(-max_angle_rad, max_angle_rad) {}

  algo::PlatformPose next(const algo::PlatformGeometry& g) {
    for (;;) {
      algo::PlatformPose p;
      p.position_m = algo::Vec3(static_cast<float>(t_(rng_)), static_cast<float>(t_(rng_)),
                                static_cast<float>(t_(rng_)));
      p.euler_rad = algo::Vec3(static_cast<float>(a_(rng_)), static_cast<float>(a_(rng_)),
                               static_cast<float>(a_(rng_)));
      const Legs6d legs = reference_legs(g, p);
      bool inside = true;
      for (double l : legs) {
        inside = inside && l < 0.999 * static_cast<double>(boards::kLangleyVms.extension_limit_m) &&
                 l > -0.999 * static_cast<double>(boards::kLangleyVms.retraction_limit_m);
      }
      if (inside)
        return p;
    }
  }

 private:
  std::mt19937 rng_;
  std::uniform_real_distribution<double> t_;
  std::uniform_real_distribution<double> a_;
};

}  // namespace mcc::test

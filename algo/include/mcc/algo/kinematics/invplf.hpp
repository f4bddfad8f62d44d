#pragma once
// INVPLF (listing 8.5): platform pose from leg extensions by Newton-Raphson, as listed, with
// a fixed-size 6x6 Gaussian elimination with partial pivoting in place of SIMQ (8.15).
//
// Unknowns in the listing's order q = (X, Y, Z, S = PSI, T = THETA, P = PHI). For leg j,
// with M_j = AAIS(.,j), S_j = BBII(.,j), R = (X, Y, Z), L = L_SI(P, T, S) (Eq. 2.1) and
// RAML_j = RLI_j + LENEUT, the residual is the listing's
//   F_j = |M_j|^2 + |S_j|^2 + |R|^2 - RAML_j^2 + 2 (R - S_j) . (L M_j) - 2 R . S_j
//       (= |L M_j + R - S_j|^2 - RAML_j^2)
// and its analytic partials PFX, PFY, PFZ, PFS, PFT, PFP form the Jacobian (ZEBRA). Each
// iteration solves J dq = F and sets q -= dq; it stops when max|dq_XYZ| <= ZLIM1 = 0.01 m and
// max|dq_angles| <= ZLIM2 = 0.1/57.296 rad, or after 50 steps. X..P are SAVEd in the listing:
// each call starts from the previous solution (warm start).
//
// Departures (errata): the listing prints A(3,2) = -SIN(S)SIN(T)COS(P) - ...; L_SI^T, the
// listing's own PFT and JACKDRVR's LLIS(2,3) all have +SIN(S)SIN(T)COS(P): we use +. SIMQ's
// TOL = 0 flags only an exactly zero pivot; we flag pivots below a relative threshold. On a
// singular matrix or after 50 steps the listing returns the current iterate (after a WRITE);
// we return an error status and keep the last good pose. Never NaN.
//
// API:  Invplf inv(geometry);  InvplfResult r = inv.solve(rli);  inv.pose();  r.iterations

#include <cstdint>

#include <Eigen/Core>

#include "mcc/algo/kinematics/leg_limiter.hpp"
#include "mcc/algo/kinematics/platform_geometry.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo {

using Vec6 = Eigen::Matrix<float, 6, 1>;
using Mat6 = Eigen::Matrix<float, 6, 6>;

struct InvplfParams {
  float position_tolerance_m = 0.01f;          // ZLIM1
  float angle_tolerance_rad = 0.1f / 57.296f;  // ZLIM2 = 0.1/57.296
  int max_iterations = 50;                     // IF(IT.EQ.51) GO TO 22: at most 50 steps
  // A pivot of the elimination at or below this fraction of the largest |J| entry means
  // "singular" (SIMQ: TOL = 0.). 1e-5 accepts condition numbers up to about 1e5.
  float relative_pivot_threshold = 1e-5f;
};

enum class InvplfStatus : std::uint8_t {
  Converged,     // the Newton step fell below both tolerances
  NotConverged,  // max_iterations steps without that, or the iterate became non-finite
  Singular,      // a pivot below the threshold (SIMQ's KS = 1)
  InvalidInput,  // a non-finite leg extension
};

struct InvplfResult {
  InvplfStatus status = InvplfStatus::Converged;
  int iterations = 0;  // Newton steps applied in this call
  bool ok() const noexcept { return status == InvplfStatus::Converged; }
};

// The listing's residual F and Jacobian ZEBRA at a pose (columns X, Y, Z, PSI, THETA, PHI).
struct InvplfSystem {
  Vec6 residual_m2;  // F
  Mat6 jacobian;     // dF/dq
};
InvplfSystem invplf_system(const PlatformGeometry& geometry, const PlatformPose& pose,
                           const LegVector& extensions_m) noexcept;

// Solves a * x = b in place (x returned in b) by Gaussian elimination with partial pivoting,
// as SIMQ; false (a, b clobbered) when a pivot is not above relative_threshold * max|a|.
bool solve6_partial_pivot(Mat6& a, Vec6& b, float relative_threshold) noexcept;

class Invplf {
 public:
  explicit Invplf(const PlatformGeometry& geometry, const InvplfParams& params = {}) noexcept;

  // Pose (SSI, BETAS) for the extensions RLI, starting from the last good pose.
  InvplfResult solve(const LegVector& extensions_m) noexcept;

  // The last good pose: the listing's SSI (position_m) and BETAS (euler_rad = PHI, THE, PSI).
  const PlatformPose& pose() const noexcept { return pose_; }
  const InvplfResult& last_result() const noexcept { return last_; }

  // Warm-start point of the next solve (DATA X/0./,... : the neutral pose by default).
  void reset(const PlatformPose& start = PlatformPose{}) noexcept;

  const InvplfParams& params() const noexcept { return params_; }

 private:
  PlatformGeometry geometry_;
  InvplfParams params_;
  LegVector bearing_norms2_;  // |M_j|^2 + |S_j|^2 of the residual, per leg
  PlatformPose pose_{};
  InvplfResult last_{};
};

}  // namespace mcc::algo

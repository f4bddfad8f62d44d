#pragma once
// The per-frame chain of the seed's drive program after the cueing step (Figure 2.9):
//   desired pose (comint2) -> JACKDRVR legs LI -> limiter -> RLI to the actuators
//                          -> INVPLF(RLI) = SSI, BETAS (used by the next step's release test)
//
// and RESETC2's braked branch as an explicit feedback instead of shared COMMON variables:
// when a RESET frame comes and the limiter is braked (FLAG2 = 1), the drive to neutral starts
// from the INVPLF pose (MotionCueing::reset_from_pose) and the limiter's braking state is
// cleared (LegLimiter::clear_braking). Call order per frame:
//
//   if (mode == Mode::Reset) kin.apply_reset_feedback(cueing);   // before the cueing step
//   const PlatformCommand& cmd = cueing.step(mode, input);
//   const KinematicsStep& k = kin.step(cmd);    // k.limited.extension_m -> actuators
//
// The limiter is owned by the caller (seed or envelope); no heap, no exceptions.

#include "mcc/algo/cueing.hpp"
#include "mcc/algo/kinematics/invplf.hpp"
#include "mcc/algo/kinematics/leg_extensions.hpp"
#include "mcc/algo/kinematics/leg_limiter.hpp"
#include "mcc/algo/kinematics/platform_geometry.hpp"

namespace mcc::algo {

struct KinematicsStep {
  LegVector desired_m = LegVector::Zero();  // LI (JACKDRVR, Eq. 2.7)
  LimiterOutput limited{};                  // RLI, RLID, RLIDD, brake (FLAG2)
  PlatformPose limited_pose{};              // SSI, BETAS: INVPLF of RLI (last good pose)
  InvplfResult invplf{};                    // status and iterations of this step's INVPLF
};

class PlatformKinematics {
 public:
  PlatformKinematics(const PlatformGeometry& geometry, LegLimiter& limiter,
                     const InvplfParams& invplf_params = {}) noexcept;

  // One frame after the cueing step.
  const KinematicsStep& step(const PlatformCommand& desired) noexcept;
  const KinematicsStep& step(const PlatformPose& desired) noexcept;

  // RESETC2's braked branch. Call in every RESET frame before the cueing step: if the limiter
  // is braked, hands the INVPLF pose to the cueing and clears the limiter; returns whether it
  // did (the listing's IF (FLAG2.EQ.1) THEN ... END IF).
  bool apply_reset_feedback(MotionCueing& cueing) noexcept;

  bool braked() const noexcept { return limiter_->output().brake; }
  const KinematicsStep& last() const noexcept { return out_; }
  const PlatformGeometry& geometry() const noexcept { return geometry_; }
  LegLimiter& limiter() noexcept { return *limiter_; }
  Invplf& invplf() noexcept { return invplf_; }

 private:
  PlatformGeometry geometry_;
  LegLimiter* limiter_;
  Invplf invplf_;
  KinematicsStep out_{};
};

}  // namespace mcc::algo

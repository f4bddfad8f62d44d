#include "mcc/algo/kinematics/platform_kinematics.hpp"

namespace mcc::algo {

PlatformKinematics::PlatformKinematics(const PlatformGeometry& geometry, LegLimiter& limiter,
                                       const InvplfParams& invplf_params) noexcept
    : geometry_(geometry), limiter_(&limiter), invplf_(geometry, invplf_params) {}

const KinematicsStep& PlatformKinematics::step(const PlatformCommand& desired) noexcept {
  return step(pose_of(desired));
}

const KinematicsStep& PlatformKinematics::step(const PlatformPose& desired) noexcept {
  out_.desired_m = leg_extensions(geometry_, desired);
  // The release test compares with the INVPLF pose of the previous frame's RLI.
  out_.limited = limiter_->step(out_.desired_m, desired, invplf_.pose());
  out_.invplf = invplf_.solve(out_.limited.extension_m);
  out_.limited_pose = invplf_.pose();
  return out_;
}

bool PlatformKinematics::apply_reset_feedback(MotionCueing& cueing) noexcept {
  if (!limiter_->output().brake)
    return false;
  cueing.reset_from_pose(invplf_.pose());  // X = SSI(1), ..., PSI = BETAS(3)
  limiter_->clear_braking();               // RLID = RLIDO = 0, IT2 = 0, FLAG2 = 0
  out_.limited = limiter_->output();
  return true;
}

}  // namespace mcc::algo

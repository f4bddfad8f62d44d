#pragma once
// WINIT2 / JACKDRVR values used by both the optimal and the nonlinear algorithm.
// (WINIT2 also initialises the adaptive algorithm WCNTRL2, which is not operational in the
// seed (Section 1) and is not ported.)

#include "mcc/algo/common/reset_drive.hpp"
#include "mcc/algo/common/tilt_coordination.hpp"
#include "mcc/algo/common/tilt_trim.hpp"
#include "mcc/algo/common/touchdown_fairing.hpp"

namespace mcc::algo::seed {

inline constexpr float kTimeStepS = 0.016f;  // DT (Section 4.2)

// RRS(3) of JACKDRVR's DATA: z of the vector from the platform centroid to the pilot's head
// (Fr_S, z down, so negative = above). Used by Eq. (3.5). The board issue makes this board
// data; it is the cueing default for langley-vms.
inline constexpr float kPilotHeadZ_m = -2.1946f;

inline constexpr TiltLimitParams kTiltLimit{0.0873f, 0.005f};  // BDLIM, Eq. (3.3)
inline constexpr TiltTrimParams kTiltTrim{-0.019f, 0.333333f, 0.019f, 0.333333f};      // T1N1..T2D0
inline constexpr RunwayRoughnessParams kRunwayRoughness{0.0f, 0.00027f, 30.0f, 0.1f};  // XKA0..XKG
inline constexpr float kFairingFactor = 0.939413f;                                     // EA
inline constexpr ResetDriveParams kResetDrive{};  // RESETC2 PARAMETERs

}  // namespace mcc::algo::seed

#pragma once
// WINIT2 (listing 8.19) data of the optimal algorithm (WASHOPT3 and its subroutines).
// The values are the listing's DATA statements; each name says what the coefficient set is,
// the comment gives the seed's variable names. The adaptive-algorithm data that WINIT2 also
// loads (GX, GY, GZ0, ..., WX, BX, ..., the DERIV array) is not ported: the adaptive algorithm
// is not operational in the seed (Section 1).
//
// Naming of the eight W(s) filters (Figure 3.1, Section 7.3): roll/sway channel R*, pitch/surge
// channel P*, yaw Y1, heave H1. The denominators R1D / P1D are shared by the three filters of
// their channel. Numerators: 1 = rotational W11 (Euler rate to Euler rate), 2 = tilt
// coordination (inertial acceleration to tilt rate), 4 = translational W22 (inertial
// acceleration to platform acceleration).

#include "mcc/algo/common/augmented_turbulence.hpp"
#include "mcc/algo/common/input_scaling.hpp"
#include "mcc/algo/optimal/observable_canonical_filter.hpp"

namespace mcc::algo::optimal {

// clang-format off

// ---- Roll / sway channel (WINIT2 "Parameters for optimal roll/sway channel filters") ----
// Denominator of the three filters: R1D5, R1D4, R1D3, R1D2, R1D1, R1D0.
inline constexpr std::array<float, 6> kRollSwayDen{16.3952f, 43.7546f, 58.6718f, 44.7900f, 16.7041f, 1.2927f};

// OFIL3 block C1: roll rate BADN(1) -> platform roll rate BSDR(1). R1N6..R1N0.
inline constexpr TransferFunction<6> kRollRateFilter{
    {1.0006f, 15.9733f, 42.0572f, 56.8102f, 43.5211f, 16.2283f, 1.2344f}, kRollSwayDen};
// OFIL3 block C2: sway acceleration A2N(2) -> roll tilt rate BSDT(1). R2N6..R2N0.
inline constexpr TransferFunction<6> kSwayToRollTiltFilter{
    {-0.0008f, -1.1663f, -4.7183f, -3.5599f, -1.2765f, -0.0785f, 0.0000f}, kRollSwayDen};
// OFIL3 block C3: sway acceleration A2N(2) -> platform sway acceleration ASI(2). R4N6..R4N0.
inline constexpr TransferFunction<6> kSwayAccelFilter{
    {3.4188f, 24.4014f, 29.7868f, -0.0048f, 0.0000f, 0.0000f, 0.0000f}, kRollSwayDen};

// ---- Pitch / surge channel (WINIT2 "Parameters for optimal pitch/surge channel filters") ----
// Denominator of the three filters: P1D5, P1D4, P1D3, P1D2, P1D1, P1D0.
inline constexpr std::array<float, 6> kPitchSurgeDen{16.3952f, 43.7546f, 58.6718f, 44.7900f, 16.7041f, 1.2927f};

// OFIL3 block C4: pitch rate BADN(2) -> platform pitch rate BSDR(2). P1N6..P1N0.
inline constexpr TransferFunction<6> kPitchRateFilter{
    {1.0006f, 15.9733f, 42.0572f, 56.8102f, 43.5210f, 16.2282f, 1.2344f}, kPitchSurgeDen};
// OFIL3 block C5: surge acceleration A2N(1) -> pitch tilt rate BSDT(2). P2N6..P2N0
// (P2N0 is printed -0.0000).
inline constexpr TransferFunction<6> kSurgeToPitchTiltFilter{
    {0.0008f, 1.1663f, 4.7183f, 3.5599f, 1.2765f, 0.0785f, -0.0000f}, kPitchSurgeDen};
// OFIL3 block C6: surge acceleration A2N(1) -> platform surge acceleration ASI(1). P4N6..P4N0.
inline constexpr TransferFunction<6> kSurgeAccelFilter{
    {3.4188f, 24.4014f, 29.7868f, -0.0048f, 0.0000f, 0.0000f, 0.0000f}, kPitchSurgeDen};

// ---- Yaw (WINIT2 "Parameters for optimal yaw channel filters") ----
// OFIL3 block C7: yaw rate BADN(3) -> platform yaw rate BSDR(3). Y1N4..Y1N0 / Y1D3..Y1D0.
inline constexpr TransferFunction<4> kYawRateFilter{
    {0.9734f, 11.7588f, 1.6345f, 0.0000f, 0.0000f}, {17.1168f, 10.1205f, 1.4510f, 0.0232f}};

// ---- Heave (WINIT2 "Parameters for optimal heave channel filters") ----
// OFIL3 block C8: heave acceleration A2N(3) -> platform heave acceleration ASI(3).
// H1N4..H1N0 / H1D3..H1D0.
inline constexpr TransferFunction<4> kHeaveAccelFilter{
    {0.2779f, 0.0540f, 0.0000f, 0.0000f, 0.0000f}, {1.5321f, 1.1124f, 0.2736f, 0.0209f}};

// ---- Nonlinear scaling (GAINOPT3, Section 2.4, Table 5.1 "Optimal Algorithm") ----
inline constexpr InputScalingGains kInputScaling{
    /*surge           GX3  */ {0.6f, -0.055f, 0.002f},
    /*sway            GY3  */ {0.5f, -0.055f, 0.002f},
    /*heave in air    GZ30 */ {0.6f, -0.082f, 0.0038f},
    /*heave on ground GZ3S */ {1.3f, -0.0375f, 0.0003f},
    /*roll            GP3  */ {0.3f, -0.3f, 0.1f},
    /*pitch           GQ3  */ {0.4f, -0.54f, 0.26f},
    /*yaw             GR3  */ {1.1f, -1.46f, 0.64f},
    /*AMX30 (m/s^2)        */ 10.0f,
    /*AMX3S (m/s^2)        */ 20.0f,
    /*BMX3  (rad/s)        */ 1.0f};

// ---- Augmented turbulence (Section 2.6, Eq. 2.8): G1D0, G1D1, G1N0, G1N1, G1N2, GT2 ----
inline constexpr TurbulenceFilterParams kTurbulence{25.0f, 12.5f, 2.5f, 12.0f, 14.4f, 0.8f};

// clang-format on

}  // namespace mcc::algo::optimal

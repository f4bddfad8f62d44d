#pragma once
// Built-in board `langley-vms`: the NASA Langley Visual Motion Simulator as JACKDRVR's DATA
// statements give it (listing 8.6), the stroke limits and braking values of its (stray-C)
// DATA lines, and the 2-Hz bandwidth of Section 6. DATA fills AAIS(3,6) / BBII(3,6) column
// by column, so each printed triple is one bearing (x, y, z).
//
// Values the seed does not give are marked ASSUMPTION with the reasoning (docs/boards.md).
// boards/langley-vms.toml carries the same values (a test checks that they agree).

#include "mcc/boards/board.hpp"

namespace mcc::boards {

// clang-format off
inline constexpr Board kLangleyVms{
    // AAIS: upper bearings in Fr_S (m)
    .upper_bearings_s_m = {{
        { 2.1117179f,    0.0762f, 0.0f},
        { 2.1117179f,   -0.0762f, 0.0f},
        {-0.98986594f,  -1.8669f, 0.0f},
        {-1.12184942f,  -1.7907f, 0.0f},
        {-1.12184942f,   1.7907f, 0.0f},
        {-0.98986594f,   1.8669f, 0.0f},
    }},
    // BBII: lower bearings in Fr_I (m, z down)
    .lower_bearings_i_m = {{
        { 1.5021179f,   1.9812f,     2.58064f},
        { 1.5021179f,  -1.9812f,     2.58064f},
        { 0.96471232f, -2.29147116f, 2.58064f},
        {-2.46682768f, -0.31027116f, 2.58064f},
        {-2.46682768f,  0.31027116f, 2.58064f},
        { 0.96471232f,  2.29147116f, 2.58064f},
    }},
    // LENEUT: rounded in the listing; the bearings give 3.2650176 m (within the 1 mm check).
    .neutral_leg_length_m = 3.2649f,
    .pilot_head_s_m = {0.0254f, -0.635f, -2.1946f},  // RRS
    .extension_limit_m = 0.7864f,   // LLIMH ("Langley VMS Actuator Stroke Limits")
    .retraction_limit_m = 0.6487f,  // LLIML
    .brake_decel_mps2 = 0.7f,       // ACMAX
    .fade_in_cycles = 400,          // NC2 (6.4 s at DT)
    .dt_s = 0.016f,                 // DT (Section 4.2, 62.5 Hz)
    .actuator = {
        .bandwidth_hz = 2.0f,  // Section 6: "low bandwidth (2-Hz)"
        // ASSUMPTION: RESETC2 calls 0.61 m/s "the performance limit of the base" (a limit of
        // the degrees of freedom). On this geometry a leg moves at most 0.79 m/s per m/s of
        // translation (heave) and 1.67 m/s per rad/s of rotation (yaw), so 0.61 m/s per leg
        // gives the base at least 0.61 m/s in every translation and 0.26 rad/s (A_VELLIM) in
        // every rotation. The VMS actuator rating itself is not in the seed.
        .max_velocity_mps = 0.61f,
        // ASSUMPTION: Appendix A asks for ACMAX (0.7) "much smaller than the maximum actuator
        // acceleration"; 1 g (9.81 m/s^2), 14 x ACMAX, the class of hydraulic synergistic
        // bases. Not in the seed.
        .max_accel_mps2 = 9.81f,
        // ASSUMPTION: parked = resting on the retraction limit (-LLIML), where a hydraulic
        // base settles without pressure.
        .park_extension_m = -0.6487f,
        // ASSUMPTION: a first-order 2-Hz actuator following a ramp at 0.61 m/s lags by
        // v / (2 pi f) = 0.049 m; twice that lag is a fault (stuck, leaking, wrong sign).
        .following_error_m = 0.1f,
        // ASSUMPTION: about three 16-ms frames: one or two lost frames pass, three do not.
        .command_timeout_s = 0.05f,
        .feedback_timeout_s = 0.05f,
        // ASSUMPTION: RESETC2's overdamped drive (s^2 + 3 s + 1) has its slow pole at
        // 0.382 rad/s (2.6 s); a full stroke (0.79 m) decays to 1 mm in 17.5 s; rounded up.
        .settle_timeout_s = 20.0f,
    },
    .can = {
        .actuators = {1, 2, 3, 4, 5, 6},  // actuator j = node j (issue 3)
        // ASSUMPTION: any free id; 16 keeps clear of the actuators and of 127, the usual
        // factory-default id of CANopen devices.
        .motion_computer = 16,
    },
};
// clang-format on

}  // namespace mcc::boards

#pragma once
// INTEG3 (listing 8.3, Figure 3.4, Eq. 3.3-3.5): integrates the OFIL3 cues into the desired
// platform states (comint2) in OPERATE.
//  1. Trapezoid integrations ASI -> VSI -> SSIU and BSDR -> BETASR.
//  2. Tilt channel: BSDT -> BETAST (trapezoid), then the rate-limited commanded tilt BETASTL
//     with the 0.005 feedback (Eq. 3.3-3.4, shared limit_tilt_channel).
//  3. BETAS1 = BETASTL + BETASR (roll, pitch), BETASR (yaw).
//  4. Eq. (3.5): the tilt the rate limit withheld is made up by translation at the pilot's
//     head, SSI1(1) = SSIU(1) + RRS(3)*(BETAST(2)-BETASTL(2)),
//     SSI1(2) = SSIU(2) - RRS(3)*(BETAST(1)-BETASTL(1)). (RRS(3) < 0 is z of the head in
//     Fr_S, z down: the paper's x_com = x_des - R_Sz (theta_ST - theta_STL) with R_Sz the
//     positive radius is the same equation.)
//  5. Runway roughness SSI1(3) = SSIU(3) + XKA*SIN((WB+XKG*VGSPD)*T).
//  6. The swap into comint2 for JACKDRVR.
//
// Erratum: the listing's loop reads "SSIU(K)=SSIO(K)" where the state update
// "SSIO(K)=SSIU(K)" is meant (as printed, the displacement would never leave its RESET value).

#include "mcc/algo/common/tilt_coordination.hpp"
#include "mcc/algo/common/touchdown_fairing.hpp"
#include "mcc/algo/optimal/ofil3.hpp"
#include "mcc/algo/types.hpp"

namespace mcc::algo::optimal {

// The translational and rotational integrator states of INTEG3 (the tilt lives in TiltState).
struct IntegratorState {
  Vec3 accel_old = Vec3::Zero();         // ASIO
  Vec3 velocity = Vec3::Zero();          // VSI
  Vec3 velocity_old = Vec3::Zero();      // VSIO
  Vec3 displacement = Vec3::Zero();      // SSIU
  Vec3 displacement_old = Vec3::Zero();  // SSIO
  Vec3 rot_angle = Vec3::Zero();         // BETASR
  Vec3 rot_angle_old = Vec3::Zero();     // BETASRO
  Vec3 rot_rate_old = Vec3::Zero();      // BSDRO

  // WASHOPT3 RESET branch, after RESETC2: the "old" values start from the RESET states.
  void start_from(const PlatformCommand& c) noexcept {
    accel_old = c.accel_mps2;           // ASIO = XDD, YDD, ZDD
    velocity_old = c.velocity_mps;      // VSIO = XD, YD, ZD
    displacement_old = c.position_m;    // SSIO = X, Y, Z
    rot_angle_old = c.euler_rad;        // BETASRO = PHI, THE, PSI
    rot_rate_old = c.euler_rate_radps;  // BSDRO = PHID, THED, PSID
  }
};

struct Integ3Params {
  TiltLimitParams tilt;             // BDLIM and the per-step feedback (0.005 at DT = 0.016)
  float pilot_head_z_m;             // RRS(3)
  RunwayRoughnessParams roughness;  // WB, XKG (XKA is passed in, faired)
};

// One INTEG3 call. `f` are the OFIL3 outputs of this step (ASI, BSDR, BSDT); `tilt.rate`
// must hold BSDT. `roughness_amplitude_m` is XKA, `t_s` the runway-roughness time T.
inline void integ3(const Integ3Params& p, const FilterOutputs& f, IntegratorState& s,
                   TiltState& tilt, float roughness_amplitude_m, float ground_speed_mps, float t_s,
                   float dt, PlatformCommand& cmd) noexcept {
  for (int k = 0; k < 3; ++k) {
    s.velocity(k) = s.velocity_old(k) + dt * 0.5f * (f.accel_mps2(k) + s.accel_old(k));
    s.displacement(k) = s.displacement_old(k) + dt * 0.5f * (s.velocity(k) + s.velocity_old(k));
    s.rot_angle(k) =
        s.rot_angle_old(k) + dt * 0.5f * (f.rotational_rate_radps(k) + s.rot_rate_old(k));
    s.accel_old(k) = f.accel_mps2(k);
    s.velocity_old(k) = s.velocity(k);
    s.displacement_old(k) = s.displacement(k);  // listing: SSIU(K)=SSIO(K) (erratum)
    s.rot_rate_old(k) = f.rotational_rate_radps(k);
    s.rot_angle_old(k) = s.rot_angle(k);
  }

  for (int k = 0; k < 2; ++k) {
    tilt.angle(k) = tilt.angle_old(k) + dt * 0.5f * (tilt.rate(k) + tilt.rate_old(k));
    limit_tilt_channel(tilt, k, p.tilt, dt);  // DIF, BETASTL, BSDTL, then the "old" values
  }

  // BETAS1.
  cmd.euler_rad.x() = tilt.limited_angle(0) + s.rot_angle(0);
  cmd.euler_rad.y() = tilt.limited_angle(1) + s.rot_angle(1);
  cmd.euler_rad.z() = s.rot_angle(2);

  // SSI1: Eq. (3.5) and runway roughness.
  cmd.position_m.x() =
      s.displacement(0) + p.pilot_head_z_m * (tilt.angle(1) - tilt.limited_angle(1));
  cmd.position_m.y() =
      s.displacement(1) - p.pilot_head_z_m * (tilt.angle(0) - tilt.limited_angle(0));
  // XKA*SIN(...) is exactly zero when XKA is (in the air, SQWASHP = 0): skip the sine then.
  cmd.position_m.z() =
      roughness_amplitude_m == 0.0f
          ? s.displacement(2)
          : s.displacement(2) +
                roughness_offset_m(p.roughness, roughness_amplitude_m, ground_speed_mps, t_s);

  cmd.accel_mps2 = f.accel_mps2;  // XDD, YDD, ZDD = ASI
  cmd.velocity_mps = s.velocity;  // XD, YD, ZD = VSI
  cmd.euler_rate_radps.x() = tilt.limited_rate(0) + f.rotational_rate_radps(0);  // PHID
  cmd.euler_rate_radps.y() = tilt.limited_rate(1) + f.rotational_rate_radps(1);  // THED
  cmd.euler_rate_radps.z() = f.rotational_rate_radps(2);                         // PSID
}

}  // namespace mcc::algo::optimal

// Takeoff from full stop and the aggressive lift-off of Section 6 (docs/maneuvers.md).

#include <cmath>

#include "maneuver_model.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "ramp.hpp"
#include "runway_roughness.hpp"

namespace mcc::maneuvers::detail {

namespace {

// Ground roll (both variants): brake release 1 s into OPERATE, thrust builds the acceleration
// to 2.6 m/s^2 in 1.5 s, then drag and rolling resistance growing with speed take 0.6 m/s^2 of
// it over the next 25 s.
constexpr double kBrakeReleaseS = 5.0;
constexpr double kThrustRiseS = 1.5;
constexpr double kRollAccelMps2 = 2.6;
constexpr double kDragGrowthS = 25.0;
constexpr double kDragAccelLossMps2 = -0.6;
constexpr double kRotationSpeedMps = 75.0;   // VR (146 kt)
constexpr double kRotationSearchS = 120.0;   // bracket of the VR time search
constexpr double kLiftoffAttitudeDeg = 8.0;  // main gear leaves the runway at this attitude

struct LiftoffParams {
  double rotation_attitude_deg;    // final pitch attitude of the rotation
  double rotation_duration_s;      // duration of the cosine rotation
  double climb_rate_mps;           // rate of climb built up after lift-off
  double climb_buildup_s;          // duration of the climb-rate build-up (vertical accel pulse)
  double climb_accel_change_mps2;  // horizontal acceleration change after lift-off
  double climb_accel_change_s;
  double time_after_liftoff_s;  // end of the maneuver after lift-off
};

// A normal transport takeoff: rotation to 12.5 deg in 6 s (2.1 deg/s mean, 4.2 deg/s peak),
// 10 m/s (2000 ft/min) climb built up over 8 s (load factor ~1.2). On langley-vms it stays
// inside the actuator limits with both algorithms (Section 5.1: after the gain reductions the
// takeoff was flown within them).
constexpr LiftoffParams kNormalTakeoff{12.5, 6.0, 10.0, 8.0, -0.8, 4.0, 15.0};
// Section 6: "aggressive liftoff rotations that resulted in a very high rate of climb and large
// heave displacement": 20 deg in 2.8 s (7.1 deg/s mean, 14.3 deg/s peak; the cockpit, 20 m ahead
// of the main gear, rises 7 m, and its upward acceleration comes almost all while the gear is
// still on the runway, where the on-ground heave gain applies), then 25 m/s (4900 ft/min) of
// climb built up over 5 s. Drives the optimal algorithm into the seed's braking on langley-vms
// while the nonlinear one stays out of it (Section 6: "the nonlinear algorithm was less likely
// to enter the braking region"); docs/maneuvers.md gives the figures and the margins.
constexpr LiftoffParams kAggressiveLiftoff{20.0, 2.8, 25.0, 5.0, -1.0, 3.0, 15.0};

class Takeoff final : public ManeuverModel {
 public:
  explicit Takeoff(const LiftoffParams& p)
      : ax_(0.0, kOperateStartS,
            {cosine_ramp(kBrakeReleaseS, kThrustRiseS, kRollAccelMps2),
             cosine_ramp(kBrakeReleaseS + kThrustRiseS, kDragGrowthS, kDragAccelLossMps2)}),
        theta_(0.0, kOperateStartS),
        climb_(0.0, kOperateStartS) {
    // Rotation starts when the ground speed reaches VR (bisection on the closed form).
    double lo = kBrakeReleaseS, hi = kBrakeReleaseS + kRotationSearchS;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ax_.integral(mid) < kRotationSpeedMps ? lo : hi) = mid;
    }
    rotation_s_ = hi;
    const Ramp rotation =
        cycloidal_ramp(rotation_s_, p.rotation_duration_s, p.rotation_attitude_deg * kDegToRad);
    theta_.add(rotation);
    liftoff_s_ = ramp_time_at_level(rotation, kLiftoffAttitudeDeg * kDegToRad);
    // Gear weight fades from 1 at rotation start to 0 at lift-off (the wing takes the weight).
    gear_fade_ = cosine_ramp(rotation_s_, liftoff_s_ - rotation_s_, -1.0);
    // Climb: the vertical speed (down positive) ramps to -climb_rate after lift-off.
    climb_.add(cosine_ramp(liftoff_s_, p.climb_buildup_s, -p.climb_rate_mps));
    ax_.add(cosine_ramp(liftoff_s_, p.climb_accel_change_s, p.climb_accel_change_mps2));
    end_s_ = liftoff_s_ + p.time_after_liftoff_s;
  }

  double duration_s() const noexcept override { return end_s_; }

  FlightState state(double t) const noexcept override {
    FlightState s;
    s.euler_rad.y() = theta_.value(t);
    s.euler_rate_radps.y() = theta_.rate(t);
    s.on_ground = t < liftoff_s_;
    const double ax = ax_.value(t);
    const double v = ax_.integral(t);
    s.ground_speed_mps = v;
    s.accel_inertial_mps2.x() = ax;
    s.accel_inertial_mps2.z() = climb_.rate(t);
    if (s.on_ground) {
      const GearWeight w{1.0 + gear_fade_.value(t), gear_fade_.rate(t), gear_fade_.second_rate(t)};
      s.accel_inertial_mps2.z() += roughness_vertical_accel(ax_.integral2(t), v, ax, w);
    }
    // The trajectory above is the main gear's; the cockpit rises as the nose rotates up.
    s.accel_inertial_mps2 += pitch_offset_accel_inertial(
        s.euler_rad.y(), s.euler_rate_radps.y(), theta_.second_rate(t), kCockpitFromMainGear_m);
    return s;
  }

 private:
  RampProfile ax_;     // horizontal inertial acceleration
  RampProfile theta_;  // pitch attitude
  RampProfile climb_;  // vertical speed (down positive); its rate is the vertical accel
  Ramp gear_fade_{};
  double rotation_s_ = 0.0;
  double liftoff_s_ = 0.0;
  double end_s_ = 0.0;
};

}  // namespace

std::unique_ptr<ManeuverModel> make_takeoff() {
  return std::make_unique<Takeoff>(kNormalTakeoff);
}
std::unique_ptr<ManeuverModel> make_aggressive_liftoff() {
  return std::make_unique<Takeoff>(kAggressiveLiftoff);
}

}  // namespace mcc::maneuvers::detail

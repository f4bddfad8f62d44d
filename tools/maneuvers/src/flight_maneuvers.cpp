// In-flight maneuvers: rest, pitch-doublet, surge-step (docs/maneuvers.md).

#include <cmath>

#include "maneuver_model.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "ramp.hpp"

namespace mcc::maneuvers::detail {

namespace {

// ---- rest: every input zero (unaccelerated flight in still air, or a frozen model) ----
constexpr double kRestOperateS = 20.0;

class Rest final : public ManeuverModel {
 public:
  double duration_s() const noexcept override { return kOperateStartS + kRestOperateS; }
  FlightState state(double) const noexcept override { return {}; }
};

// ---- pitch-doublet (Table 5.3 "Pitch Stick Doublet") ----
constexpr double kDoubletAirspeedMps = 70.0;  // approach speed of a 757-class transport
constexpr double kDoubletStartS = 5.0;        // 1 s into OPERATE
constexpr double kDoubletHalfPeriodS = 1.5;   // each half of the rate doublet
constexpr double kDoubletAttitudeDeg = 3.0;   // peak pitch attitude change
constexpr double kPathFollowGain = 0.6;       // flight-path change per attitude change
constexpr double kPathLagS = 0.8;             // delay of the flight path behind the attitude
constexpr double kDoubletEndS = 20.0;

class PitchDoublet final : public ManeuverModel {
 public:
  PitchDoublet()
      : theta_(
            0.0, kOperateStartS,
            {cycloidal_ramp(kDoubletStartS, kDoubletHalfPeriodS, kDoubletAttitudeDeg * kDegToRad),
             cycloidal_ramp(kDoubletStartS + kDoubletHalfPeriodS, kDoubletHalfPeriodS,
                            -kDoubletAttitudeDeg * kDegToRad)}) {}

  double duration_s() const noexcept override { return kDoubletEndS; }

  FlightState state(double t) const noexcept override {
    FlightState s;
    s.euler_rad.y() = theta_.value(t);
    s.euler_rate_radps.y() = theta_.rate(t);
    // Flight path angle (up positive): a delayed, attenuated copy of the attitude, a crude
    // stand-in for the short-period / path lag. Constant airspeed along the path.
    const double gamma = kPathFollowGain * theta_.value(t - kPathLagS);
    const double gamma_rate = kPathFollowGain * theta_.rate(t - kPathLagS);
    const double v = kDoubletAirspeedMps;
    s.accel_inertial_mps2.x() = -v * std::sin(gamma) * gamma_rate;
    s.accel_inertial_mps2.z() = -v * std::cos(gamma) * gamma_rate;  // z down: climb is -z
    s.ground_speed_mps = v * std::cos(gamma);
    // The path above is the centre of gravity's; the cockpit, ahead of it, also feels the
    // pitch acceleration (-17 m * q' up and down).
    s.accel_inertial_mps2 += pitch_offset_accel_inertial(s.euler_rad.y(), s.euler_rate_radps.y(),
                                                         theta_.second_rate(t), kCockpitFromCg_m);
    return s;
  }

 private:
  RampProfile theta_;
};

// ---- surge-step (Table 5.3 "Throttle Increase") ----
constexpr double kSurgeInitialSpeedMps = 70.0;
constexpr double kSurgeStepStartS = 5.0;
constexpr double kSurgeRiseS = 0.25;     // thrust rise of the "step"
constexpr double kSurgeAccelMps2 = 1.0;  // ~0.1 g, sustained
constexpr double kSurgeEndS = 25.0;

class SurgeStep final : public ManeuverModel {
 public:
  SurgeStep()
      : ax_(0.0, kOperateStartS, {cosine_ramp(kSurgeStepStartS, kSurgeRiseS, kSurgeAccelMps2)}) {}

  double duration_s() const noexcept override { return kSurgeEndS; }

  FlightState state(double t) const noexcept override {
    FlightState s;
    s.accel_inertial_mps2.x() = ax_.value(t);
    s.ground_speed_mps = kSurgeInitialSpeedMps + ax_.integral(t);
    return s;
  }

 private:
  RampProfile ax_;
};

}  // namespace

std::unique_ptr<ManeuverModel> make_rest() {
  return std::make_unique<Rest>();
}
std::unique_ptr<ManeuverModel> make_pitch_doublet() {
  return std::make_unique<PitchDoublet>();
}
std::unique_ptr<ManeuverModel> make_surge_step() {
  return std::make_unique<SurgeStep>();
}

}  // namespace mcc::maneuvers::detail

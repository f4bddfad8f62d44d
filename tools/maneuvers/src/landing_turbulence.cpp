// Approach in vertical turbulence, flare, touchdown and roll-out (docs/maneuvers.md).

#include <cmath>
#include <cstddef>
#include <vector>

#include "maneuver_model.hpp"
#include "mcc/maneuvers/dryden_gust.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "ramp.hpp"
#include "runway_roughness.hpp"

namespace mcc::maneuvers::detail {

namespace {

constexpr double kApproachAirspeedMps = 70.0;  // ~136 kt, 757-class approach speed
constexpr double kGlidePathDeg = 3.0;
constexpr double kApproachAttitudeDeg = 2.5;
constexpr double kFlareStartS = 24.0;    // 20 s of approach in OPERATE
constexpr double kFlareDurationS = 4.0;  // sink rate reduction
constexpr double kFlarePitchDelayS = 0.5;
constexpr double kFlarePitchDurationS = 3.0;
constexpr double kFlarePitchDeg = 3.0;     // 2.5 -> 5.5 deg
constexpr double kTouchdownSinkMps = 0.8;  // ~160 ft/min, a firm but normal touchdown
constexpr double kFlareDecelMps2 = -0.6;   // speed bleed in the flare
constexpr double kFlareDecelRiseS = 2.0;
constexpr double kTouchdownS = 29.0;   // 1 s of float after the flare
constexpr double kGearStrokeS = 0.25;  // the gear arrests the sink in 0.25 s
constexpr double kDerotationDelayS = 1.0;
constexpr double kDerotationS = 3.0;  // nose gear down 4 s after touchdown
constexpr double kBrakingDelayS = 1.0;
constexpr double kBrakingRiseS = 2.0;
constexpr double kBrakingDecelMps2 = -1.9;  // spoilers, reversers, autobrake: -2.5 total
constexpr double kGearLoadS = 1.0;          // struts take the weight: roughness fades in
constexpr double kRollOutS = 15.0;

// Turbulence: Dryden vertical gust (moderate, sigma_w = 1.5 m/s, L_w = 60 m) and the plunge
// response of the aircraft to it, a_z = Z_w (w_g - w_a), w_a' = a_z (w_a: vertical speed
// relative to the glide path). Z_w = rho V S C_L_alpha / (2 m) for a 757-class transport on
// approach (rho 1.225 kg/m^3, V 70 m/s, S 185 m^2, C_L_alpha 5.5 /rad, m 90 t).
constexpr double kPlungeRateInvS = 0.485;
constexpr std::uint64_t kGustSeed = 20050501;  // fixed: the seed document's date
constexpr double kGustStepS = 0.002;           // base grid of the gust and its response

class LandingTurbulence final : public ManeuverModel {
 public:
  LandingTurbulence()
      : theta_(kApproachAttitudeDeg * kDegToRad, kOperateStartS,
               {cycloidal_ramp(kFlareStartS + kFlarePitchDelayS, kFlarePitchDurationS,
                               kFlarePitchDeg * kDegToRad),
                cycloidal_ramp(kTouchdownS + kDerotationDelayS, kDerotationS,
                               -(kApproachAttitudeDeg + kFlarePitchDeg) * kDegToRad)}),
        sink_(kApproachAirspeedMps * std::sin(kGlidePathDeg * kDegToRad), kOperateStartS),
        ax_(0.0, kOperateStartS,
            {cosine_ramp(kFlareStartS, kFlareDecelRiseS, kFlareDecelMps2),
             cosine_ramp(kTouchdownS + kBrakingDelayS, kBrakingRiseS, kBrakingDecelMps2)}),
        approach_ground_speed_(kApproachAirspeedMps * std::cos(kGlidePathDeg * kDegToRad)) {
    const double sink0 = sink_.value(kOperateStartS);
    sink_.add(cosine_ramp(kFlareStartS, kFlareDurationS, kTouchdownSinkMps - sink0));
    sink_.add(cosine_ramp(kTouchdownS, kGearStrokeS, -kTouchdownSinkMps));
    build_turbulence();
  }

  double duration_s() const noexcept override { return kTouchdownS + kRollOutS; }

  FlightState state(double t) const noexcept override {
    FlightState s;
    s.euler_rad.y() = theta_.value(t);
    s.euler_rate_radps.y() = theta_.rate(t);
    s.on_ground = t >= kTouchdownS;
    const double ax = ax_.value(t);
    const double v = approach_ground_speed_ + ax_.integral(t);
    s.ground_speed_mps = v;
    s.accel_inertial_mps2.x() = ax;
    s.accel_inertial_mps2.z() = sink_.rate(t) + interpolate(plunge_accel_, t);
    s.w_gust_mps = interpolate(gust_, t);
    if (s.on_ground) {
      const Ramp load = cosine_ramp(kTouchdownS, kGearLoadS, 1.0);
      const GearWeight w{load.value(t), load.rate(t), load.second_rate(t)};
      const double x = approach_ground_speed_ * (t - kOperateStartS) + ax_.integral2(t);
      s.accel_inertial_mps2.z() += roughness_vertical_accel(x, v, ax, w);
    }
    // The trajectory above is the main gear's; the cockpit follows the flare and the
    // derotation on the main gear rigidly.
    s.accel_inertial_mps2 += pitch_offset_accel_inertial(
        s.euler_rad.y(), s.euler_rate_radps.y(), theta_.second_rate(t), kCockpitFromMainGear_m);
    return s;
  }

 private:
  // Gust and plunge acceleration on the fixed base grid from the start of OPERATE (both start
  // from rest), so the realisation is the same whatever the sampling step. The gust fades out
  // over the flare (the low-altitude intensity goes to zero at the surface and the touchdown
  // stays clean); on the ground the gear carries the aircraft and the plunge response stops.
  void build_turbulence() {
    const std::size_t n =
        static_cast<std::size_t>(std::ceil((duration_s() - kOperateStartS) / kGustStepS)) + 2;
    gust_.assign(n, 0.0);
    plunge_accel_.assign(n, 0.0);
    DrydenVerticalGust dryden(DrydenParams{.sigma_mps = 1.5,
                                           .length_m = 60.0,
                                           .airspeed_mps = kApproachAirspeedMps,
                                           .step_s = kGustStepS,
                                           .seed = kGustSeed});
    const Ramp fade = cosine_ramp(kFlareStartS, kTouchdownS - kFlareStartS, -1.0);
    double w_a = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
      const double t = kOperateStartS + static_cast<double>(i) * kGustStepS;
      const double wg = (1.0 + fade.value(t)) * dryden.step();
      gust_[i] = wg;
      if (t < kTouchdownS) {
        plunge_accel_[i] = kPlungeRateInvS * (wg - w_a);
        w_a += kGustStepS * plunge_accel_[i];
      }
    }
  }

  static double interpolate(const std::vector<double>& grid, double t) noexcept {
    if (t <= kOperateStartS)
      return grid.front();
    const double pos = (t - kOperateStartS) / kGustStepS;
    const std::size_t i = static_cast<std::size_t>(pos);
    if (i + 1 >= grid.size())
      return grid.back();
    const double f = pos - static_cast<double>(i);
    return grid[i] + f * (grid[i + 1] - grid[i]);
  }

  RampProfile theta_;
  RampProfile sink_;  // vertical speed, down positive
  RampProfile ax_;
  double approach_ground_speed_;
  std::vector<double> gust_;
  std::vector<double> plunge_accel_;
};

}  // namespace

std::unique_ptr<ManeuverModel> make_landing_turbulence() {
  return std::make_unique<LandingTurbulence>();
}

}  // namespace mcc::maneuvers::detail

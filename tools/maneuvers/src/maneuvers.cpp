#include "mcc/maneuvers/maneuvers.hpp"

#include <array>
#include <cmath>
#include <cstddef>

#include "maneuver_model.hpp"

namespace mcc::maneuvers {

namespace {

struct Entry {
  std::string_view name;
  std::string_view story;
  std::unique_ptr<detail::ManeuverModel> (*make)();
};

// clang-format off
constexpr std::array<Entry, 6> kManeuvers{{
  {"rest", "every input zero: unaccelerated flight in still air; the platform must stay at neutral",
   &detail::make_rest},
  {"pitch-doublet", "pitch-stick doublet at 70 m/s: q = +-4 deg/s (1 - cos) pulses (theta +3 deg and back); "
   "cockpit 17 m ahead of the c.g., flight path following 0.8 s later",
   &detail::make_pitch_doublet},
  {"surge-step", "throttle increase in level flight: sustained +1.0 m/s^2 surge from 70 m/s "
   "(0.25 s rise), attitude level",
   &detail::make_surge_step},
  {"takeoff", "takeoff from full stop: 2.6 m/s^2 roll with runway roughness, rotation at 75 m/s "
   "to 12.5 deg in 6 s, lift-off at 8 deg (on_ground 1->0), climb to 10 m/s",
   &detail::make_takeoff},
  {"landing-turbulence", "approach at 70 m/s on 3 deg in Dryden vertical gusts (sigma 1.5 m/s), "
   "flare, touchdown at 0.8 m/s sink (on_ground 0->1, -5 m/s^2 spike), braked roll-out",
   &detail::make_landing_turbulence},
  {"aggressive-liftoff", "Section 6 case: takeoff roll, rotation at 75 m/s to 20 deg in 2.8 s "
   "(14.3 deg/s peak, cockpit rising on the main gear), climb rate to 25 m/s in 5 s",
   &detail::make_aggressive_liftoff},
}};
// clang-format on

constexpr std::array<std::string_view, kManeuvers.size()> kNames = [] {
  std::array<std::string_view, kManeuvers.size()> names{};
  for (std::size_t i = 0; i < kManeuvers.size(); ++i)
    names[i] = kManeuvers[i].name;
  return names;
}();

const Entry* find(std::string_view name) {
  for (const auto& e : kManeuvers) {
    if (e.name == name)
      return &e;
  }
  return nullptr;
}

// Tolerance of "t reaches a boundary": a sample within 1 % of a step of a phase boundary (or of
// the end) belongs to the later phase (is included). The relative term covers the rounding of
// k * dt with a float dt (relative error up to 6e-8), so that every dt = 0.016 / 2^n sees the
// same boundaries.
double boundary_tolerance(double t, double dt) {
  return 0.01 * dt + 1.0e-7 * t;
}

mcc::algo::Mode mode_at(double t, double dt) {
  if (t < kResetDurationS - boundary_tolerance(kResetDurationS, dt))
    return mcc::algo::Mode::Reset;
  if (t < kOperateStartS - boundary_tolerance(kOperateStartS, dt))
    return mcc::algo::Mode::Hold;
  return mcc::algo::Mode::Operate;
}

}  // namespace

std::span<const std::string_view> maneuver_names() {
  return kNames;
}

std::string_view maneuver_story(std::string_view name) {
  const Entry* e = find(name);
  return e != nullptr ? e->story : std::string_view{};
}

double maneuver_duration_s(std::string_view name) {
  const Entry* e = find(name);
  return e != nullptr ? e->make()->duration_s() : 0.0;
}

bool generate_maneuver(std::string_view name, float dt_s, std::vector<Sample>& out) {
  out.clear();
  const Entry* e = find(name);
  if (e == nullptr || !(dt_s >= kMinStepS && dt_s <= kMaxStepS))
    return false;
  const auto model = e->make();
  const double dt = static_cast<double>(dt_s);
  const double end = model->duration_s();
  const auto last = static_cast<std::size_t>(std::floor((end + boundary_tolerance(end, dt)) / dt));
  out.reserve(last + 1);
  const detail::FlightState initial = model->state(kOperateStartS);
  for (std::size_t k = 0; k <= last; ++k) {
    const double t = static_cast<double>(k) * dt;
    Sample s;
    s.t_s = static_cast<float>(t);
    s.mode = mode_at(t, dt);
    s.input =
        detail::to_aircraft_input(s.mode == mcc::algo::Mode::Operate ? model->state(t) : initial);
    out.push_back(s);
  }
  return true;
}

}  // namespace mcc::maneuvers

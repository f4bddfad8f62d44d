#pragma once
// Runway surface profile felt through the landing gear: a vertical displacement h(x) along the
// runway distance x. With gear transmission weight w(t) (0 airborne, 1 with full weight on
// wheels) the centroid's vertical position is z = w(t) h(x(t)); its exact second derivative is
//   z'' = w'' h + 2 w' h' V + w (h'' V^2 + h' a_x),   V = x', a_x = x''.
// The aircraft's own response (the algorithms add the listing's XKAS roughness on top).

#include <array>
#include <cmath>
#include <numbers>

namespace mcc::maneuvers::detail {

struct RoughnessWave {
  double amplitude_m;
  double wavelength_m;
  double phase_rad;
};

// Two undulations: a long one (2 mm over 45 m, ~1.7 Hz at 75 m/s) and a short one
// (0.2 mm over 12 m, ~6 Hz at 75 m/s): at most 0.22 + 0.31 m/s^2 at rotation speed,
// growing with V^2, nothing at standstill.
inline constexpr std::array<RoughnessWave, 2> kRunwayWaves{{
    {0.002, 45.0, 0.0},
    {0.0002, 12.0, 1.0},
}};

struct GearWeight {
  double value, rate, second_rate;  // w, w', w''
};

inline double roughness_vertical_accel(double x_m, double v_mps, double ax_mps2,
                                       const GearWeight& w) noexcept {
  double h = 0.0, h1 = 0.0, h2 = 0.0;
  for (const auto& wave : kRunwayWaves) {
    const double k = 2.0 * std::numbers::pi / wave.wavelength_m;
    const double arg = k * x_m + wave.phase_rad;
    h += wave.amplitude_m * std::sin(arg);
    h1 += wave.amplitude_m * k * std::cos(arg);
    h2 -= wave.amplitude_m * k * k * std::sin(arg);
  }
  return w.second_rate * h + 2.0 * w.rate * h1 * v_mps +
         w.value * (h2 * v_mps * v_mps + h1 * ax_mps2);
}

}  // namespace mcc::maneuvers::detail

#include "mcc/boards/algo_params.hpp"

#include <cmath>

namespace mcc::boards {

algo::PlatformGeometry geometry_of(const Board& board) noexcept {
  algo::PlatformGeometry g;
  for (int j = 0; j < 6; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      g.upper_bearings_s_m(i, j) = board.upper_bearings_s_m[uj][ui];
      g.lower_bearings_i_m(i, j) = board.lower_bearings_i_m[uj][ui];
    }
  }
  g.neutral_length_m = board.neutral_leg_length_m;
  return g;
}

algo::LimiterParams limiter_params_of(const Board& board, float dt_s) noexcept {
  algo::LimiterParams p;
  p.stroke.extension_m = board.extension_limit_m;
  p.stroke.retraction_m = board.retraction_limit_m;
  p.brake_decel_mps2 = board.brake_decel_mps2;
  p.dt_s = dt_s;
  if (dt_s == board.dt_s) {
    p.fade_in_cycles = board.fade_in_cycles;
  } else {
    const double n = std::round(static_cast<double>(board.fade_in_cycles) *
                                static_cast<double>(board.dt_s) / static_cast<double>(dt_s));
    p.fade_in_cycles = n < 1.0 ? 1 : static_cast<int>(n);
  }
  return p;
}

algo::CueingConfig cueing_config_of(const Board& board) noexcept {
  algo::CueingConfig c;
  c.dt_s = board.dt_s;
  c.pilot_head_z_m = board.pilot_head_s_m[2];
  return c;
}

}  // namespace mcc::boards

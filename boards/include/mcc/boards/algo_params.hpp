#pragma once
// A board's values in the form the algorithms take them.
//
// API:  algo::PlatformGeometry g = geometry_of(board);
//       algo::LimiterParams p = limiter_params_of(board);          // at the board's DT
//       algo::LimiterParams q = limiter_params_of(board, 0.002f);  // NC2 kept in seconds
//       algo::CueingConfig c = cueing_config_of(board);

#include "mcc/algo/cueing.hpp"
#include "mcc/algo/kinematics/leg_limiter.hpp"
#include "mcc/algo/kinematics/platform_geometry.hpp"
#include "mcc/boards/board.hpp"

namespace mcc::boards {

algo::PlatformGeometry geometry_of(const Board& board) noexcept;

// ACMAX, LLIMH/LLIML, NC2 and H for a loop running at dt_s. NC2 is a number of cycles of the
// board's DT; at another dt_s it is converted to the same duration in seconds (rounded, >= 1).
algo::LimiterParams limiter_params_of(const Board& board, float dt_s) noexcept;
inline algo::LimiterParams limiter_params_of(const Board& board) noexcept {
  return limiter_params_of(board, board.dt_s);
}

// DT and RRS(3) (Eq. 3.5) for the cueing algorithms.
algo::CueingConfig cueing_config_of(const Board& board) noexcept;

}  // namespace mcc::boards

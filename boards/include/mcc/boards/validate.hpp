#pragma once
// Validation of a board before use. Every error names the field with its board-file key
// (docs/boards.md), e.g. "geometry.neutral_leg_length_m" or "can.actuator_node_ids[2]".
//
// Checks: every number finite; the neutral pose a valid solution (each leg's bearing distance
// within 1 mm of LENEUT; the listing's own geometry gives 3.2650176 m against LENEUT 3.2649);
// no two upper or two lower bearings within 1 mm; the INVPLF Jacobian well conditioned at
// neutral; stroke limits positive and shorter than the leg; ACMAX > 0 and below the actuator
// acceleration limit; NC2 >= 1; dt > 0; actuator model positive, park inside the stroke,
// timeouts of at least one step; CAN node ids in 1..127 and distinct.

#include <string>
#include <vector>

#include "mcc/boards/board.hpp"

namespace mcc::boards {

struct BoardError {
  std::string field;    // board-file key, e.g. "stroke.extension_m"
  std::string message;  // what is wrong, with the offending value
};

// "field: message" lines joined by '\n'.
std::string to_string(const std::vector<BoardError>& errors);

// Tolerances of the checks.
inline constexpr double kNeutralLengthToleranceM = 1e-3;  // legs at zero pose vs LENEUT
inline constexpr double kCoincidentBearingM = 1e-3;       // minimum bearing separation
// Smallest accepted reciprocal condition number (sigma_min / sigma_max) of the INVPLF
// Jacobian at neutral. A real hexapod is of order 0.1; INVPLF itself flags pivots below 1e-5.
inline constexpr double kMinNeutralJacobianRcond = 1e-3;

// Empty when the board is valid.
std::vector<BoardError> validate_board(const Board& board);

}  // namespace mcc::boards

#pragma once
// The built-in boards by name, and the build's default board (CMake cache variable MCC_BOARD,
// default "langley-vms").
//
// API:  const Board* b = find_builtin_board("langley-vms");
//       default_board_name();  builtin_boards();

#include <span>
#include <string_view>

#include "mcc/boards/board.hpp"

namespace mcc::boards {

struct BuiltinBoard {
  std::string_view name;
  std::string_view description;
  const Board* board;
};

std::span<const BuiltinBoard> builtin_boards() noexcept;

// nullptr when no built-in board has that name.
const Board* find_builtin_board(std::string_view name) noexcept;

// The board compiled in as the default (MCC_BOARD).
std::string_view default_board_name() noexcept;

}  // namespace mcc::boards

#include "mcc/boards/registry.hpp"

#include <array>

#include "mcc/boards/langley_vms.hpp"

#ifndef MCC_DEFAULT_BOARD
#error "MCC_DEFAULT_BOARD must be defined by the build (CMake cache variable MCC_BOARD)"
#endif

namespace mcc::boards {

namespace {
constexpr std::array<BuiltinBoard, 1> kBuiltinBoards{{
    {"langley-vms",
     "NASA Langley Visual Motion Simulator: JACKDRVR geometry and limits (listing 8.6), "
     "2-Hz actuators (Section 6)",
     &kLangleyVms},
}};
}  // namespace

std::span<const BuiltinBoard> builtin_boards() noexcept {
  return kBuiltinBoards;
}

const Board* find_builtin_board(std::string_view name) noexcept {
  for (const BuiltinBoard& b : kBuiltinBoards) {
    if (b.name == name)
      return b.board;
  }
  return nullptr;
}

std::string_view default_board_name() noexcept {
  return MCC_DEFAULT_BOARD;
}

}  // namespace mcc::boards

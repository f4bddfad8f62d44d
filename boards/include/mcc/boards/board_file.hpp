#pragma once
// Board files (TOML, parsed with toml++; format in docs/boards.md, example
// boards/langley-vms.toml) and the run-time choice of board every program offers:
// `--board NAME` (a built-in) or `--board-file PATH`.
//
// API:  BoardLoadResult r = select_board(name_or_empty, path_or_empty);
//       if (!r.ok()) { print r.error_text(); exit non-zero; }  use r.board->board

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mcc/boards/board.hpp"
#include "mcc/boards/validate.hpp"

namespace mcc::boards {

struct NamedBoard {
  std::string name;
  std::string description;
  Board board;
};

struct BoardLoadResult {
  std::optional<NamedBoard> board;  // set only when parsing and validation passed
  std::vector<BoardError> errors;   // each names its field ("file" for I/O / syntax errors)
  bool ok() const noexcept { return board.has_value(); }
  std::string error_text() const { return to_string(errors); }
};

// Parses and validates a board. `source` names the text in messages (a path).
BoardLoadResult parse_board_toml(std::string_view toml_text, std::string_view source = "<board>");
BoardLoadResult load_board_file(const std::string& path);

// `--board NAME` / `--board-file PATH`: a non-empty path wins over the name, both given is an
// error, neither gives the default board (MCC_BOARD). Built-in boards are validated too.
BoardLoadResult select_board(std::string_view name, std::string_view path);

}  // namespace mcc::boards

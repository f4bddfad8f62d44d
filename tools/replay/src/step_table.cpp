#include "mcc/replay/step_table.hpp"

#include "mcc/replay/input_csv.hpp"

namespace mcc::replay {

std::size_t StepTable::add_columns(std::span<const std::string_view> names) {
  const std::size_t first = names_.size();
  for (const std::string_view n : names)
    names_.emplace_back(n);
  return first;
}

void StepTable::allocate_rows(std::size_t rows) {
  rows_ = rows;
  values_.assign(rows * names_.size(), 0.0f);
}

std::optional<std::size_t> StepTable::column_index(std::string_view name) const noexcept {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == name)
      return c;
  }
  return std::nullopt;
}

void StepTable::append_csv(std::string& out) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (c != 0)
      out += ',';
    out += names_[c];
  }
  out += '\n';
  for (std::size_t r = 0; r < rows_; ++r) {
    const auto values = row(r);
    for (std::size_t c = 0; c < values.size(); ++c) {
      if (c != 0)
        out += ',';
      append_float(out, values[c]);
    }
    out += '\n';
  }
}

}  // namespace mcc::replay

#pragma once
// The replay output: a table of one row per step, built from blocks of columns that separate
// modules register (the desired platform states now; legs, limited legs, INVPLF pose and the
// brake flag later), filled in memory during the run and written only once the run succeeded.
// Values are float (the precision of the algorithm), written as %.9g.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mcc::replay {

class StepTable {
 public:
  // Appends a block of columns; returns the index of its first column. Call before
  // allocate_rows(). Names must be unique.
  std::size_t add_columns(std::span<const std::string_view> names);

  // Allocates `rows` zero-filled rows. After this, row() never allocates.
  void allocate_rows(std::size_t rows);

  std::size_t rows() const noexcept { return rows_; }
  std::size_t columns() const noexcept { return names_.size(); }
  const std::vector<std::string>& column_names() const noexcept { return names_; }
  std::optional<std::size_t> column_index(std::string_view name) const noexcept;

  std::span<float> row(std::size_t i) noexcept {
    return {values_.data() + i * names_.size(), names_.size()};
  }
  std::span<const float> row(std::size_t i) const noexcept {
    return {values_.data() + i * names_.size(), names_.size()};
  }
  float at(std::size_t row_index, std::size_t column) const noexcept {
    return values_[row_index * names_.size() + column];
  }

  // Appends the header line and every row as CSV ("%.9g" per value).
  void append_csv(std::string& out) const;

 private:
  std::vector<std::string> names_;
  std::vector<float> values_;
  std::size_t rows_ = 0;
};

}  // namespace mcc::replay

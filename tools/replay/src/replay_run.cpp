#include "mcc/replay/replay_run.hpp"

#include <cmath>

namespace mcc::replay {

void CommandColumns::step(const StepContext& ctx, std::span<float> out) noexcept {
  const auto& c = ctx.command;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out[0 + k] = c.position_m(i);
    out[3 + k] = c.euler_rad(i);
    out[6 + k] = c.velocity_mps(i);
    out[9 + k] = c.euler_rate_radps(i);
    out[12 + k] = c.accel_mps2(i);
  }
}

ReplayRunner::ReplayRunner(mcc::algo::MotionCueing& cueing, std::vector<OutputStage*> stages)
    : cueing_(cueing), stages_(std::move(stages)) {}

void ReplayRunner::prepare(std::size_t rows) {
  table_ = StepTable{};
  offsets_.clear();
  table_.add_columns(kStepColumns);
  for (OutputStage* s : stages_)
    offsets_.push_back(table_.add_columns(s->columns()));
  table_.allocate_rows(rows);
}

void ReplayRunner::run(std::span<const maneuvers::Sample> samples) noexcept {
  const std::size_t n = std::min(samples.size(), table_.rows());
  for (std::size_t i = 0; i < n; ++i) {
    const maneuvers::Sample& s = samples[i];
    const PreStepContext pre{i, s, cueing_};
    for (OutputStage* stage : stages_)
      stage->before_step(pre);
    const mcc::algo::PlatformCommand& cmd = cueing_.step(s.mode, s.input);
    const std::span<float> row = table_.row(i);
    row[0] = s.t_s;
    row[1] = static_cast<float>(static_cast<int>(s.mode));
    for (std::size_t k = 0; k < stages_.size(); ++k) {
      OutputStage& stage = *stages_[k];
      const StepContext ctx{i, s, cmd, cueing_, row};
      stage.step(ctx, row.subspan(offsets_[k], stage.columns().size()));
    }
  }
}

CellIndex find_non_finite(const StepTable& table) noexcept {
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const auto row = table.row(r);
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (!std::isfinite(row[c]))
        return {r, c};
    }
  }
  return {table.rows(), 0};
}

}  // namespace mcc::replay

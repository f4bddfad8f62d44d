#pragma once
// The replay loop: every sample goes through the cueing algorithm, then through a list of
// output stages, each of which fills its own block of columns of the step's row.
//
// Extending the output means writing another OutputStage and adding it to the list after
// CommandColumns (KinematicsColumns, kinematics_columns.hpp, is the one of issue 3: legs,
// limited legs, INVPLF pose, brake); the runner, the table and the writer stay as they are. A
// stage sees the cueing command of the step, the columns of the stages before it, and the
// algorithm itself. Feedback into the algorithm that must act on the step itself (RESETC2's
// braked branch: MotionCueing::reset_from_pose() before the RESET step) goes in before_step(),
// which the runner calls before the algorithm's step().

#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "mcc/algo/cueing.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "mcc/replay/step_table.hpp"

namespace mcc::replay {

struct StepContext {
  std::size_t step;                           // 0-based step index
  const maneuvers::Sample& sample;            // this step's input
  const mcc::algo::PlatformCommand& command;  // desired platform states of this step
  mcc::algo::MotionCueing& cueing;            // for feedback into the algorithm
  std::span<const float> row;                 // the row so far (earlier stages filled)
};

// What a stage sees before the algorithm's step (no command yet).
struct PreStepContext {
  std::size_t step;                 // 0-based step index
  const maneuvers::Sample& sample;  // this step's input (mode and aircraft states)
  mcc::algo::MotionCueing& cueing;  // for feedback into the algorithm
};

class OutputStage {
 public:
  virtual ~OutputStage() = default;
  // Called once per step before the algorithm's step(), in stage order (default: nothing).
  // Runs in the step loop: must not allocate, throw or do I/O.
  virtual void before_step(const PreStepContext& ctx) noexcept { (void)ctx; }
  // Column names of this stage, in order; constant for the stage's lifetime.
  virtual std::span<const std::string_view> columns() const noexcept = 0;
  // Fills `out` (one value per column) for this step. Runs in the step loop: must not
  // allocate, throw or do I/O.
  virtual void step(const StepContext& ctx, std::span<float> out) noexcept = 0;
};

// The leading columns every output has.
inline constexpr std::array<std::string_view, 2> kStepColumns{"t", "mode"};

// The desired platform states of comint2 (PlatformCommand).
class CommandColumns final : public OutputStage {
 public:
  static constexpr std::array<std::string_view, 15> kNames{"x",      "y",    "z",   "phi", "theta",
                                                           "psi",    "xd",   "yd",  "zd",  "phid",
                                                           "thetad", "psid", "xdd", "ydd", "zdd"};
  std::span<const std::string_view> columns() const noexcept override { return kNames; }
  void step(const StepContext& ctx, std::span<float> out) noexcept override;
};

class ReplayRunner {
 public:
  // The stages are borrowed and must outlive the runner.
  ReplayRunner(mcc::algo::MotionCueing& cueing, std::vector<OutputStage*> stages);

  // Builds the table's columns (t, mode, then each stage's) and allocates `rows` rows.
  void prepare(std::size_t rows);

  // Runs the samples (at most the prepared rows) through the algorithm and the stages: per step
  // every stage's before_step(), the algorithm's step(), every stage's step(). Only those run
  // per step: nothing here allocates.
  void run(std::span<const maneuvers::Sample> samples) noexcept;

  const StepTable& table() const noexcept { return table_; }

 private:
  mcc::algo::MotionCueing& cueing_;
  std::vector<OutputStage*> stages_;
  std::vector<std::size_t> offsets_;  // first column of each stage
  StepTable table_;
};

// The first cell of the table that is not finite, as (row, column); rows() if none.
struct CellIndex {
  std::size_t row;
  std::size_t column;
};
CellIndex find_non_finite(const StepTable& table) noexcept;

}  // namespace mcc::replay

#pragma once
// What mcc-replay tells the user on stderr besides errors: warnings where a firmware would
// refuse a mode transition, and the --summary text. Both are computed from the finished table.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mcc/replay/step_table.hpp"

namespace mcc::replay {

// "At neutral": every desired platform state within these bounds of zero. RESETC2 reaches
// neutral asymptotically (overdamped, slowest pole 0.38 rad/s), so an exact zero would never
// come; 1 mm / 1 mrad (0.06 deg) is well below what a pilot or the actuators resolve.
struct NeutralTolerance {
  float position_m = 1.0e-3f;
  float angle_rad = 1.0e-3f;
  float velocity_mps = 1.0e-3f;
  float rate_radps = 1.0e-3f;
};

// True if row `r` of a table with the CommandColumns is at neutral.
bool at_neutral(const StepTable& table, std::size_t r, const NeutralTolerance& tol = {});

// One warning per transition a firmware would refuse: not starting in RESET (RESETC2 needs a
// RESET step), HOLD other than after a RESET that reached neutral, OPERATE other than after
// HOLD. `first_line` is the input line of row 0 (2: after the header). The replay still runs
// the steps as given.
std::vector<std::string> mode_transition_warnings(const StepTable& table, std::size_t first_line,
                                                  const NeutralTolerance& tol = {});

struct SummaryInfo {
  std::string_view algorithm;  // e.g. "optimal", "nonlinear (3 presentations)"
  float dt_s = 0.0f;
  double run_time_s = -1.0;  // wall time of the step loop; < 0: not shown
  std::size_t warnings = 0;
};

// Short human summary: steps and duration per mode, peak |x|,|y|,|z| and |phi|,|theta|,|psi|
// of the desired platform states in OPERATE, whether the run ended at neutral.
std::string format_summary(const StepTable& table, const SummaryInfo& info,
                           const NeutralTolerance& tol = {});

}  // namespace mcc::replay

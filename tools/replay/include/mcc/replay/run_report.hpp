#pragma once
// What mcc-replay tells the user on stderr besides errors: warnings where a firmware would
// refuse a mode transition, and the --summary text. Both are computed from the finished table.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mcc/replay/kinematics_columns.hpp"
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

// What the summary says about the kinematics stage (KinematicsColumns) besides its columns.
struct KinematicsSummaryInfo {
  std::string_view board;           // e.g. "langley-vms" or the board file's name
  std::string_view limiter;         // "seed" or "envelope"
  float extension_limit_m = 0.0f;   // LLIMH
  float retraction_limit_m = 0.0f;  // LLIML (a magnitude)
  KinematicsStats stats{};
};

struct SummaryInfo {
  std::string_view algorithm;  // e.g. "optimal", "nonlinear (3 presentations)"
  float dt_s = 0.0f;
  double run_time_s = -1.0;  // wall time of the step loop; < 0: not shown
  std::size_t warnings = 0;
  const KinematicsSummaryInfo* kinematics = nullptr;  // null: no kinematics lines
};

// Braking figures of a table with the KinematicsColumns, from its brake and mode columns.
struct BrakeFigures {
  std::size_t braked_steps = 0;    // rows with brake = 1
  std::size_t onsets = 0;          // 0 -> 1 transitions (a first row braked counts)
  std::size_t releases = 0;        // 1 -> 0 transitions outside RESET (the limiter released)
  std::size_t reset_clears = 0;    // 1 -> 0 transitions on a RESET row (RESETC2 braked branch)
  float first_onset_t_s = -1.0f;   // t of the first braked row; < 0: never braked
  float last_release_t_s = -1.0f;  // t of the last 1 -> 0 transition; < 0: none
  bool ended_braked = false;
};
BrakeFigures brake_figures(const StepTable& table);

// Largest use of the stroke by one leg: max over the rows of v / LLIMH for v >= 0 and -v / LLIML
// for v < 0, with v the column `r<leg>` (limited) or `l<leg>` (desired), leg 1..6. 0 when the
// column is missing.
struct LegUse {
  float min_m = 0.0f;  // most negative value (retraction)
  float max_m = 0.0f;  // most positive value (extension)
  float use = 0.0f;    // fraction of the limit on its side
};
LegUse leg_use(const StepTable& table, std::string_view column, float extension_limit_m,
               float retraction_limit_m);

// Short human summary: steps and duration per mode, peak |x|,|y|,|z| and |phi|,|theta|,|psi|
// of the desired platform states in OPERATE, whether the run ended at neutral; with
// info.kinematics: board and limiter, per leg the range of the limited extension and its
// largest use of the stroke (and the desired one's), time braked, onsets, releases, whether the
// run ended braked, INVPLF failures and iterations, RESETC2 braked resets.
std::string format_summary(const StepTable& table, const SummaryInfo& info,
                           const NeutralTolerance& tol = {});

}  // namespace mcc::replay

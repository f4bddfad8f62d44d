#include "mcc/replay/run_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "mcc/replay/replay_run.hpp"

namespace mcc::replay {

namespace {

constexpr float kReset = 1.0f, kHold = 2.0f, kOperate = 3.0f;
constexpr double kRadToDeg = 57.29577951308232;

// Indices of the CommandColumns in a table (resolved by name, so appended blocks do not
// matter).
struct CommandIndex {
  std::array<std::size_t, CommandColumns::kNames.size()> col{};
  bool ok = true;
  explicit CommandIndex(const StepTable& t) {
    for (std::size_t k = 0; k < col.size(); ++k) {
      const auto c = t.column_index(CommandColumns::kNames[k]);
      ok = ok && c.has_value();
      col[k] = c.value_or(0);
    }
  }
};

std::string fixed(int decimals, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, a);
  return buf;
}
std::string general(int digits, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, a);
  return buf;
}

const char* mode_name(float m) {
  if (m == kReset)
    return "RESET";
  if (m == kHold)
    return "HOLD";
  if (m == kOperate)
    return "OPERATE";
  return "?";
}

std::string largest_offset(const StepTable& t, std::size_t r) {
  const CommandIndex ci(t);
  std::size_t worst = 0;
  float worst_v = -1.0f;
  for (std::size_t k = 0; k < ci.col.size() - 3; ++k) {  // positions .. rates, not accels
    const float v = std::fabs(t.at(r, ci.col[k]));
    if (v > worst_v) {
      worst_v = v;
      worst = k;
    }
  }
  // Units of the CommandColumns groups: x y z, phi theta psi, xd yd zd, phid thetad psid.
  constexpr std::array<std::string_view, 4> kUnits{" m", " rad", " m/s", " rad/s"};
  std::string s = "|";
  s.append(CommandColumns::kNames[worst]);
  s.append("| = ");
  s.append(general(3, static_cast<double>(worst_v)));
  s.append(kUnits[worst / 3]);
  return s;
}

std::string signed_fixed(int decimals, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f", decimals, a);
  return buf;
}

std::string format_kinematics(const StepTable& table, const KinematicsSummaryInfo& k, float dt_s) {
  const double dt = static_cast<double>(dt_s);
  std::string s = "  board " + std::string(k.board) + ", limiter " + std::string(k.limiter) +
                  " (LLIMH " + fixed(4, static_cast<double>(k.extension_limit_m)) + " m, LLIML " +
                  fixed(4, static_cast<double>(k.retraction_limit_m)) + " m)\n";
  s += "  legs, limited r (desired l): range, largest use of the stroke (fraction of the limit "
       "on its side)\n";
  for (int j = 1; j <= 6; ++j) {
    const std::string n = std::to_string(j);
    const LegUse r = leg_use(table, "r" + n, k.extension_limit_m, k.retraction_limit_m);
    const LegUse l = leg_use(table, "l" + n, k.extension_limit_m, k.retraction_limit_m);
    s += "    leg " + n + ": r [" + signed_fixed(4, static_cast<double>(r.min_m)) + ", " +
         signed_fixed(4, static_cast<double>(r.max_m)) + "] m, use " +
         fixed(4, static_cast<double>(r.use)) + " (l [" +
         signed_fixed(4, static_cast<double>(l.min_m)) + ", " +
         signed_fixed(4, static_cast<double>(l.max_m)) + "] m, use " +
         fixed(4, static_cast<double>(l.use)) + ")\n";
  }
  const BrakeFigures b = brake_figures(table);
  s += "  braked: " + std::to_string(b.braked_steps) + " steps (" +
       fixed(3, static_cast<double>(b.braked_steps) * dt) + " s), " + std::to_string(b.onsets) +
       " onset(s), " + std::to_string(b.releases) + " release(s), " +
       std::to_string(b.reset_clears) + " cleared by RESET";
  if (b.first_onset_t_s >= 0.0f)
    s += ", first onset at t = " + fixed(3, static_cast<double>(b.first_onset_t_s)) + " s";
  if (b.last_release_t_s >= 0.0f)
    s += ", last release at t = " + fixed(3, static_cast<double>(b.last_release_t_s)) + " s";
  s += "\n  ended braked: " + std::string(b.ended_braked ? "yes" : "no") + "\n";
  const KinematicsStats& st = k.stats;
  const double mean =
      st.steps == 0 ? 0.0
                    : static_cast<double>(st.invplf_iterations) / static_cast<double>(st.steps);
  s += "  INVPLF: " + std::to_string(st.invplf_failures) + " failed solves of " +
       std::to_string(st.steps) + " (" + std::to_string(st.invplf_singular) +
       " singular; last good pose kept), iterations mean " + fixed(3, mean) + ", max " +
       std::to_string(st.invplf_max_iterations) + "\n";
  s += "  RESETC2 braked resets (reset from the INVPLF pose): " +
       std::to_string(st.reset_feedbacks) + "\n";
  return s;
}

}  // namespace

BrakeFigures brake_figures(const StepTable& table) {
  BrakeFigures f;
  const auto brake_col = table.column_index("brake");
  const auto mode_col = table.column_index("mode");
  if (!brake_col || !mode_col || table.rows() == 0)
    return f;
  bool prev = false;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const bool b = table.at(r, *brake_col) != 0.0f;
    const float t = table.at(r, 0);
    if (b) {
      ++f.braked_steps;
      if (!prev) {
        ++f.onsets;
        if (f.first_onset_t_s < 0.0f)
          f.first_onset_t_s = t;
      }
    } else if (prev) {
      if (table.at(r, *mode_col) == kReset)
        ++f.reset_clears;
      else
        ++f.releases;
      f.last_release_t_s = t;
    }
    prev = b;
  }
  f.ended_braked = prev;
  return f;
}

LegUse leg_use(const StepTable& table, std::string_view column, float extension_limit_m,
               float retraction_limit_m) {
  LegUse u;
  const auto c = table.column_index(column);
  if (!c)
    return u;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const float v = table.at(r, *c);
    u.min_m = std::min(u.min_m, v);
    u.max_m = std::max(u.max_m, v);
    const float use = v >= 0.0f ? v / extension_limit_m : -v / retraction_limit_m;
    u.use = std::max(u.use, use);
  }
  return u;
}

bool at_neutral(const StepTable& table, std::size_t r, const NeutralTolerance& tol) {
  const CommandIndex ci(table);
  if (!ci.ok || r >= table.rows())
    return false;
  // CommandColumns order: x y z, phi theta psi, xd yd zd, phid thetad psid, xdd ydd zdd.
  const std::array<float, 4> bound{tol.position_m, tol.angle_rad, tol.velocity_mps, tol.rate_radps};
  for (std::size_t k = 0; k < 12; ++k) {
    if (!(std::fabs(table.at(r, ci.col[k])) <= bound[k / 3]))
      return false;
  }
  return true;
}

std::vector<std::string> mode_transition_warnings(const StepTable& table, std::size_t first_line,
                                                  const NeutralTolerance& tol) {
  std::vector<std::string> w;
  const auto mode_col = table.column_index("mode");
  if (!mode_col)
    return w;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const float m = table.at(r, *mode_col);
    const std::string where = "line " + std::to_string(first_line + r) + ": ";
    if (r == 0) {
      if (m != kReset) {
        w.push_back(where + "the run starts in " + mode_name(m) +
                    "; a firmware starts in RESET (RESETC2 needs a RESET step first)");
      }
      continue;
    }
    const float prev = table.at(r - 1, *mode_col);
    if (m == prev)
      continue;
    if (m == kHold && prev == kReset && !at_neutral(table, r - 1, tol)) {
      w.push_back(where + "HOLD before RESET reached neutral (" + largest_offset(table, r - 1) +
                  " at the last RESET step); a firmware would refuse it");
    } else if (m == kHold && prev == kOperate) {
      w.push_back(where +
                  "HOLD straight after OPERATE; a firmware allows HOLD only after RESET "
                  "has reached neutral");
    } else if (m == kOperate && prev != kHold) {
      w.push_back(where + "OPERATE straight after " + mode_name(prev) +
                  "; a firmware allows OPERATE only after HOLD");
    }
  }
  return w;
}

std::string format_summary(const StepTable& table, const SummaryInfo& info,
                           const NeutralTolerance& tol) {
  std::string s = "mcc-replay summary: algorithm " + std::string(info.algorithm) + ", dt " +
                  general(6, static_cast<double>(info.dt_s)) + " s, " +
                  std::to_string(table.rows()) + " steps (" +
                  fixed(3, static_cast<double>(table.rows()) * static_cast<double>(info.dt_s)) +
                  " s)\n";
  const auto mode_col = table.column_index("mode");
  const CommandIndex ci(table);
  if (!mode_col || !ci.ok || table.rows() == 0)
    return s;
  std::array<std::size_t, 3> steps{};
  std::array<double, 6> peak{};
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const float m = table.at(r, *mode_col);
    const auto k = static_cast<std::size_t>(m) - 1;
    if (k < 3)
      ++steps[k];
    if (m != kOperate)
      continue;
    for (std::size_t j = 0; j < 6; ++j) {
      peak[j] = std::max(peak[j], static_cast<double>(std::fabs(table.at(r, ci.col[j]))));
    }
  }
  const char* names[3] = {"RESET", "HOLD", "OPERATE"};
  for (std::size_t k = 0; k < 3; ++k) {
    s += "  " + std::string(names[k]) + ": " + std::to_string(steps[k]) + " steps (" +
         fixed(3, static_cast<double>(steps[k]) * static_cast<double>(info.dt_s)) + " s)\n";
  }
  if (steps[2] != 0) {
    s += "  peak in OPERATE: |x| " + fixed(4, peak[0]) + " m, |y| " + fixed(4, peak[1]) +
         " m, |z| " + fixed(4, peak[2]) + " m; |phi| " + fixed(3, peak[3] * kRadToDeg) +
         " deg, |theta| " + fixed(3, peak[4] * kRadToDeg) + " deg, |psi| " +
         fixed(3, peak[5] * kRadToDeg) + " deg\n";
  }
  const std::size_t last = table.rows() - 1;
  const bool neutral = at_neutral(table, last, tol);
  s += std::string("  ended at neutral: ") + (neutral ? "yes" : "no") + " (last mode " +
       mode_name(table.at(last, *mode_col)) +
       (neutral ? ")" : ", " + largest_offset(table, last) + ")") + "\n";
  if (info.kinematics != nullptr)
    s += format_kinematics(table, *info.kinematics, info.dt_s);
  s += "  mode-transition warnings: " + std::to_string(info.warnings) + "\n";
  if (info.run_time_s >= 0.0) {
    s += "  step loop: " + fixed(1, info.run_time_s * 1e3) + " ms (" +
         fixed(3, info.run_time_s * 1e6 / static_cast<double>(table.rows())) + " us/step)\n";
  }
  return s;
}

}  // namespace mcc::replay

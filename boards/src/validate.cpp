#include "mcc/boards/validate.hpp"

#include <cmath>
#include <cstdio>
#include <string_view>

#include <Eigen/SVD>

#include "mcc/algo/kinematics/invplf.hpp"
#include "mcc/boards/algo_params.hpp"

namespace mcc::boards {

namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string indexed(std::string_view field, std::size_t j) {
  return std::string(field) + "[" + std::to_string(j) + "]";
}

class Checker {
 public:
  explicit Checker(std::vector<BoardError>& errors) : errors_(errors) {}

  void fail(std::string field, std::string message) {
    errors_.push_back({std::move(field), std::move(message)});
  }
  bool finite(const std::string& field, float v) {
    if (std::isfinite(v))
      return true;
    fail(field, "not a finite number (" + fmt(static_cast<double>(v)) + ")");
    return false;
  }
  bool positive(const std::string& field, float v, std::string_view unit) {
    if (!finite(field, v))
      return false;
    if (v > 0.0f)
      return true;
    fail(field, "must be > 0 " + std::string(unit) + " (is " + fmt(static_cast<double>(v)) + ")");
    return false;
  }

 private:
  std::vector<BoardError>& errors_;
};

double distance(const Point3& a, const Point3& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    s += d * d;
  }
  return std::sqrt(s);
}

// Finite numbers in the bearing tables; false if any is not.
bool check_table(Checker& c, std::string_view field, const BearingTable& t) {
  bool ok = true;
  for (std::size_t j = 0; j < 6; ++j) {
    for (std::size_t i = 0; i < 3; ++i)
      ok = c.finite(indexed(field, j), t[j][i]) && ok;
  }
  return ok;
}

void check_coincident(Checker& c, std::string_view field, const BearingTable& t) {
  for (std::size_t j = 0; j < 6; ++j) {
    for (std::size_t k = j + 1; k < 6; ++k) {
      const double d = distance(t[j], t[k]);
      if (d < kCoincidentBearingM) {
        c.fail(indexed(field, k), "coincides with bearing " + std::to_string(j) + " (" + fmt(d) +
                                      " m apart, minimum " + fmt(kCoincidentBearingM) + " m)");
      }
    }
  }
}

void check_geometry(Checker& c, const Board& b) {
  const bool upper_ok = check_table(c, "geometry.upper_bearings_s_m", b.upper_bearings_s_m);
  const bool lower_ok = check_table(c, "geometry.lower_bearings_i_m", b.lower_bearings_i_m);
  for (std::size_t i = 0; i < 3; ++i)
    c.finite("geometry.pilot_head_s_m", b.pilot_head_s_m[i]);
  const bool leneut_ok = c.positive("geometry.neutral_leg_length_m", b.neutral_leg_length_m, "m");
  if (!upper_ok || !lower_ok)
    return;
  check_coincident(c, "geometry.upper_bearings_s_m", b.upper_bearings_s_m);
  check_coincident(c, "geometry.lower_bearings_i_m", b.lower_bearings_i_m);
  if (!leneut_ok)
    return;

  // The neutral pose (R_I = 0, zero angles, zero extensions) must solve the geometry.
  bool neutral_ok = true;
  for (std::size_t j = 0; j < 6; ++j) {
    const double len = distance(b.upper_bearings_s_m[j], b.lower_bearings_i_m[j]);
    const double err = len - static_cast<double>(b.neutral_leg_length_m);
    if (std::abs(err) > kNeutralLengthToleranceM) {
      neutral_ok = false;
      c.fail("geometry.neutral_leg_length_m", fmt(static_cast<double>(b.neutral_leg_length_m)) +
                                                  " m is not the neutral length of leg " +
                                                  std::to_string(j + 1) + ": its bearings are " +
                                                  fmt(len) + " m apart (tolerance " +
                                                  fmt(kNeutralLengthToleranceM) + " m)");
    }
  }
  if (!neutral_ok)
    return;

  // The INVPLF Jacobian at neutral (F = 0 there): INVPLF must be able to move off neutral.
  const algo::InvplfSystem sys =
      algo::invplf_system(geometry_of(b), algo::PlatformPose{}, algo::LegVector::Zero());
  const Eigen::Matrix<double, 6, 6> jd = sys.jacobian.cast<double>();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(jd);
  const auto& s = svd.singularValues();
  const double rcond = s(0) > 0.0 ? s(5) / s(0) : 0.0;
  if (!(rcond >= kMinNeutralJacobianRcond)) {
    c.fail("geometry",
           "the leg Jacobian is singular at the neutral pose (sigma_min/sigma_max = " + fmt(rcond) +
               ", minimum " + fmt(kMinNeutralJacobianRcond) +
               "): upper_bearings_s_m / lower_bearings_i_m do not fix all six degrees of freedom");
  }
}

void check_stroke_and_braking(Checker& c, const Board& b) {
  const float leneut = b.neutral_leg_length_m;
  if (c.positive("stroke.extension_m", b.extension_limit_m, "m (LLIMH, an extension)") &&
      std::isfinite(leneut) && b.extension_limit_m >= leneut) {
    c.fail("stroke.extension_m", "must be shorter than the neutral leg length");
  }
  if (c.positive("stroke.retraction_m", b.retraction_limit_m,
                 "m (LLIML, the retraction as a magnitude)") &&
      std::isfinite(leneut) && b.retraction_limit_m >= leneut) {
    c.fail("stroke.retraction_m", "must be shorter than the neutral leg length");
  }
  if (c.positive("braking.decel_mps2", b.brake_decel_mps2, "m/s^2 (ACMAX)") &&
      std::isfinite(b.actuator.max_accel_mps2) && b.brake_decel_mps2 >= b.actuator.max_accel_mps2) {
    c.fail("braking.decel_mps2", "ACMAX " + fmt(static_cast<double>(b.brake_decel_mps2)) +
                                     " must be below actuator.max_accel_mps2 (Appendix A)");
  }
  if (b.fade_in_cycles < 1) {
    c.fail("braking.fade_in_cycles",
           "must be >= 1 (NC2, is " + std::to_string(b.fade_in_cycles) + ")");
  }
  c.positive("loop.dt_s", b.dt_s, "s");
}

void check_actuator(Checker& c, const Board& b) {
  const ActuatorModel& a = b.actuator;
  if (c.positive("actuator.bandwidth_hz", a.bandwidth_hz, "Hz") && std::isfinite(b.dt_s) &&
      b.dt_s > 0.0f && a.bandwidth_hz >= 0.5f / b.dt_s) {
    c.fail("actuator.bandwidth_hz", "must be below the loop's Nyquist frequency " +
                                        fmt(0.5 / static_cast<double>(b.dt_s)) + " Hz");
  }
  c.positive("actuator.max_velocity_mps", a.max_velocity_mps, "m/s");
  c.positive("actuator.max_accel_mps2", a.max_accel_mps2, "m/s^2");
  if (c.finite("actuator.park_extension_m", a.park_extension_m) &&
      (a.park_extension_m > b.extension_limit_m || a.park_extension_m < -b.retraction_limit_m)) {
    c.fail("actuator.park_extension_m",
           fmt(static_cast<double>(a.park_extension_m)) +
               " m is outside the stroke [-retraction_m, extension_m]");
  }
  c.positive("actuator.following_error_m", a.following_error_m, "m");
  const std::pair<const char*, float> timeouts[] = {
      {"actuator.command_timeout_s", a.command_timeout_s},
      {"actuator.feedback_timeout_s", a.feedback_timeout_s},
      {"actuator.settle_timeout_s", a.settle_timeout_s}};
  for (const auto& [field, value] : timeouts) {
    if (c.positive(field, value, "s") && std::isfinite(b.dt_s) && value < b.dt_s) {
      c.fail(field, "must be at least one loop step (loop.dt_s)");
    }
  }
}

void check_can(Checker& c, const Board& b) {
  constexpr int kMaxNodeId = 127;  // CANopen node ids 1..127
  auto valid = [](int id) { return id >= 1 && id <= kMaxNodeId; };
  for (std::size_t j = 0; j < 6; ++j) {
    const int id = b.can.actuators[j];
    if (!valid(id)) {
      c.fail(indexed("can.actuator_node_ids", j),
             "node id " + std::to_string(id) + " is outside 1..127");
    }
    for (std::size_t k = 0; k < j; ++k) {
      if (b.can.actuators[k] == b.can.actuators[j]) {
        c.fail(
            indexed("can.actuator_node_ids", j),
            "node id " + std::to_string(id) + " is also actuator " + std::to_string(k + 1) + "'s");
      }
    }
  }
  const int mc = b.can.motion_computer;
  if (!valid(mc)) {
    c.fail("can.motion_computer_node_id", "node id " + std::to_string(mc) + " is outside 1..127");
  }
  for (std::size_t j = 0; j < 6; ++j) {
    if (b.can.actuators[j] == mc) {
      c.fail("can.motion_computer_node_id",
             "node id " + std::to_string(mc) + " is also actuator " + std::to_string(j + 1) + "'s");
    }
  }
}

}  // namespace

std::string to_string(const std::vector<BoardError>& errors) {
  std::string s;
  for (const BoardError& e : errors) {
    if (!s.empty())
      s += '\n';
    s += e.field + ": " + e.message;
  }
  return s;
}

std::vector<BoardError> validate_board(const Board& board) {
  std::vector<BoardError> errors;
  Checker c(errors);
  check_geometry(c, board);
  check_stroke_and_braking(c, board);
  check_actuator(c, board);
  check_can(c, board);
  return errors;
}

}  // namespace mcc::boards

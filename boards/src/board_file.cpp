#include "mcc/boards/board_file.hpp"

#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "mcc/boards/registry.hpp"

namespace mcc::boards {

namespace {

// Reads one TOML table into the board, recording every error with its key path and every
// key it knows (so that unknown keys, usually typos, are rejected too).
class TableReader {
 public:
  TableReader(const toml::table* table, std::string prefix, std::vector<BoardError>& errors)
      : table_(table), prefix_(std::move(prefix)), errors_(errors) {}

  std::string path(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }
  void fail(std::string field, std::string message) {
    errors_.push_back({std::move(field), std::move(message)});
  }

  const toml::node* get(std::string_view key) {
    known_.insert(std::string(key));
    if (table_ == nullptr)
      return nullptr;
    const toml::node* n = table_->get(key);
    if (n == nullptr)
      fail(path(key), "missing");
    return n;
  }
  void mark_known(std::string_view key) { known_.insert(std::string(key)); }
  bool has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

  static bool number_of(const toml::node* n, float& out) {
    if (n == nullptr || !n->is_number())
      return false;
    out = static_cast<float>(n->value<double>().value_or(0.0));  // beyond float -> inf -> validator
    return true;
  }

  void read_float(std::string_view key, float& out) {
    const toml::node* n = get(key);
    if (n != nullptr && !number_of(n, out))
      fail(path(key), "must be a number");
  }

  template <typename Int>
  void read_int(const toml::node& n, const std::string& field, Int& out) {
    const std::optional<std::int64_t> v = n.is_integer() ? n.value<std::int64_t>() : std::nullopt;
    if (!v) {
      fail(field, "must be an integer");
    } else if (*v < std::numeric_limits<Int>::min() || *v > std::numeric_limits<Int>::max()) {
      fail(field, "integer " + std::to_string(*v) + " out of range");
    } else {
      out = static_cast<Int>(*v);
    }
  }
  template <typename Int>
  void read_int(std::string_view key, Int& out) {
    const toml::node* n = get(key);
    if (n != nullptr)
      read_int(*n, path(key), out);
  }

  const toml::array* read_array(std::string_view key, std::size_t size) {
    const toml::node* n = get(key);
    if (n == nullptr)
      return nullptr;
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != size) {
      fail(path(key), "must be an array of " + std::to_string(size) + " elements");
      return nullptr;
    }
    return a;
  }

  void read_point(const toml::node& n, const std::string& field, Point3& out) {
    const toml::array* a = n.as_array();
    if (a == nullptr || a->size() != 3) {
      fail(field, "must be an array of 3 numbers [x, y, z]");
      return;
    }
    for (std::size_t i = 0; i < 3; ++i) {
      if (!number_of(&(*a)[i], out[i]))
        fail(field, "must be an array of 3 numbers [x, y, z]");
    }
  }
  void read_point(std::string_view key, Point3& out) {
    const toml::node* n = get(key);
    if (n != nullptr)
      read_point(*n, path(key), out);
  }

  void read_table3x6(std::string_view key, BearingTable& out) {
    const toml::array* a = read_array(key, 6);
    if (a == nullptr)
      return;
    for (std::size_t j = 0; j < 6; ++j) {
      read_point((*a)[j], path(key) + "[" + std::to_string(j) + "]", out[j]);
    }
  }

  // Every key of the table must be one this reader asked for.
  void reject_unknown() {
    if (table_ == nullptr)
      return;
    for (auto&& [k, v] : *table_) {
      (void)v;
      if (known_.count(std::string(k.str())) == 0)
        fail(path(k.str()), "unknown key");
    }
  }

 private:
  const toml::table* table_;
  std::string prefix_;
  std::vector<BoardError>& errors_;
  std::set<std::string> known_;
};

// The sub-table [key]; nullptr (reported) when missing or not a table. A reader over nullptr
// reads nothing and reports nothing more.
const toml::table* sub_table(TableReader& top, std::string_view key) {
  const toml::node* n = top.get(key);
  if (n == nullptr)
    return nullptr;
  const toml::table* t = n->as_table();
  if (t == nullptr)
    top.fail(std::string(key), "must be a table [" + std::string(key) + "]");
  return t;
}

NamedBoard read_board(const toml::table& root, std::vector<BoardError>& errors) {
  NamedBoard nb{};
  Board& b = nb.board;
  TableReader top(&root, "", errors);
  if (const toml::node* n = top.get("name")) {
    if (n->is_string() && !n->value<std::string>()->empty()) {
      nb.name = *n->value<std::string>();
    } else {
      top.fail("name", "must be a non-empty string");
    }
  }
  if (top.has("description")) {
    const toml::node* n = top.get("description");
    if (n->is_string()) {
      nb.description = *n->value<std::string>();
    } else {
      top.fail("description", "must be a string");
    }
  }

  TableReader geo(sub_table(top, "geometry"), "geometry", errors);
  {
    geo.read_float("neutral_leg_length_m", b.neutral_leg_length_m);
    geo.read_point("pilot_head_s_m", b.pilot_head_s_m);
    geo.read_table3x6("upper_bearings_s_m", b.upper_bearings_s_m);
    geo.read_table3x6("lower_bearings_i_m", b.lower_bearings_i_m);
    geo.reject_unknown();
  }

  TableReader stroke(sub_table(top, "stroke"), "stroke", errors);
  {
    if (stroke.has("symmetric_m")) {
      // LLIM: "When Used Replace LLIMH/LLIML with LLIM".
      if (stroke.has("extension_m") || stroke.has("retraction_m")) {
        stroke.fail("stroke.symmetric_m", "give either symmetric_m or extension_m + retraction_m");
        stroke.mark_known("extension_m");
        stroke.mark_known("retraction_m");
      }
      stroke.read_float("symmetric_m", b.extension_limit_m);
      b.retraction_limit_m = b.extension_limit_m;
    } else {
      stroke.read_float("extension_m", b.extension_limit_m);
      stroke.read_float("retraction_m", b.retraction_limit_m);
    }
    stroke.reject_unknown();
  }

  TableReader brk(sub_table(top, "braking"), "braking", errors);
  {
    brk.read_float("decel_mps2", b.brake_decel_mps2);
    brk.read_int("fade_in_cycles", b.fade_in_cycles);
    brk.reject_unknown();
  }

  TableReader loop(sub_table(top, "loop"), "loop", errors);
  {
    loop.read_float("dt_s", b.dt_s);
    loop.reject_unknown();
  }

  TableReader act(sub_table(top, "actuator"), "actuator", errors);
  {
    ActuatorModel& a = b.actuator;
    act.read_float("bandwidth_hz", a.bandwidth_hz);
    act.read_float("max_velocity_mps", a.max_velocity_mps);
    act.read_float("max_accel_mps2", a.max_accel_mps2);
    act.read_float("park_extension_m", a.park_extension_m);
    act.read_float("following_error_m", a.following_error_m);
    act.read_float("command_timeout_s", a.command_timeout_s);
    act.read_float("feedback_timeout_s", a.feedback_timeout_s);
    act.read_float("settle_timeout_s", a.settle_timeout_s);
    act.reject_unknown();
  }

  TableReader can(sub_table(top, "can"), "can", errors);
  {
    if (const toml::array* ids = can.read_array("actuator_node_ids", 6)) {
      for (std::size_t j = 0; j < 6; ++j) {
        can.read_int((*ids)[j], "can.actuator_node_ids[" + std::to_string(j) + "]",
                     b.can.actuators[j]);
      }
    }
    can.read_int("motion_computer_node_id", b.can.motion_computer);
    can.reject_unknown();
  }
  top.reject_unknown();
  return nb;
}

}  // namespace

BoardLoadResult parse_board_toml(std::string_view toml_text, std::string_view source) {
  BoardLoadResult r;
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    r.errors.push_back({"file", msg.str()});
    return r;
  }
  NamedBoard nb = read_board(root, r.errors);
  if (!r.errors.empty())
    return r;
  r.errors = validate_board(nb.board);
  if (r.errors.empty())
    r.board = std::move(nb);
  return r;
}

BoardLoadResult load_board_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    BoardLoadResult r;
    r.errors.push_back({"file", "cannot open board file '" + path + "'"});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_board_toml(text.str(), path);
}

BoardLoadResult select_board(std::string_view name, std::string_view path) {
  BoardLoadResult r;
  if (!name.empty() && !path.empty()) {
    r.errors.push_back({"board", "give either --board NAME or --board-file PATH, not both"});
    return r;
  }
  if (!path.empty())
    return load_board_file(std::string(path));
  const std::string_view wanted = name.empty() ? default_board_name() : name;
  for (const BuiltinBoard& b : builtin_boards()) {
    if (b.name != wanted)
      continue;
    r.errors = validate_board(*b.board);
    if (r.errors.empty()) {
      r.board = NamedBoard{std::string(b.name), std::string(b.description), *b.board};
    }
    return r;
  }
  std::string known;
  for (const BuiltinBoard& b : builtin_boards())
    known += (known.empty() ? "" : ", ") + std::string(b.name);
  r.errors.push_back(
      {"board", "no built-in board named '" + std::string(wanted) + "' (built-in: " + known + ")"});
  return r;
}

}  // namespace mcc::boards

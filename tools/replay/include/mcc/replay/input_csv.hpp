#pragma once
// The replay input format (docs/replay.md): one header line, exactly
//   t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust
// then one row per step. mode 1/2/3 (RESET/HOLD/OPERATE); ax..az = ACA (m/s^2, body axes at
// the motion-base centroid, no gravity); p,q,r = WAA (rad/s); phi,theta,psi = BETAA (rad);
// on_ground = SQWASHI (0/1); ground_speed = VGSPD (m/s); w_gust = WGUST (m/s).

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mcc/maneuvers/maneuvers.hpp"

namespace mcc::replay {

inline constexpr std::array<std::string_view, 14> kInputColumns{
    "t",   "mode",  "ax",  "ay",        "az",           "p",     "q", "r",
    "phi", "theta", "psi", "on_ground", "ground_speed", "w_gust"};

// Relative tolerance on the time step: consecutive t must differ by dt within 1 %, plus the
// float resolution of t (times are carried as float, like every value of the algorithm).
inline constexpr double kTimeStepTolerance = 0.01;

// The first problem found in an input. line and column are 1-based; 0 = not applicable.
struct InputError {
  std::size_t line = 0;
  std::size_t column = 0;
  std::string message;
};

// "line 5, column 3 (ax): not a number: \"abc\"".
std::string describe(const InputError& e);

// Parses and validates the whole text; on success `out` holds one sample per data row. On the
// first problem returns false with `err` set and `out` cleared. Checks: non-empty input, exact
// header, 14 fields per row, numbers (C syntax of std::from_chars: no '+', no spaces), finite
// and within float range, mode in {1, 2, 3} and on_ground in {0, 1} written as integers, t
// strictly increasing with a spacing of dt_s within kTimeStepTolerance. A '\r' before a '\n'
// is part of the line ending; a last line without '\n' is accepted; an empty line is not.
bool parse_input_csv(std::string_view text, float dt_s, std::vector<maneuvers::Sample>& out,
                     InputError& err);

// Appends the header and one row per sample (the format parse_input_csv reads; floats as
// %.9g, which reads back bit-identically).
void append_input_csv(std::span<const maneuvers::Sample> samples, std::string& out);

// Appends a float as %.9g (full float precision).
void append_float(std::string& out, float v);

}  // namespace mcc::replay

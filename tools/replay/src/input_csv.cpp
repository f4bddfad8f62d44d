#include "mcc/replay/input_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <system_error>

namespace mcc::replay {

namespace {

using maneuvers::Sample;
using mcc::algo::Mode;

constexpr std::size_t kFieldCount = kInputColumns.size();
constexpr std::size_t kOnGroundColumn = 11;  // 0-based index of on_ground

std::string quoted(std::string_view s) {
  std::string q = "\"";
  q.append(s);
  q += '"';
  return q;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

class Parser {
 public:
  Parser(float dt_s, std::vector<Sample>& out, InputError& err) : dt_(dt_s), out_(out), err_(err) {}

  bool run(std::string_view text) {
    if (text.empty())
      return fail(0, 0, "empty input: expected the header line");
    std::size_t line_no = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
      std::string_view line = text.substr(pos, end - pos);
      if (!line.empty() && line.back() == '\r')
        line.remove_suffix(1);
      ++line_no;
      if (line_no == 1 ? !header(line) : !row(line, line_no))
        return false;
      pos = nl == std::string_view::npos ? text.size() : nl + 1;
    }
    if (out_.empty())
      return fail(line_no + 1, 0, "no data rows after the header");
    return true;
  }

 private:
  bool fail(std::size_t line, std::size_t column, std::string message) {
    err_ = {line, column, std::move(message)};
    out_.clear();
    return false;
  }

  // Splits on ',' into fields_; returns the number of fields (more than kFieldCount is
  // reported as kFieldCount + 1 and counted exactly).
  std::size_t split(std::string_view line) {
    std::size_t n = 0, start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::string_view f = line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      if (n < kFieldCount)
        fields_[n] = f;
      ++n;
      if (comma == std::string_view::npos)
        return n;
      start = comma + 1;
    }
  }

  bool header(std::string_view line) {
    if (line.empty())
      return fail(1, 0, "empty header line: expected " + expected_header());
    const std::size_t n = split(line);
    for (std::size_t c = 0; c < std::min(n, kFieldCount); ++c) {
      if (fields_[c] != kInputColumns[c]) {
        return fail(1, c + 1,
                    "wrong header: found " + quoted(fields_[c]) + ", expected " +
                        quoted(kInputColumns[c]) + " (the header must be exactly " +
                        expected_header() + ")");
      }
    }
    if (n < kFieldCount) {
      return fail(1, n + 1,
                  "wrong header: " + std::to_string(n) + " columns, expected " +
                      std::to_string(kFieldCount) + ", " + quoted(kInputColumns[n]) +
                      " is missing (" + expected_header() + ")");
    }
    if (n > kFieldCount) {
      return fail(1, kFieldCount + 1,
                  "wrong header: " + std::to_string(n) + " columns, expected " +
                      std::to_string(kFieldCount) + ", extra column after \"w_gust\" (" +
                      expected_header() + ")");
    }
    return true;
  }

  static std::string expected_header() {
    std::string h;
    for (std::size_t c = 0; c < kFieldCount; ++c) {
      if (c != 0)
        h += ',';
      h.append(kInputColumns[c]);
    }
    return h;
  }

  bool number(std::size_t line, std::size_t c, double& v) {
    const std::string_view f = fields_[c];
    if (f.empty())
      return fail(line, c + 1, "empty field");
    const char* first = f.data();
    const char* last = f.data() + f.size();
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
      return fail(line, c + 1, "number out of range: " + quoted(f));
    }
    if (ec != std::errc{} || ptr != last)
      return fail(line, c + 1, "not a number: " + quoted(f));
    if (!std::isfinite(v))
      return fail(line, c + 1, "not finite: " + quoted(f));
    if (std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
      return fail(line, c + 1, "outside the float range: " + quoted(f));
    }
    return true;
  }

  bool integer(std::size_t c, int& v) const {
    const std::string_view f = fields_[c];
    const char* last = f.data() + f.size();
    const auto [ptr, ec] = std::from_chars(f.data(), last, v);
    return !f.empty() && ec == std::errc{} && ptr == last;
  }

  bool row(std::string_view line, std::size_t line_no) {
    if (line.empty()) {
      return fail(
          line_no, 0,
          "empty line (expected " + std::to_string(kFieldCount) + " comma-separated fields)");
    }
    const std::size_t n = split(line);
    if (n < kFieldCount) {
      return fail(line_no, n + 1,
                  "malformed row: " + std::to_string(n) + " fields, expected " +
                      std::to_string(kFieldCount) + " (column " + std::to_string(n + 1) + " " +
                      quoted(kInputColumns[n]) + " is missing)");
    }
    if (n > kFieldCount) {
      return fail(line_no, kFieldCount + 1,
                  "malformed row: " + std::to_string(n) + " fields, expected " +
                      std::to_string(kFieldCount) + " (extra field after column " +
                      std::to_string(kFieldCount) + " \"w_gust\")");
    }
    Sample s;
    double t = 0.0;
    if (!number(line_no, 0, t))
      return false;
    int mode = 0;
    if (!integer(1, mode) || mode < 1 || mode > 3) {
      return fail(line_no, 2,
                  "mode must be 1 (RESET), 2 (HOLD) or 3 (OPERATE), found " + quoted(fields_[1]));
    }
    s.mode = static_cast<Mode>(mode);
    double v[kFieldCount] = {};
    int on_ground = 0;
    for (std::size_t c = 2; c < kFieldCount; ++c) {
      if (c == kOnGroundColumn) {
        if (!integer(c, on_ground) || (on_ground != 0 && on_ground != 1)) {
          return fail(line_no, c + 1, "on_ground must be 0 or 1, found " + quoted(fields_[c]));
        }
      } else if (!number(line_no, c, v[c])) {
        return false;
      }
    }
    if (!time_ok(t, line_no))
      return false;
    s.t_s = static_cast<float>(t);
    const auto f = [&](std::size_t c) { return static_cast<float>(v[c]); };
    s.input.accel_mps2 = {f(2), f(3), f(4)};
    s.input.omega_radps = {f(5), f(6), f(7)};
    s.input.euler_rad = {f(8), f(9), f(10)};
    s.input.on_ground = on_ground == 1;
    s.input.ground_speed_mps = f(12);
    s.input.w_gust_mps = f(13);
    out_.push_back(s);
    prev_t_ = t;
    return true;
  }

  static double float_ulp(double t) {
    const float a = std::fabs(static_cast<float>(t));
    return static_cast<double>(std::nextafter(a, std::numeric_limits<float>::infinity()) - a);
  }

  bool time_ok(double t, std::size_t line_no) {
    if (out_.empty())
      return true;
    if (!(t > prev_t_)) {
      return fail(line_no, 1,
                  "t = " + number_text(t) +
                      " is not greater than the previous t = " + number_text(prev_t_));
    }
    const double dt = static_cast<double>(dt_);
    const double step = t - prev_t_;
    const double allowed =
        kTimeStepTolerance * dt + float_ulp(std::max(std::fabs(t), std::fabs(prev_t_)));
    if (std::fabs(step - dt) > allowed) {
      return fail(line_no, 1,
                  "time step " + number_text(step) + " s (from t = " + number_text(prev_t_) +
                      ") differs from --dt " + number_text(dt) + " s by more than 1 %");
    }
    if (!(static_cast<float>(t) > out_.back().t_s)) {
      return fail(
          line_no, 1,
          "t = " + number_text(t) + " is not distinct from the previous t in float precision");
    }
    return true;
  }

  float dt_;
  std::vector<Sample>& out_;
  InputError& err_;
  std::array<std::string_view, kFieldCount> fields_{};
  double prev_t_ = 0.0;
};

}  // namespace

std::string describe(const InputError& e) {
  std::string s;
  if (e.line != 0)
    s = "line " + std::to_string(e.line);
  if (e.column != 0) {
    s += ", column " + std::to_string(e.column);
    if (e.column <= kInputColumns.size())
      s += " (" + std::string(kInputColumns[e.column - 1]) + ")";
  }
  if (!s.empty())
    s += ": ";
  return s + e.message;
}

bool parse_input_csv(std::string_view text, float dt_s, std::vector<Sample>& out, InputError& err) {
  out.clear();
  Parser p(dt_s, out, err);
  return p.run(text);
}

void append_float(std::string& out, float v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  out.append(buf, static_cast<std::size_t>(n));
}

void append_input_csv(std::span<const Sample> samples, std::string& out) {
  for (std::size_t c = 0; c < kInputColumns.size(); ++c) {
    if (c != 0)
      out += ',';
    out.append(kInputColumns[c]);
  }
  out += '\n';
  for (const Sample& s : samples) {
    const auto& in = s.input;
    append_float(out, s.t_s);
    out += ',';
    out += static_cast<char>('0' + static_cast<int>(s.mode));
    for (const auto* v : {&in.accel_mps2, &in.omega_radps, &in.euler_rad}) {
      for (int i = 0; i < 3; ++i) {
        out += ',';
        append_float(out, (*v)(i));
      }
    }
    out += in.on_ground ? ",1," : ",0,";
    append_float(out, in.ground_speed_mps);
    out += ',';
    append_float(out, in.w_gust_mps);
    out += '\n';
  }
}

}  // namespace mcc::replay

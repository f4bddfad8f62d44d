// mcc-replay: runs a cueing algorithm over an aircraft-state CSV (stdin -> stdout), or writes a
// built-in maneuver's input CSV. docs/replay.md describes usage, formats and errors.

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mcc/algo/cueing.hpp"
#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"
#include "mcc/maneuvers/maneuvers.hpp"
#include "mcc/replay/input_csv.hpp"
#include "mcc/replay/replay_run.hpp"
#include "mcc/replay/run_report.hpp"

namespace {

using mcc::maneuvers::Sample;

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;  // input rejected, output not written, or algorithm failure
constexpr int kExitUsage = 2;     // command-line error

void error(const std::string& msg) {
  std::fprintf(stderr, "mcc-replay: error: %s\n", msg.c_str());
}

bool read_all(std::FILE* f, std::string& out) {
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f);
    out.append(buf, n);
    if (n < sizeof buf)
      return std::ferror(f) == 0;
  }
}

bool write_all(const std::string& s) {
  const std::size_t n = std::fwrite(s.data(), 1, s.size(), stdout);
  return n == s.size() && std::fflush(stdout) == 0;
}

struct Options {
  std::string algo;
  std::string presentations;
  std::string maneuver;
  float dt_s = mcc::algo::seed::kTimeStepS;
  bool list = false;
  bool summary = false;
};

// "all" or an integer >= 1.
bool parse_presentations(const std::string& text, int& n) {
  if (text == "all") {
    n = mcc::algo::NonlinearConfig::kAllPresentations;
    return true;
  }
  std::size_t used = 0;
  try {
    const long v = std::stol(text, &used);
    if (used != text.size() || v < 1 || v > 1000000)
      return false;
    n = static_cast<int>(v);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

int list_maneuvers() {
  for (const std::string_view name : mcc::maneuvers::maneuver_names()) {
    const std::string_view story = mcc::maneuvers::maneuver_story(name);
    std::printf("%-20.*s %.*s\n", static_cast<int>(name.size()), name.data(),
                static_cast<int>(story.size()), story.data());
  }
  return std::fflush(stdout) == 0 ? kExitOk : kExitBadInput;
}

int write_maneuver(const Options& o) {
  std::vector<Sample> samples;
  if (!mcc::maneuvers::generate_maneuver(o.maneuver, o.dt_s, samples)) {
    error("cannot generate maneuver '" + o.maneuver + "'");
    return kExitBadInput;
  }
  std::string out;
  mcc::replay::append_input_csv(samples, out);
  if (!write_all(out)) {
    error("writing stdout failed");
    return kExitBadInput;
  }
  return kExitOk;
}

int replay(const Options& o) {
  std::string text;
  if (!read_all(stdin, text)) {
    error("reading stdin failed");
    return kExitBadInput;
  }
  std::vector<Sample> samples;
  mcc::replay::InputError err;
  if (!mcc::replay::parse_input_csv(text, o.dt_s, samples, err)) {
    error(mcc::replay::describe(err));
    return kExitBadInput;
  }

  std::unique_ptr<mcc::algo::MotionCueing> cueing;
  std::string algo_name = o.algo;
  if (o.algo == "optimal") {
    mcc::algo::CueingConfig cfg;
    cfg.dt_s = o.dt_s;
    cueing = std::make_unique<mcc::algo::OptimalCueing>(cfg);
  } else {
    mcc::algo::NonlinearConfig cfg;
    cfg.dt_s = o.dt_s;
    if (!o.presentations.empty())
      (void)parse_presentations(o.presentations, cfg.presentations);
    cueing = std::make_unique<mcc::algo::NonlinearCueing>(cfg);
    algo_name += cfg.presentations == mcc::algo::NonlinearConfig::kAllPresentations
                     ? std::string(" (all presentations)")
                     : " (" + std::to_string(cfg.presentations) + " presentations)";
  }

  mcc::replay::CommandColumns command_columns;
  mcc::replay::ReplayRunner runner(*cueing, {&command_columns});
  runner.prepare(samples.size());
  const auto start = std::chrono::steady_clock::now();
  runner.run(samples);
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  const mcc::replay::StepTable& table = runner.table();

  const mcc::replay::CellIndex bad = mcc::replay::find_non_finite(table);
  if (bad.row < table.rows()) {
    error("the algorithm produced a non-finite " + table.column_names()[bad.column] +
          " at the step of input line " + std::to_string(bad.row + 2) + "; no output written");
    return kExitBadInput;
  }
  const auto warnings = mcc::replay::mode_transition_warnings(table, 2);
  for (const auto& w : warnings)
    std::fprintf(stderr, "mcc-replay: warning: %s\n", w.c_str());

  std::string out;
  out.reserve(table.rows() * table.columns() * 14);
  table.append_csv(out);
  if (!write_all(out)) {
    error("writing stdout failed");
    return kExitBadInput;
  }
  if (o.summary) {
    const mcc::replay::SummaryInfo info{algo_name, o.dt_s, elapsed.count(), warnings.size()};
    std::fputs(mcc::replay::format_summary(table, info).c_str(), stderr);
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "mcc-replay: run a motion cueing algorithm over an aircraft-state CSV (stdin) and write the "
      "desired platform states as CSV (stdout), or write a built-in maneuver's input CSV."};
  Options o;
  std::vector<std::string> names;
  for (const std::string_view n : mcc::maneuvers::maneuver_names())
    names.emplace_back(n);

  auto* algo = app.add_option("--algo", o.algo, "cueing algorithm to replay stdin through")
                   ->check(CLI::IsMember({"optimal", "nonlinear"}));
  app.add_option("--presentations", o.presentations,
                 "nonlinear only: excitatory-vector presentations per step, N >= 1 or 'all' "
                 "(default 3, as in the seed)")
      ->needs(algo);
  app.add_option("--dt", o.dt_s, "time step in seconds (default 0.016, the seed's DT)")
      ->check(CLI::Range(mcc::maneuvers::kMinStepS, mcc::maneuvers::kMaxStepS));
  auto* man = app.add_option("--maneuver", o.maneuver, "write this built-in maneuver's input CSV")
                  ->check(CLI::IsMember(names))
                  ->excludes(algo);
  app.add_flag("--list-maneuvers", o.list, "list the built-in maneuvers")
      ->excludes(algo)
      ->excludes(man);
  app.add_flag("--summary", o.summary, "print a short run summary on stderr")->needs(algo);
  try {
    app.parse(argc, argv);
    if (o.algo.empty() && o.maneuver.empty() && !o.list) {
      throw CLI::RequiredError("one of --algo, --maneuver, --list-maneuvers");
    }
    int n = 0;
    if (!o.presentations.empty() && !parse_presentations(o.presentations, n)) {
      throw CLI::ValidationError(
          "--presentations", "must be an integer >= 1 or 'all', found '" + o.presentations + "'");
    }
    if (!o.presentations.empty() && o.algo != "nonlinear") {
      throw CLI::ValidationError("--presentations", "applies to --algo nonlinear only");
    }
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (o.list)
    return list_maneuvers();
  if (!o.maneuver.empty())
    return write_maneuver(o);
  return replay(o);
}

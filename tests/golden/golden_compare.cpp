// golden-compare: compares a replay output (the C++ port) against the golden reference (the
// seed's FORTRAN listing run by seed-replay), column by column.
//
//   golden-compare REFERENCE.csv CANDIDATE.csv [--floor DOUBLE.csv [--floor-factor K]]
//                  [--tol GROUP=ABS,REL[,K] ...] [--quiet]
//
// Both files are CSV with a header line. Columns are matched by name; a column present in only
// one file is listed as skipped (the C++ replay gains the leg / pose / brake columns later).
// Rows are matched by position and must agree in number and in t.
//
// A column passes when
//     max_k |cand_k - ref_k| <= ABS + REL * max_k |ref_k| + K * max_k |ref_k - dbl_k|
// The peak of the reference column over the run scales the relative part, so a column that
// stays near zero is judged by ABS. The last term is the rounding floor of the reference
// itself: DOUBLE.csv is the same listing run in double precision (seed-replay-dp), so
// max|ref - dbl| is how far the single-precision listing strays from exact arithmetic on this
// very input; a float port with a different operation order strays about as far (in its own
// direction), so K times that floor is allowed on top (per group; --floor-factor sets one K
// for all). Where the computation is
// well conditioned the floor is ~1e-7 and the tolerance stays tight; where the listing's own
// float arithmetic is ill conditioned (the heave Riccati update of the nonlinear algorithm,
// whose MUZ-scaled increments fall below the float resolution of PZ) the floor says so.
// Each column belongs to a group with one ABS/REL (see docs/golden.md for the figures):
//   pos x,y,z | att phi,theta,psi | vel xd,yd,zd | rate phid,thetad,psid | acc xdd,ydd,zdd
//   legs l1..l6 | limited r1..r6 | pose sx..spsi | brake (must match exactly)
// mode must match exactly and t to float precision (1e-6 relative: the C++ replay echoes t
// as a float).
//
// Output: one line per group with the largest difference, where it happened and the tolerance;
// exit 0 if every compared column passes, 1 if any fails, 2 on a usage or file error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

struct Tolerance {
  double abs_tol;
  double rel_tol;
  double floor_factor;  // K
};

struct Group {
  const char* name;
  std::vector<std::string> columns;
  Tolerance tol;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ','))
    out.push_back(cell);
  if (!line.empty() && line.back() == ',')
    out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos)
    return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool read_table(const char* path, Table& table) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "golden-compare: cannot open %s\n", path);
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    std::fprintf(stderr, "golden-compare: %s: empty file\n", path);
    return false;
  }
  for (const auto& n : split(line))
    table.names.push_back(trim(n));
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty())
      continue;
    const auto cells = split(line);
    if (cells.size() != table.names.size()) {
      std::fprintf(stderr, "golden-compare: %s:%ld: %zu columns, header has %zu\n", path, line_no,
                   cells.size(), table.names.size());
      return false;
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell = trim(cells[c]);
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
        std::fprintf(stderr, "golden-compare: %s:%ld: column %s: bad value '%s'\n", path, line_no,
                     table.names[c].c_str(), cell.c_str());
        return false;
      }
      row.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  return true;
}

int column_index(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i] == name)
      return static_cast<int>(i);
  }
  return -1;
}

// Default tolerances (docs/golden.md "Tolerances"). ABS/REL are a few float roundings of the
// column's magnitude (the C++ optimal algorithm matches the listing to ~1e-9); ABS of the legs is
// 4 float spacings of the 3.26 m leg length the extension is taken from; the pose allows for
// INVPLF's Newton-Raphson stopping one iteration earlier or later (step < 0.01 m / 0.1 deg).
// K = 3 times the reference's own rounding floor, 10 for the accelerations: they feed the
// P-dependent gains of the nonlinear algorithm straight through (ASI = -K x - K3 A2N), so the
// float noise of the Riccati solution shows undamped at every input discontinuity, where the
// integrated velocity and position average it out.
std::vector<Group> default_groups() {
  return {
      {"pos", {"x", "y", "z"}, {1e-7, 2e-6, 3.0}},
      {"att", {"phi", "theta", "psi"}, {1e-7, 2e-6, 3.0}},
      {"vel", {"xd", "yd", "zd"}, {1e-7, 2e-6, 3.0}},
      {"rate", {"phid", "thetad", "psid"}, {1e-7, 2e-6, 3.0}},
      {"acc", {"xdd", "ydd", "zdd"}, {1e-6, 2e-6, 10.0}},
      {"legs", {"l1", "l2", "l3", "l4", "l5", "l6"}, {1e-6, 2e-6, 3.0}},
      {"limited", {"r1", "r2", "r3", "r4", "r5", "r6"}, {1e-6, 2e-6, 3.0}},
      {"pose", {"sx", "sy", "sz", "sphi", "stheta", "spsi"}, {2e-5, 2e-6, 3.0}},
      {"brake", {"brake"}, {0.0, 0.0, 0.0}},
  };
}

// GROUP=ABS,REL[,K]
bool parse_tol(const char* spec, std::vector<Group>& groups) {
  const char* eq = std::strchr(spec, '=');
  const char* comma = eq != nullptr ? std::strchr(eq, ',') : nullptr;
  if (eq == nullptr || comma == nullptr)
    return false;
  const std::string name(spec, static_cast<std::size_t>(eq - spec));
  char* end = nullptr;
  const double a = std::strtod(eq + 1, &end);
  if (end != comma)
    return false;
  const double r = std::strtod(comma + 1, &end);
  double k = -1.0;
  if (*end == ',')
    k = std::strtod(end + 1, &end);
  if (*end != '\0' || !(a >= 0.0) || !(r >= 0.0))
    return false;
  for (auto& g : groups) {
    if (name == g.name) {
      g.tol = {a, r, k >= 0.0 ? k : g.tol.floor_factor};
      return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<Group> groups = default_groups();
  std::vector<const char*> files;
  const char* floor_file = nullptr;
  double floor_factor = -1.0;  // --floor-factor: one K for every group
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--tol") == 0 && i + 1 < argc) {
      if (!parse_tol(argv[++i], groups)) {
        std::fprintf(stderr, "golden-compare: bad --tol '%s' (GROUP=ABS,REL[,K])\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--floor") == 0 && i + 1 < argc) {
      floor_file = argv[++i];
    } else if (std::strcmp(argv[i], "--floor-factor") == 0 && i + 1 < argc) {
      char* end = nullptr;
      floor_factor = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(floor_factor >= 0.0)) {
        std::fprintf(stderr, "golden-compare: bad --floor-factor '%s'\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--quiet") == 0) {
      quiet = true;
    } else {
      files.push_back(argv[i]);
    }
  }
  if (files.size() != 2) {
    std::fputs(
        "usage: golden-compare REFERENCE.csv CANDIDATE.csv [--floor DOUBLE.csv] "
        "[--floor-factor K] [--tol GROUP=ABS,REL[,K]]... [--quiet]\n",
        stderr);
    return 2;
  }
  Table ref;
  Table cand;
  Table dbl;
  if (!read_table(files[0], ref) || !read_table(files[1], cand))
    return 2;
  if (floor_file != nullptr) {
    if (!read_table(floor_file, dbl))
      return 2;
    if (dbl.rows.size() != ref.rows.size()) {
      std::fprintf(stderr, "golden-compare: %zu reference rows, %zu floor rows\n", ref.rows.size(),
                   dbl.rows.size());
      return 2;
    }
  }
  if (ref.rows.size() != cand.rows.size()) {
    std::fprintf(stderr, "golden-compare: %zu reference rows, %zu candidate rows\n",
                 ref.rows.size(), cand.rows.size());
    return 1;
  }

  bool ok = true;
  // t and mode: the same steps in the same modes.
  for (const char* key : {"t", "mode"}) {
    const int ir = column_index(ref, key);
    const int ic = column_index(cand, key);
    if (ir < 0 || ic < 0) {
      std::fprintf(stderr, "golden-compare: column %s missing\n", key);
      return 2;
    }
    for (std::size_t k = 0; k < ref.rows.size(); ++k) {
      const double a = ref.rows[k][static_cast<std::size_t>(ir)];
      const double b = cand.rows[k][static_cast<std::size_t>(ic)];
      // t: the C++ replay echoes t as a float (%.9g), the reference as read (double).
      if (std::fabs(a - b) > 1e-6 * std::fmax(1.0, std::fabs(a))) {
        std::fprintf(stderr, "golden-compare: row %zu: %s differs (%.9g vs %.9g)\n", k + 1, key, a,
                     b);
        return 1;
      }
    }
  }

  std::map<std::string, bool> known{{"t", true}, {"mode", true}};
  std::vector<std::string> skipped;
  std::printf("%-8s %-7s %12s %10s %12s %12s %12s  %s\n", "group", "column", "max|diff|", "at t",
              "peak|ref|", "floor", "tolerance", "result");
  for (const auto& g : groups) {
    double worst_ratio = -1.0;
    std::string worst_col;
    double worst_diff = 0.0;
    double worst_t = 0.0;
    double worst_peak = 0.0;
    double worst_tol = 0.0;
    bool group_ok = true;
    int compared = 0;
    for (const auto& col : g.columns) {
      known[col] = true;
      const int ir = column_index(ref, col);
      const int ic = column_index(cand, col);
      if (ir < 0 || ic < 0) {
        skipped.push_back(col + (ir < 0 ? " (not in reference)" : " (not in candidate)"));
        continue;
      }
      ++compared;
      double peak = 0.0;
      double max_diff = 0.0;
      double at_t = 0.0;
      for (std::size_t k = 0; k < ref.rows.size(); ++k) {
        const double a = ref.rows[k][static_cast<std::size_t>(ir)];
        const double b = cand.rows[k][static_cast<std::size_t>(ic)];
        peak = std::fmax(peak, std::fabs(a));
        if (std::fabs(a - b) > max_diff) {
          max_diff = std::fabs(a - b);
          at_t = ref.rows[k][0];
        }
      }
      double floor_diff = 0.0;
      const int id = floor_file != nullptr ? column_index(dbl, col) : -1;
      if (id >= 0) {
        for (std::size_t k = 0; k < ref.rows.size(); ++k) {
          floor_diff = std::fmax(floor_diff, std::fabs(ref.rows[k][static_cast<std::size_t>(ir)] -
                                                       dbl.rows[k][static_cast<std::size_t>(id)]));
        }
      }
      const double k_floor = floor_factor >= 0.0 ? floor_factor : g.tol.floor_factor;
      const double tol = g.tol.abs_tol + g.tol.rel_tol * peak + k_floor * floor_diff;
      const bool col_ok = max_diff <= tol;
      group_ok = group_ok && col_ok;
      const double ratio = tol > 0.0 ? max_diff / tol : (max_diff > 0.0 ? 1e300 : 0.0);
      if (!quiet || !col_ok) {
        std::printf("%-8s %-7s %12.3e %10.3f %12.4e %12.3e %12.3e  %s\n", g.name, col.c_str(),
                    max_diff, at_t, peak, floor_diff, tol, col_ok ? "ok" : "FAIL");
      }
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_col = col;
        worst_diff = max_diff;
        worst_t = at_t;
        worst_peak = peak;
        worst_tol = tol;
      }
    }
    if (compared > 0) {
      std::printf(
          "GROUP %-6s worst %-7s max|diff| %.3e at t=%.3f (peak %.4e, tol %.3e, %.0f%% "
          "of tol) %s\n",
          g.name, worst_col.c_str(), worst_diff, worst_t, worst_peak, worst_tol,
          worst_tol > 0.0 ? 100.0 * worst_diff / worst_tol : 0.0, group_ok ? "ok" : "FAIL");
    }
    ok = ok && group_ok;
  }
  for (const auto& n : ref.names) {
    if (known.find(n) == known.end())
      skipped.push_back(n + " (no tolerance group)");
  }
  for (const auto& n : cand.names) {
    if (known.find(n) == known.end() && column_index(ref, n) < 0) {
      skipped.push_back(n + " (only in candidate)");
    }
  }
  if (!skipped.empty()) {
    std::printf("skipped columns:");
    for (const auto& s : skipped)
      std::printf(" %s;", s.c_str());
    std::printf("\n");
  }
  std::printf("%s: %zu rows compared\n", ok ? "PASS" : "FAIL", ref.rows.size());
  return ok ? 0 : 1;
}

// golden-maneuvers: small replay inputs for the golden comparison, used until (and beside)
// `mcc-replay --maneuver NAME`. Each is RESET (1 s) -> HOLD (3 s) -> OPERATE at DT = 0.016 s
// (the listing's step), in the replay input format of issue 2:
//   t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust
// ax..az are ACA without gravity (m/s^2), p,q,r = WAA (rad/s), phi..psi = BETAA (rad).
//
//   pitch-doublet  q = +0.1 rad/s for 1 s then -0.1 rad/s for 1 s, 1 s into OPERATE
//                  (theta integrated from q), then 13 s of rest.
//   surge-step     ax = 1.5 m/s^2 held from 1 s into OPERATE to the end (16 s): the sustained
//                  cue the optimal algorithm holds by tilt while the position washes out.
//   takeoff-roll   on the runway (on_ground = 1, runway roughness active through VGSPD),
//                  2 m/s^2 ground roll from 1 s into OPERATE with a deterministic
//                  sum-of-sines vertical gust, rotation at 0.05 rad/s for 2 s, lift-off
//                  (on_ground -> 0, a 1 s climb pull-up of -1 m/s^2), then 4 s of climb.
//   lateral-mix    the channels the built-in maneuvers leave at rest: sway ay = +1 m/s^2 for
//                  3 s then -1 m/s^2 for 3 s, a roll-rate doublet p = +-0.15 rad/s (1 s each,
//                  phi integrated), a 4 s yaw rate r = 0.1 rad/s (psi integrated), and a
//                  small heave bump az = -0.8 m/s^2 for 0.5 s; 30 s in all.
//
// Deterministic (no random numbers), printed with %.9g so every value is exact in float.
//
//   golden-maneuvers --append-reset SECONDS < in.csv > out.csv
//                  copies a replay input and appends SECONDS of RESET (mode 1) with the
//                  aircraft at rest, t continuing at DT = 0.016 s: an OPERATE that ends braked
//                  followed by RESET exercises RESETC2's braked branch (X = SSI(1) ... and the
//                  limiter cleared), which no built-in maneuver reaches on its own.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

constexpr double kDt = 0.016;      // s, DT of the listing
constexpr double kResetEnd = 1.0;  // s
constexpr double kHoldEnd = 4.0;   // s
constexpr double kCueStart = 5.0;  // s, 1 s into OPERATE

struct Row {
  double ax = 0, ay = 0, az = 0, p = 0, q = 0, r = 0, phi = 0, theta = 0, psi = 0;
  double on_ground = 0, ground_speed = 0, w_gust = 0;
};

int mode_at(double t) {
  return t < kResetEnd ? 1 : (t < kHoldEnd ? 2 : 3);
}

void print_header() {
  std::puts("t,mode,ax,ay,az,p,q,r,phi,theta,psi,on_ground,ground_speed,w_gust");
}

void print_row(long k, const Row& w) {
  const double t = static_cast<double>(k) * kDt;
  std::printf("%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t,
              mode_at(t), w.ax, w.ay, w.az, w.p, w.q, w.r, w.phi, w.theta, w.psi, w.on_ground,
              w.ground_speed, w.w_gust);
}

long steps_for(double seconds) {
  return std::lround(seconds / kDt);
}

void pitch_doublet() {
  constexpr double kRate = 0.1;  // rad/s
  Row w;
  for (long k = 0; k < steps_for(20.0); ++k) {
    const double t = static_cast<double>(k) * kDt;
    w.q = (t >= kCueStart && t < kCueStart + 1.0)         ? kRate
          : (t >= kCueStart + 1.0 && t < kCueStart + 2.0) ? -kRate
                                                          : 0.0;
    print_row(k, w);
    w.theta += w.q * kDt;
  }
}

void surge_step() {
  Row w;
  for (long k = 0; k < steps_for(20.0); ++k) {
    const double t = static_cast<double>(k) * kDt;
    w.ax = t >= kCueStart ? 1.5 : 0.0;
    print_row(k, w);
  }
}

void takeoff_roll() {
  constexpr double kRoll = 2.0;      // m/s^2 ground-roll acceleration
  constexpr double kRotate = 17.0;   // s, start of rotation
  constexpr double kLiftoff = 19.0;  // s
  constexpr double kRotRate = 0.05;  // rad/s
  Row w;
  w.on_ground = 1.0;
  for (long k = 0; k < steps_for(24.0); ++k) {
    const double t = static_cast<double>(k) * kDt;
    const bool operate = mode_at(t) == 3;
    w.ax = (t >= kCueStart && t < kLiftoff) ? kRoll : (t >= kLiftoff ? 0.5 : 0.0);
    w.q = (t >= kRotate && t < kLiftoff) ? kRotRate : 0.0;
    w.on_ground = t < kLiftoff ? 1.0 : 0.0;
    w.az = (t >= kLiftoff && t < kLiftoff + 1.0) ? -1.0 : 0.0;
    w.w_gust = operate ? 1.5 * std::sin(1.3 * t) + 0.8 * std::sin(3.7 * t + 1.0) +
                             0.4 * std::sin(7.9 * t + 2.0)
                       : 0.0;
    print_row(k, w);
    if (t >= kCueStart)
      w.ground_speed += w.ax * kDt;
    w.theta += w.q * kDt;
  }
}

void lateral_mix() {
  Row w;
  for (long k = 0; k < steps_for(30.0); ++k) {
    const double t = static_cast<double>(k) * kDt;
    w.ay = (t >= kCueStart && t < kCueStart + 3.0)         ? 1.0
           : (t >= kCueStart + 3.0 && t < kCueStart + 6.0) ? -1.0
                                                           : 0.0;
    w.p = (t >= 12.0 && t < 13.0) ? 0.15 : ((t >= 13.0 && t < 14.0) ? -0.15 : 0.0);
    w.r = (t >= 15.0 && t < 19.0) ? 0.1 : 0.0;
    w.az = (t >= 21.0 && t < 21.5) ? -0.8 : 0.0;
    print_row(k, w);
    w.phi += w.p * kDt;
    w.psi += w.r * kDt;
  }
}

// Copies stdin and appends `seconds` of RESET rows at rest; 0 on success.
int append_reset(double seconds) {
  char line[4096];
  long rows = -1;  // data rows (the header is not one)
  while (std::fgets(line, sizeof line, stdin) != nullptr) {
    const std::size_t n = std::strlen(line);
    if (n == 0 || line[0] == '\n' || line[0] == '\r')
      continue;
    std::fputs(line, stdout);
    if (line[n - 1] != '\n')
      std::fputc('\n', stdout);
    ++rows;
  }
  if (rows < 1) {
    std::fputs("golden-maneuvers: --append-reset: no data rows on stdin\n", stderr);
    return 2;
  }
  const Row rest;
  for (long i = 0; i < steps_for(seconds); ++i) {
    const double t = static_cast<double>(rows + i) * kDt;
    std::printf("%.9g,1,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t, rest.ax,
                rest.ay, rest.az, rest.p, rest.q, rest.r, rest.phi, rest.theta, rest.psi,
                rest.on_ground, rest.ground_speed, rest.w_gust);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--append-reset") == 0) {
    char* end = nullptr;
    const double seconds = std::strtod(argv[2], &end);
    if (end == argv[2] || *end != '\0' || !(seconds > 0.0)) {
      std::fputs("golden-maneuvers: --append-reset needs a positive number of seconds\n", stderr);
      return 2;
    }
    return append_reset(seconds);
  }
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    std::puts("pitch-doublet\nsurge-step\ntakeoff-roll\nlateral-mix");
    return 0;
  }
  if (argc != 2) {
    std::fputs("usage: golden-maneuvers NAME | --list | --append-reset SECONDS < in.csv\n", stderr);
    return 2;
  }
  print_header();
  if (std::strcmp(argv[1], "pitch-doublet") == 0) {
    pitch_doublet();
  } else if (std::strcmp(argv[1], "surge-step") == 0) {
    surge_step();
  } else if (std::strcmp(argv[1], "takeoff-roll") == 0) {
    takeoff_roll();
  } else if (std::strcmp(argv[1], "lateral-mix") == 0) {
    lateral_mix();
  } else {
    std::fprintf(stderr, "golden-maneuvers: unknown maneuver '%s'\n", argv[1]);
    return 2;
  }
  return 0;
}

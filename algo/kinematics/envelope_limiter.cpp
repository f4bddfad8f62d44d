// Envelope limiter: see envelope_limiter.hpp and docs/envelope-limiter.md for the equations
// and the arguments behind every guarantee quoted in the comments below.

#include "mcc/algo/kinematics/envelope_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mcc/algo/kinematics/envelope_math.hpp"

namespace mcc::algo {

namespace {

using envelope::braking_curve_speed;

constexpr std::uint8_t kAllLegs = 0x3f;

// Rounding guard: the limiter plans with ACMAX minus the largest error that float rounding of
// three consecutive positions can put into a finite-difference acceleration (6 half-ulps of
// the largest stroke over dt^2; 7e-4 m/s^2 at the Langley values), so that RLIDD measured from
// the float RLI stays within ACMAX.
inline float rounding_guard_mps2(const LimiterParams& p) noexcept {
  const float m = std::max(p.stroke.extension_m, p.stroke.retraction_m);
  const float half_ulp = 0.5f * (std::nextafter(m, 2.0f * m + 1.0f) - m);
  return 6.0f * half_ulp / (p.dt_s * p.dt_s);
}

// 0.999 * limit, rounded toward zero, so that the float limit never lies beyond the exact one.
inline float clamp_limit(float fraction, float limit_m) noexcept {
  const double exact = static_cast<double>(fraction) * static_cast<double>(limit_m);
  float f = static_cast<float>(exact);
  if (static_cast<double>(f) > exact)
    f = std::nextafter(f, 0.0f);
  return f;
}

inline float sign_of(float x) noexcept {
  return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f);
}

// Velocity that steers an error `e` toward 0 on the discrete braking curve at `decel`: after
// one step at this velocity the error can still be stopped at 0 without overshoot.
inline float pursuit_rate(float e, float decel, float dt) noexcept {
  return -sign_of(e) * braking_curve_speed(std::fabs(e), decel, dt);
}

struct MergeStep {
  float err;
  float rate;
};

// One step of the merge law on the error double integrator (e, de), |dde| <= decel:
//  - (0, 0) stays (0, 0): the identity.
//  - dead-beat finish: if the error can be closed in this step (|e| <= decel*dt^2, so that the
//    landing rate -e/dt can be stopped next step) and the landing rate is within decel*dt of
//    the present rate, land exactly on e = 0;
//  - otherwise move the rate toward the braking-curve rate by at most decel*dt.
inline MergeStep merge_step(float e, float de, float decel, float dv, float dt) noexcept {
  if (e == 0.0f && de == 0.0f)
    return {0.0f, 0.0f};
  const float landing_rate = -e / dt;
  if (std::fabs(e) <= decel * dt * dt && std::fabs(landing_rate - de) <= dv) {
    return {0.0f, landing_rate};
  }
  const float target = pursuit_rate(e, decel, dt);
  const float rate = de + std::clamp(target - de, -dv, dv);
  return {e + dt * rate, rate};
}

}  // namespace

EnvelopeLimiter::EnvelopeLimiter(const LimiterParams& params) noexcept
    : p_(params),
      hi_m_(clamp_limit(params.clamp_fraction, params.stroke.extension_m)),
      lo_m_(-clamp_limit(params.clamp_fraction, params.stroke.retraction_m)),
      a_b_(std::max(params.brake_decel_mps2 - rounding_guard_mps2(params),
                    0.5f * params.brake_decel_mps2)),
      a_env_(std::min(std::min(params.braking_coefficient, 1.0f) * params.brake_decel_mps2, a_b_)),
      dv_(a_b_ * params.dt_s) {}

void EnvelopeLimiter::reset() noexcept {
  out_ = LimiterOutput{};
  li_prev_.setZero();
  err_.setZero();
  err_rate_.setZero();
  following_ = true;
  exact_ = true;
  restrained_ = 0;
  scale_ = 1.0f;
}

void EnvelopeLimiter::clear_braking() noexcept {
  // RESETC2 hands the INVPLF pose of RLI to the cueing, whose next command starts there: the
  // difference to RLI (INVPLF tolerance) is merged from rest by the follow law.
  out_.velocity_mps.setZero();
  out_.accel_mps2.setZero();
  out_.brake = false;
  li_prev_ = out_.extension_m;
  err_.setZero();
  err_rate_.setZero();
  following_ = false;
  exact_ = false;
  restrained_ = 0;
  scale_ = 1.0f;
}

const LimiterOutput& EnvelopeLimiter::step(const LegVector& desired_m,
                                           const PlatformPose& /*desired_pose*/,
                                           const PlatformPose& /*limited_pose*/) noexcept {
  const float dt = p_.dt_s;
  const LegVector& r = out_.extension_m;  // RLI(k)

  // Command velocity u, envelope box B(RLI) and "command inside the envelope": its own step
  // from LI(k) to LI(k+1) is a step the envelope allows at LI(k), ending inside [L, U].
  LegVector u;
  LegVector hi_v;
  LegVector lo_v;
  bool command_inside = true;
  for (Eigen::Index j = 0; j < 6; ++j) {
    u(j) = (desired_m(j) - li_prev_(j)) / dt;
    hi_v(j) = braking_curve_speed(hi_m_ - r(j), a_env_, dt);
    lo_v(j) = -braking_curve_speed(r(j) - lo_m_, a_env_, dt);
    const float c_hi = braking_curve_speed(hi_m_ - li_prev_(j), a_env_, dt);
    const float c_lo = -braking_curve_speed(li_prev_(j) - lo_m_, a_env_, dt);
    // Written so that NaN commands count as outside.
    const bool inside =
        desired_m(j) <= hi_m_ && desired_m(j) >= lo_m_ && u(j) <= c_hi && u(j) >= c_lo;
    command_inside = command_inside && inside;
  }

  if (command_inside) {
    LegVector e1;
    LegVector de1;
    LegVector r1;
    LegVector v1;
    bool exact = true;
    std::uint8_t clipped = 0;
    for (Eigen::Index j = 0; j < 6; ++j) {
      // Entering FOLLOW from RESTRAIN: the error rate is taken against this step's command
      // velocity so that the output velocity stays continuous (|RLIDD| <= ACMAX at the switch).
      const float e0 = following_ ? err_(j) : r(j) - li_prev_(j);
      const float de0 = following_ ? err_rate_(j) : out_.velocity_mps(j) - u(j);
      const MergeStep m = merge_step(e0, de0, a_b_, dv_, dt);
      // e = 0 gives RLI = LI bit for bit (no rounding through r + v*dt).
      float rj = m.err == 0.0f ? desired_m(j) : desired_m(j) + m.err;
      float vj = (rj - r(j)) / dt;
      float ej = m.err;
      float dej = m.rate;
      if (!(vj <= hi_v(j) && vj >= lo_v(j) && rj <= hi_m_ && rj >= lo_m_)) {
        // The merge would leave the envelope (command plus error rate too fast toward a
        // limit): this leg takes the envelope speed instead. Its deceleration is at most
        // a_env, because the envelope is invariant: RLID(k) in B(RLI(k-1)) implies
        // v_max(RLI(k)) >= RLID(k) - a_env*dt. The error state absorbs the difference.
        vj = std::clamp(vj, lo_v(j), hi_v(j));
        rj = std::clamp(r(j) + vj * dt, lo_m_, hi_m_);
        ej = rj - desired_m(j);
        dej = vj - u(j);
        clipped = static_cast<std::uint8_t>(clipped | (1u << static_cast<unsigned>(j)));
      }
      e1(j) = ej;
      de1(j) = dej;
      r1(j) = rj;
      v1(j) = vj;
      exact = exact && ej == 0.0f && dej == 0.0f;
    }
    out_.accel_mps2 = (v1 - out_.velocity_mps) / dt;
    out_.velocity_mps = v1;
    out_.extension_m = r1;
    out_.brake = clipped != 0;
    err_ = e1;
    err_rate_ = de1;
    following_ = true;
    exact_ = exact;
    restrained_ = clipped;
    scale_ = 1.0f;
    li_prev_ = desired_m;
    return out_;
  }

  restrain(desired_m, u, hi_v, lo_v);
  li_prev_ = desired_m;
  return out_;
}

void EnvelopeLimiter::restrain(const LegVector& li, const LegVector& u, const LegVector& hi_v,
                               const LegVector& lo_v) noexcept {
  const float dt = p_.dt_s;
  const LegVector r = out_.extension_m;   // RLI(k)
  const LegVector v = out_.velocity_mps;  // RLID(k)

  // Velocity the limiter wants: the command velocity plus a pursuit of the error e = RLI - LI
  // along e itself (homothetic: every leg's error shrinks by the same fraction), its size set
  // by the braking curve of the largest error. Since v_max(x)/x decreases with x (v_max is
  // concave, v_max(0) = 0), no leg's pursuit exceeds its own braking curve. A non-finite
  // command is treated as "hold": the legs brake to rest.
  const LegVector e = r - li_prev_;
  const float e_max = e.cwiseAbs().maxCoeff();
  const float pursuit_gain =
      e_max > 0.0f ? braking_curve_speed(e_max, a_b_, dt) / e_max : 0.0f;  // 1/s
  LegVector w;
  for (Eigen::Index j = 0; j < 6; ++j) {
    w(j) = u(j) - pursuit_gain * e(j);
    if (!std::isfinite(w(j)))
      w(j) = 0.0f;
  }

  // One common scale factor s on w (0 always is safe), from the PATH envelope: moving along
  // the direction of w, leg j reaches its limit after a path length (measured in units of the
  // fastest leg) D_j = gap_j * |w|_inf / |w_j|; the platform can stop along that path with the
  // fastest leg at a_env (and every other leg in proportion, below a_env) if
  // |s w|_inf <= v_max(min_j D_j). Since v_max(x)/x decreases, this also puts every leg inside
  // its own box B. Coordination costs margin: slow legs near a limit brake earlier.
  const float w_max = w.cwiseAbs().maxCoeff();
  float s = 1.0f;
  if (w_max > 0.0f) {
    float path = std::numeric_limits<float>::max();
    for (Eigen::Index j = 0; j < 6; ++j) {
      if (w(j) > 0.0f) {
        path = std::min(path, (hi_m_ - r(j)) * (w_max / w(j)));
      } else if (w(j) < 0.0f) {
        path = std::min(path, (r(j) - lo_m_) * (w_max / -w(j)));
      }
    }
    s = std::min(1.0f, braking_curve_speed(path, a_env_, dt) / w_max);
  }
  // Rounding guard: the per-leg boxes themselves.
  for (Eigen::Index j = 0; j < 6; ++j) {
    if (s * w(j) > hi_v(j)) {
      s = std::min(s, hi_v(j) / w(j));
    } else if (s * w(j) < lo_v(j)) {
      s = std::min(s, lo_v(j) / w(j));
    }
  }
  const LegVector target = s * w;

  // One common fraction of the velocity change: the leg with the largest change moves by
  // ACMAX*dt, the others in proportion (Appendix A's "decelerated proportionally", with the
  // fastest-changing leg, not the first braked one, at ACMAX).
  const float max_change = (target - v).cwiseAbs().maxCoeff();
  const float fraction = max_change > dv_ ? dv_ / max_change : 1.0f;

  LegVector vn;
  LegVector rn;
  for (Eigen::Index j = 0; j < 6; ++j) {
    float lo_f = std::max(lo_v(j), v(j) - dv_);
    float hi_f = std::min(hi_v(j), v(j) + dv_);
    if (lo_f > hi_f) {
      // Empty only through rounding (the envelope is invariant with slack a*dt^2/2): the
      // envelope wins over the acceleration bound.
      lo_f = std::clamp(v(j), lo_v(j), hi_v(j));
      hi_f = lo_f;
    }
    vn(j) = std::clamp(v(j) + fraction * (target(j) - v(j)), lo_f, hi_f);
    rn(j) = std::clamp(r(j) + vn(j) * dt, lo_m_, hi_m_);  // the 0.999 clamp: rounding only
  }

  out_.accel_mps2 = (vn - v) / dt;
  out_.velocity_mps = vn;
  out_.extension_m = rn;
  out_.brake = true;
  err_ = rn - li;
  err_rate_ = vn - u;
  following_ = false;
  exact_ = false;
  restrained_ = kAllLegs;
  scale_ = s;
}

}  // namespace mcc::algo

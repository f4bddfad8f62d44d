// Touchdown fairing (SQWASH/DELSQ/SQWASHP of WASHOPT3) and the per-step constant
// conversions of discrete_time.hpp.
#include <gtest/gtest.h>

#include <cmath>

#include "mcc/algo/common/discrete_time.hpp"
#include "mcc/algo/common/seed_common_params.hpp"
#include "mcc/algo/common/touchdown_fairing.hpp"

namespace mcc::algo {
namespace {

constexpr float kEa = 0.939413f;  // EA

// SQWASHP(k+1) = (2 EA - 1) SQWASHP(k) + 2 (1 - EA) SQWASHI: the pole is 2*EA-1, not EA.
TEST(TouchdownFairing, PoleIsTwoEaMinusOne) {
  EXPECT_EQ(seed::kFairingFactor, kEa);
  TouchdownFairing f(kEa);
  const double pole = 2.0 * static_cast<double>(kEa) - 1.0;
  for (int k = 1; k <= 60; ++k) {
    const double w = static_cast<double>(f.step(true));
    EXPECT_NEAR(w, 1.0 - std::pow(pole, k), 2e-6) << k;
    if (k == 20) {  // clearly not the EA pole
      EXPECT_GT(std::abs(w - (1.0 - std::pow(static_cast<double>(kEa), k))), 0.1);
    }
  }
  for (int k = 1; k <= 60; ++k) {  // lift-off fades back out with the same pole
    (void)f.step(false);
  }
  EXPECT_LT(f.faired_weight(), 1e-3f);
}

// At DT = 0.016 s every conversion returns exactly the listing's value.
TEST(DiscreteTime, ListingValuesExactlyAtSeedStep) {
  EXPECT_EQ(tilt_feedback_at(0.005f, 0.016f), 0.005f);
  EXPECT_EQ(fairing_factor_at(kEa, 0.016f), kEa);
  EXPECT_EQ(learning_rate_at(0.25f, 0.016f), 0.25f);
  EXPECT_EQ(cycles_at(400, 0.016f), 400);
  EXPECT_EQ(seed_step_ratio(0.016f), 1.0);
}

// At another DT the decay in seconds is preserved.
TEST(DiscreteTime, ConversionsPreserveTheDecayInSeconds) {
  for (float dt : {0.002f, 0.004f, 0.008f, 0.032f}) {
    const int per_seed = static_cast<int>(std::lround(0.016 / static_cast<double>(dt)));
    const int n_seed = 100;  // 1.6 s
    // Tilt feedback: error decays by (1 - k) per step without the rate limit.
    const double k = static_cast<double>(tilt_feedback_at(0.005f, dt));
    EXPECT_NEAR(std::pow(1.0 - k, 0.016 / static_cast<double>(dt)), 0.995, 1e-6) << dt;
    // Fairing: simulate both and compare the faired weight after 1.6 s.
    TouchdownFairing slow(kEa), fast(fairing_factor_at(kEa, dt));
    if (dt < 0.016f) {
      for (int i = 0; i < n_seed; ++i) {
        (void)slow.step(true);
        for (int j = 0; j < per_seed; ++j)
          (void)fast.step(true);
        ASSERT_NEAR(fast.faired_weight(), slow.faired_weight(), 1e-4f) << dt << " " << i;
      }
    }
    const double pole = 2.0 * static_cast<double>(fairing_factor_at(kEa, dt)) - 1.0;
    EXPECT_NEAR(std::pow(pole, 0.016 / static_cast<double>(dt)),
                2.0 * static_cast<double>(kEa) - 1.0, 1e-5)
        << dt;
  }
  EXPECT_EQ(cycles_at(400, 0.002f), 3200);
  EXPECT_NEAR(learning_rate_at(0.25f, 0.002f), 0.03125f, 1e-9f);
}

}  // namespace
}  // namespace mcc::algo

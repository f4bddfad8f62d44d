// The maneuvers' PRNG against published reference outputs, and the Dryden vertical-gust filter
// against the MIL-F-8785C statistics it is meant to have.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "mcc/maneuvers/dryden_gust.hpp"
#include "mcc/maneuvers/random.hpp"

namespace {

using mcc::maneuvers::DrydenParams;
using mcc::maneuvers::DrydenVerticalGust;
using mcc::maneuvers::SplitMix64;

TEST(SplitMix64, MatchesReferenceOutputsForSeed1234567) {
  // Rosetta Code "Pseudo-random numbers/Splitmix64" (Vigna's splitmix64.c), seed 1234567.
  SplitMix64 rng(1234567);
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                    9817491932198370423ULL, 4593380528125082431ULL,
                                    16408922859458223821ULL};
  for (const std::uint64_t e : expected)
    EXPECT_EQ(rng.next(), e);
}

TEST(SplitMix64, GaussianHasUnitVarianceAndZeroMean) {
  SplitMix64 rng(42);
  constexpr int kN = 400000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double g = rng.gaussian();
    ASSERT_LE(std::fabs(g), 6.0);
    sum += g;
    sum2 += g * g;
  }
  const double mean = sum / kN;
  // Standard errors: 1/sqrt(N) = 0.0016 for the mean, sqrt(2/N) = 0.0022 for the variance.
  EXPECT_NEAR(mean, 0.0, 0.008);
  EXPECT_NEAR(sum2 / kN - mean * mean, 1.0, 0.012);
}

// Sample variance and normalised autocorrelation of a long gust record.
struct GustStats {
  double variance;
  std::vector<double> rho;  // rho[k] at lag k * lag_step
};

GustStats gust_stats(const DrydenParams& p, double duration_s, std::size_t lag_steps,
                     std::size_t n_lags) {
  DrydenVerticalGust g(p);
  const auto n = static_cast<std::size_t>(duration_s / p.step_s);
  std::vector<double> w(n);
  for (double& v : w)
    v = g.step();
  double mean = 0.0;
  for (double v : w)
    mean += v;
  mean /= static_cast<double>(n);
  GustStats s{0.0, {}};
  for (std::size_t k = 0; k < n_lags; ++k) {
    const std::size_t lag = k * lag_steps;
    double acc = 0.0;
    for (std::size_t i = 0; i + lag < n; ++i)
      acc += (w[i] - mean) * (w[i + lag] - mean);
    acc /= static_cast<double>(n - lag);
    if (k == 0)
      s.variance = acc;
    s.rho.push_back(acc / s.variance);
  }
  return s;
}

TEST(DrydenVerticalGust, VarianceAndAutocorrelationFollowMilF8785C) {
  DrydenParams p;  // sigma 1.5 m/s, L 60 m, V 70 m/s, h 2 ms
  p.seed = 7;
  const double tau = p.length_m / p.airspeed_mps;
  // 4000 s = 4700 time constants: relative standard error of the variance ~ 2 %.
  const auto lag_steps = static_cast<std::size_t>(std::lround(0.5 * tau / p.step_s));
  const GustStats s = gust_stats(p, 4000.0, lag_steps, 5);
  EXPECT_NEAR(std::sqrt(s.variance), p.sigma_mps, 0.05 * p.sigma_mps);
  // R(xi)/sigma^2 = (1 - xi/(2L)) exp(-xi/L) at xi = V * lag = 0, L/2, L, 3L/2, 2L.
  for (std::size_t k = 0; k < s.rho.size(); ++k) {
    const double x = 0.5 * static_cast<double>(k);  // xi / L
    const double expected = (1.0 - 0.5 * x) * std::exp(-x);
    EXPECT_NEAR(s.rho[k], expected, 0.04) << "lag " << x << " L/V";
  }
}

TEST(DrydenVerticalGust, IntensityScalesWithSigma) {
  DrydenParams weak;
  weak.sigma_mps = 0.5;
  weak.seed = 11;
  DrydenParams strong = weak;
  strong.sigma_mps = 2.0;
  // Same seed, linear filter: the record scales exactly with sigma.
  DrydenVerticalGust a(weak), b(strong);
  for (int i = 0; i < 1000; ++i)
    EXPECT_NEAR(b.step(), 4.0 * a.step(), 1e-12);
}

TEST(DrydenVerticalGust, DeterministicForASeedAndDifferentAcrossSeeds) {
  DrydenParams p;
  p.seed = 3;
  DrydenVerticalGust a(p), b(p);
  p.seed = 4;
  DrydenVerticalGust c(p);
  bool differs = false;
  for (int i = 0; i < 2000; ++i) {
    const double va = a.step();
    EXPECT_EQ(va, b.step());
    differs = differs || va != c.step();
  }
  EXPECT_TRUE(differs);
}

}  // namespace

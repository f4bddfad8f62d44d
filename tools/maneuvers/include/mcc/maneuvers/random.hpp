#pragma once
// A small deterministic pseudo-random source for the maneuvers, written out here so that the
// generated inputs do not depend on the standard library's engines or distributions (whose
// algorithms are implementation-defined).

#include <cstdint>

namespace mcc::maneuvers {

// SplitMix64 (Steele, Lea, Flood 2014; the seeding generator of Vigna's xoshiro family):
// a 64-bit Weyl sequence passed through a bijective mixer. Passes BigCrush; plenty for
// turbulence.
class SplitMix64 {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}

  constexpr std::uint64_t next() noexcept {
    state_ += kGoldenGamma;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * kMix1;
    z = (z ^ (z >> 27)) * kMix2;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1) with 53 random bits.
  constexpr double uniform() noexcept { return static_cast<double>(next() >> 11) * kTwoToMinus53; }

  // Approximately standard normal: the Irwin-Hall sum of 12 uniforms minus 6 (mean 0,
  // variance exactly 1, tails cut at +-6). Only additions, so the value is bit-identical
  // on every IEEE-754 platform (no log/cos from the math library as in Box-Muller).
  constexpr double gaussian() noexcept {
    double s = 0.0;
    for (int i = 0; i < kIrwinHallTerms; ++i)
      s += uniform();
    return s - 0.5 * kIrwinHallTerms;
  }

 private:
  static constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ULL;
  static constexpr std::uint64_t kMix1 = 0xBF58476D1CE4E5B9ULL;
  static constexpr std::uint64_t kMix2 = 0x94D049BB133111EBULL;
  static constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  static constexpr int kIrwinHallTerms = 12;

  std::uint64_t state_;
};

}  // namespace mcc::maneuvers

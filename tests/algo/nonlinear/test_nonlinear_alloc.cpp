// 10,000 OPERATE steps of the nonlinear algorithm allocate nothing (the global allocation
// functions of this binary are replaced by the counting ones of alloc_counter.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "alloc_counter.hpp"
#include "mcc/algo/nonlinear/nonlinear_cueing.hpp"
#include "synthetic_inputs.hpp"

namespace {

using mcc::algo::AircraftInput;
using mcc::algo::Mode;
using mcc::algo::NonlinearConfig;
using mcc::algo::NonlinearCueing;

TEST(NonlinearAlloc, TenThousandOperateStepsAllocateNothing) {
  {
    // The counter must see an allocation when there is one.
    mcc::test::ScopedAllocationCount probe;
    std::vector<int> v(3);
    EXPECT_GT(probe.count(), 0u);
  }
  for (int presentations : {3, NonlinearConfig::kAllPresentations}) {
    NonlinearConfig cfg;
    cfg.presentations = presentations;
    NonlinearCueing cue(cfg);
    mcc::test::nl::Noise noise(3u);
    // Precompute the inputs so that only the algorithm runs under the counter.
    std::vector<AircraftInput> inputs;
    for (int k = 0; k < 10000; ++k)
      inputs.push_back(mcc::test::nl::realistic_input(static_cast<float>(k) * cue.dt_s(), noise));
    float sum = 0.0f;
    {
      mcc::test::ScopedAllocationCount count;
      for (int k = 0; k < 5; ++k)
        cue.step(Mode::Reset, AircraftInput{});
      for (int k = 0; k < 100; ++k)
        cue.step(Mode::Hold, inputs[0]);
      for (const AircraftInput& in : inputs)
        sum += cue.step(Mode::Operate, in).position_m.x();
      EXPECT_EQ(count.count(), 0u);
    }
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_NE(cue.command().position_m.x(), 0.0f);  // it did move
  }
}

}  // namespace

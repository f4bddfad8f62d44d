// The optimal algorithm allocates nothing in its step (10,000 OPERATE steps).
#include <gtest/gtest.h>

#include <vector>

#include "alloc_counter.hpp"
#include "maneuver.hpp"
#include "mcc/algo/optimal/optimal_cueing.hpp"

namespace mcc::algo {
namespace {

TEST(OptimalCueingAlloc, TenThousandOperateStepsAllocateNothing) {
  OptimalCueing c;
  test::SyntheticManeuver m(c.dt_s());
  std::vector<AircraftInput> inputs;
  inputs.reserve(10000);
  for (int k = 0; k < 10000; ++k)
    inputs.push_back(m.next());
  {
    // The counter must see an allocation when there is one.
    test::ScopedAllocationCount probe;
    std::vector<int> v(3);
    EXPECT_GT(probe.count(), 0u);
  }
  test::ScopedAllocationCount count;
  (void)c.step(Mode::Reset, inputs[0]);
  (void)c.step(Mode::Hold, inputs[0]);
  float sink = 0.0f;
  for (const AircraftInput& in : inputs)
    sink += c.step(Mode::Operate, in).position_m.x();
  EXPECT_EQ(count.count(), 0u);
  EXPECT_TRUE(sink == sink);
}

}  // namespace
}  // namespace mcc::algo

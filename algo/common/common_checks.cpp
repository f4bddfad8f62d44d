// Compile-time checks of the common building blocks (and a translation unit for mcc_algo).
#include "mcc/algo/common/augmented_turbulence.hpp"
#include "mcc/algo/common/discrete_time.hpp"
#include "mcc/algo/common/input_scaling.hpp"
#include "mcc/algo/common/liba.hpp"
#include "mcc/algo/common/seed_common_params.hpp"

namespace mcc::algo {
static_assert(seed::kTimeStepS == kSeedTimeStepS);
// Eq. (2.3) at x = 0 has slope s0 by construction.
static_assert(design_cubic_gain(0.3, 0.0, 1.0, 0.1).c1 == 0.3);
}  // namespace mcc::algo

// Kernel groups of the target benchmark; each later module adds a run_*_kernels().
#pragma once
#include "bench/target/bench_harness.hpp"

namespace adcs::bench {
void run_fixed_kernels(TargetBench& b);       //!< both boards
void run_quaternion_kernels(TargetBench& b);  //!< ADCS2
}  // namespace adcs::bench

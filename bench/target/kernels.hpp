// Kernel groups of the target benchmark; each later module adds a run_*_kernels().
#pragma once
#include "bench/target/bench_harness.hpp"

namespace adcs::bench {
void run_fixed_kernels(TargetBench& b);       //!< both boards
/// Detumble chain: magnetometer decode + vote, B-dot step, scaling (QB both boards, float ADCS2).
void run_bdot_kernels(TargetBench& b);
void run_quaternion_kernels(TargetBench& b);  //!< ADCS2
/// SGP4, IGRF (deg 10 float, deg 13), Sun, eclipse (ADCS2; ADCS1 is float-free and has no models).
void run_model_kernels(TargetBench& b, hal::Console& out);
/// UKF step (6 and 12 error states), Wahba SVD, TRIAD (ADCS2, float).
void run_attitude_kernels(TargetBench& b, hal::Console& out);
/// Sun-vector algorithms (six-face, tilted Grubin, panel, albedo) and rate-EKF steps (ADCS2).
void run_sun_rate_kernels(TargetBench& b);
/// CFP v1 / CFP2 fragment + reassemble of a 256-byte packet (both boards, integer only).
void run_csp_kernels(TargetBench& b);
}  // namespace adcs::bench

// Closed loop on the TRUE state (pointing_sim.hpp): nadir pointing from a detumbled state,
// acquisition within 4 orbits, then 3 orbits of statistics. Measured numbers and why the
// goals (2σ ≤ 5° sunlit / 8° eclipse) are not met from random attitudes: docs/POINTING.md.
// Asserted: requirement §6.6.1 (2σ ≤ 10° sunlit / 15° eclipse) and the 65 mW budget.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/unit/pointing/pointing_sim.hpp"

namespace adcs::control::pointing {
namespace {

TEST(PointingClosedLoop, NadirFromDetumbledTrueState) {
  const PointingConfig cfg = PointingConfig::designed();
  for (unsigned seed = 1; seed <= 2; ++seed) {
    const testsim::Result r = testsim::run_nadir(cfg, seed);
    std::printf("seed %u: acquisition %.0f s, sunlit p95 %.2f 2sig %.2f, eclipse p95 %.2f 2sig %.2f,"
                " max %.2f deg, coils %.1f mW, coils+drivers %.1f mW, saturated %.2f\n",
                seed, r.acquisition_s, r.p95_sunlit_deg, r.two_sigma_sunlit_deg, r.p95_eclipse_deg,
                r.two_sigma_eclipse_deg, r.max_deg, r.coil_mW, r.total_mW, r.saturated_fraction);
    ASSERT_GE(r.acquisition_s, 0.0) << "no acquisition within 4 orbits";
    EXPECT_GT(r.samples, 17000);  // 3 orbits at 1 Hz
    EXPECT_LE(r.two_sigma_sunlit_deg, 10.0);
    EXPECT_LE(r.two_sigma_eclipse_deg, 15.0);
    EXPECT_LE(r.max_deg, 15.0);
    EXPECT_LE(r.total_mW, 65.0);
  }
}

}  // namespace
}  // namespace adcs::control::pointing

// Closed-loop ranking of the gain schedules (seed 001 §6.5.1: 10 deg/s -> below 0.3 deg/s per
// axis within three orbits; Table 7.1: seed gain takes 2.54 orbits at 30 °C in the thesis'
// full simulator). Truth model: sim_helpers.hpp.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::orbit_period;
using testsim::run;
using testsim::Vec3d;

TEST(ClosedLoop, DesignedScheduleBeatsSeedGain) {
  const double t_end = 2.0 * orbit_period();
  const auto seed = run(BdotConfig<float>::seed(), Vec3d(10, 10, 10), t_end);
  const auto des = run(BdotConfig<float>::designed(), Vec3d(10, 10, 10), t_end);
  std::printf("seed:     detumble %.2f orbits, final %.3f deg/s, done flag %d (first %.0f s)\n",
              seed.detumble_time_s / orbit_period(), seed.final_rate_deg_s, seed.done_flag_at_end, seed.done_flag_first_s);
  std::printf("designed: detumble %.2f orbits, final %.3f deg/s, done flag %d (first %.0f s)\n",
              des.detumble_time_s / orbit_period(), des.final_rate_deg_s, des.done_flag_at_end, des.done_flag_first_s);
  ASSERT_GT(seed.detumble_time_s, 0.0);
  ASSERT_GT(des.detumble_time_s, 0.0);
  EXPECT_LT(seed.detumble_time_s, 3.0 * orbit_period());  // requirement §6.5.1
  EXPECT_LT(des.detumble_time_s, 0.9 * seed.detumble_time_s);
}

TEST(ClosedLoop, FixedPointDesignedDetumblesAndFlagsDone) {
  const auto fx = run(BdotConfig<QB>::designed(), Vec3d(10, 10, 10), 1.5 * orbit_period());
  std::printf("fixed designed: detumble %.2f orbits, final %.3f deg/s, done flag %d (first %.0f s)\n",
              fx.detumble_time_s / orbit_period(), fx.final_rate_deg_s, fx.done_flag_at_end, fx.done_flag_first_s);
  ASSERT_GT(fx.detumble_time_s, 0.0);
  EXPECT_LT(fx.detumble_time_s, 1.0 * orbit_period());
  EXPECT_TRUE(fx.done_flag_at_end);
  // The done flag must not rise while the body still tumbles.
  EXPECT_GT(fx.done_flag_first_s, 0.5 * fx.detumble_time_s);
}

}  // namespace
}  // namespace adcs::control::bdot

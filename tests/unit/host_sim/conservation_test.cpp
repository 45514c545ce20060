// Torque-free conservation of angular momentum (in N) and rotational energy with the
// default integrator settings and the firmware's 0.1 s step (docs/TRUTH_MODEL.md §Validation).
#include <gtest/gtest.h>

#include "host_sim/truth/spacecraft_config.hpp"
#include "host_sim/truth/verification.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

TEST(Conservation, TenDegPerSecondOverOneOrbit) {
  // The full case, 10 orbits (58 400 s) at 10 deg/s with limit 1e-6, is
  // verify_torque_free_10dps_10_orbits(), run by `./adcs verify` (release: 6.5e-11 momentum,
  // 3.3e-12 energy; 12 s under ASan+UBSan, too long here). One orbit here, limit scaled 1/10.
  const Vec3d w0 = Vec3d(1.0, -2.0, 3.0).normalized() * math::deg2rad(10.0);
  const TorqueFreeResult r = run_torque_free(aausat3_config().inertia_B, w0, 5840.0);
  EXPECT_EQ(r.steps, 58400);
  EXPECT_EQ(r.substeps, 58400);  // 0.0175 rad per step < 0.1 rad: one sub-step
  EXPECT_LT(r.max_momentum_error, 1e-7);
  EXPECT_LT(r.max_energy_error, 1e-7);
}

TEST(Conservation, SevenHundredTwentyDegPerSecondReducedSpan) {
  // The full day (86 400 s, limit 1e-4) is verify_torque_free_720dps_1_day(), run by
  // `./adcs verify` (release: 1.1e-6 momentum, 1.8e-6 energy, 1.9 s). Under the sanitisers we run
  // 1000 s; the error grows about linearly, so the limit scales to 1e-4 · 1000/86400.
  const Vec3d w0 = Vec3d(1.0, -2.0, 3.0).normalized() * math::deg2rad(720.0);
  const TorqueFreeResult r = run_torque_free(aausat3_config().inertia_B, w0, 1000.0);
  // ⌈|ω|·0.1 s / 0.1 rad⌉ = 13 sub-steps per step (|ω| varies by a few % as ω moves in B).
  EXPECT_GE(r.substeps, 13L * 10000L);
  EXPECT_LE(r.substeps, 14L * 10000L);
  const double limit = 1e-4 * 1000.0 / 86400.0;
  EXPECT_LT(r.max_momentum_error, limit);
  EXPECT_LT(r.max_energy_error, limit);
}

}  // namespace
}  // namespace adcs::sim

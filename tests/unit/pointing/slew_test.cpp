// §6.6.2 slew capability on the TRUE state (pointing_sim.hpp: Table B.2 inertia, the magnet
// 0.003 A m² along −z, dipole field, 1 Hz control, 0.88 duty): from rest (zero inertial rate)
// in the nadir attitude, the pass law (PointingConfig::tracking()) follows a reference that
// turns at 0.75°/s about the body's pitch axis y_B (the axis an Aalborg pass needs: the
// line-of-sight reference turns about y_R ≈ −orbit normal, docs/POINTING.md "Session 6:
// passes"). Measured: the time until the inertial rate about that axis reaches 0.72°/s,
// from 12 start points along the orbit (field geometry). Requirement: ≤ 385 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/support/verify.hpp"
#include "tests/unit/pointing/pointing_sim.hpp"

namespace adcs::control::pointing {
namespace {

using testsim::Quatd;
using testsim::Vec3d;

/// Seconds from rest until ω_BN · axis ≥ 0.72°/s (−1: not within limit_s); max |ω| on the way.
double time_to_slew_rate(double t0, double& max_rate_deg_s, double limit_s = 1200.0) {
  const PointingConfig cfg = PointingConfig::tracking();
  const double w_ref = 0.75 * testsim::kDeg, target = 0.72 * testsim::kDeg, dt = 0.1;
  testsim::Body body;
  Vec3d r, v;
  testsim::orbit(t0, r, v);
  body.q_BN = math::from_dcm(testsim::dcm_ON(t0));  // nadir attitude, at rest
  body.w_B = Vec3d::Zero();
  const Quatd q_R0N = body.q_BN;
  const Vec3d axis_N = math::rotate(math::inverse(q_R0N), Vec3d(0, 1, 0));  // y_B at the start, in N
  Vec3d m_coil = Vec3d::Zero();
  max_rate_deg_s = 0.0;
  for (int k = 0; k * dt <= limit_s; ++k) {
    const double t = t0 + k * dt;
    testsim::orbit(t, r, v);
    const Vec3d b_B = math::rotate(body.q_BN, testsim::field_N(r));
    const double w_axis = math::rotate(math::inverse(body.q_BN), body.w_B).dot(axis_N);
    max_rate_deg_s = std::max(max_rate_deg_s, body.w_B.norm() / testsim::kDeg);
    if (w_axis >= target) return k * dt;
    if (k % 10 == 0) {
      StampedReference ref;
      ref.value.q_RN = math::compose(math::from_rotation_vector(Vec3d(0, w_ref * k * dt, 0)), q_R0N).cast<float>();
      ref.value.omega_RN_R = Vec3f(0.0F, float(w_ref), 0.0F);
      ref.valid = true;
      PointingInput in;
      in.q_BN = body.q_BN.cast<float>();
      in.omega_BN_B = body.w_B.cast<float>();
      in.b_B_uT = (b_B * 1e6).cast<float>();
      in.r_N_km = (r * 1e-3).cast<float>();
      in.r_valid = true;
      in.t_us = static_cast<TimeUs>(t * 1e6 + 0.5);
      in.valid = true;
      const PointingOutput out = pointing_step(cfg, in, ref);
      m_coil = out.m_B.valid ? Vec3d(out.m_B.value.cast<double>()) : Vec3d(Vec3d::Zero());
    }
    const Vec3d tau = (static_cast<double>(cfg.duty) * m_coil + Vec3d(0, 0, -0.003)).cross(b_B);
    body.step(tau, dt);
  }
  return -1.0;
}

TEST(PointingSlew, FromRestTo0p72DegPerSecondWithin385s) {
  double worst = 0.0, sum = 0.0, max_rate = 0.0;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    double mr = 0.0;
    const double ts = time_to_slew_rate(i * testsim::orbit_period() / n, mr);
    std::printf("start %2d/12 of the orbit: 0.72 deg/s after %.1f s (max |w| %.3f deg/s)\n", i, ts, mr);
    ASSERT_GE(ts, 0.0) << "start " << i << ": 0.72 deg/s not reached in 1200 s";
    worst = std::max(worst, ts);
    sum += ts;
    max_rate = std::max(max_rate, mr);
  }
  std::printf("slew: worst %.1f s, mean %.1f s, max |w| %.3f deg/s\n", worst, sum / n, max_rate);
  adcs::test::report("H.slew.true_state_worst_of_12", worst, "s", "<= 385 (0 -> 0.72 deg/s)", worst <= 385.0);
  EXPECT_LE(worst, 385.0);     // §6.6.2
  EXPECT_LT(max_rate, 1.0);    // below ω_hys2 (POINTING → DETUMBLE)
}

}  // namespace
}  // namespace adcs::control::pointing

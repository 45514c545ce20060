// Pointing controller properties (projection ⊥ B, magnet compensation, saturation, invalid
// inputs) and the rate guard.
#include <gtest/gtest.h>

#include <random>

#include "control/pointing/controller.hpp"
#include "control/pointing/inertial_hold.hpp"
#include "control/pointing/rate_guard.hpp"

namespace adcs::control::pointing {
namespace {

PointingInput input(const math::Quatf& q, const math::Vec3f& w, const math::Vec3f& b_uT) {
  PointingInput in;
  in.q_BN = q;
  in.omega_BN_B = w;
  in.b_B_uT = b_uT;
  in.valid = true;
  return in;
}

TEST(PointingController, RealisedTorqueIsTheDesiredTorquePerpendicularToB) {
  const PointingConfig cfg = PointingConfig::designed();
  ASSERT_EQ(validate(cfg), Status::Ok);
  std::mt19937 rng(7);
  std::normal_distribution<float> n01(0.0F, 1.0F);
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  for (int k = 0; k < 200; ++k) {
    const math::Vec3f rv(n01(rng), n01(rng), n01(rng));
    const math::Quatf q = math::from_rotation_vector<float>(rv * 0.05F);  // ~5° errors
    const math::Vec3f w = math::Vec3f(n01(rng), n01(rng), n01(rng)) * 1e-3F;
    const math::Vec3f b = math::Vec3f(n01(rng), n01(rng), n01(rng)).normalized() * 35.0F;
    const PointingOutput out = pointing_step(cfg, input(q, w, b), ref);
    ASSERT_TRUE(out.m_B.valid);
    if (out.saturated_axes != 0) {
      continue;
    }
    // Physical torque: (duty · m_coil + m_pm) × B  ==  τ_des − b̂(b̂·τ_des).
    const math::Vec3f b_T = b * 1e-6F;
    const math::Vec3f tau = (cfg.duty * out.m_B.value + cfg.m_pm_B).cross(b_T);
    const math::Vec3f bh = b.normalized();
    const math::Vec3f tau_perp = out.tau_des_B - bh * bh.dot(out.tau_des_B);
    EXPECT_LT((tau - tau_perp).norm(), 1e-4F * out.tau_des_B.norm() + 1e-12F);
  }
}

TEST(PointingController, CompensatesTheMagnetAtZeroError) {
  const PointingConfig cfg = PointingConfig::designed();
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  const PointingOutput out =
      pointing_step(cfg, input(math::Quatf(), math::Vec3f::Zero(), math::Vec3f(20, -10, 30)), ref);
  ASSERT_TRUE(out.m_B.valid);
  // τ_des = 0: the coils cancel the magnet: duty · m = −m_pm = (0, 0, 0.003).
  EXPECT_NEAR(cfg.duty * out.m_B.value.z(), 0.003F, 1e-7F);
  EXPECT_NEAR(out.m_B.value.x(), 0.0F, 1e-9F);
}

TEST(PointingController, SaturationKeepsTheDirectionAndTheLimit) {
  const PointingConfig cfg = PointingConfig::designed();
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  const math::Quatf q = math::from_axis_angle(math::Vec3f(1, 2, -1).normalized(), 2.5F);
  const math::Vec3f b(3.0F, -2.0F, 1.5F);  // weak field, 4 uT: large dipole needed
  const PointingOutput out = pointing_step(cfg, input(q, math::Vec3f(0.1F, 0, 0), b), ref);
  ASSERT_TRUE(out.m_B.valid);
  EXPECT_NE(out.saturated_axes, 0);
  const math::Vec3f m_unsat = (b.cross(out.tau_des_B) * (1e6F / b.squaredNorm()) - cfg.m_pm_B) / cfg.duty;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(out.m_B.value[i]), cfg.m_max_B[i] * 1.0001F);
  }
  EXPECT_NEAR(out.m_B.value.normalized().dot(m_unsat.normalized()), 1.0F, 1e-5F);
  EXPECT_NEAR(out.m_B.value.cwiseAbs().maxCoeff(), 0.0222F, 1e-6F);
}

TEST(PointingController, InvalidInputsGiveZeroInvalid) {
  const PointingConfig cfg = PointingConfig::designed();
  StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  PointingInput in = input(math::Quatf(), math::Vec3f::Zero(), math::Vec3f(20, 0, 0));
  in.valid = false;
  EXPECT_FALSE(pointing_step(cfg, in, ref).m_B.valid);
  in.valid = true;
  in.b_B_uT = math::Vec3f(0.1F, 0, 0);  // below b_min
  EXPECT_FALSE(pointing_step(cfg, in, ref).m_B.valid);
  in.b_B_uT = math::Vec3f(20, 0, 0);
  ref.valid = false;
  const PointingOutput out = pointing_step(cfg, in, ref);
  EXPECT_FALSE(out.m_B.valid);
  EXPECT_EQ(out.m_B.value.norm(), 0.0F);
  PointingConfig bad = cfg;
  bad.duty = 0.0F;
  EXPECT_EQ(validate(bad), Status::InvalidArgument);
}

TEST(RateGuard, TripsAfterPersistentHighRateOnly) {
  RateGuard g;
  ASSERT_EQ(g.configure(RateGuardConfig{0.0349F, 3}), Status::Ok);
  const math::Vec3f hi(0.03F, 0.03F, 0.0F), lo(0.01F, 0.0F, 0.0F);  // 2.4 and 0.57 deg/s
  EXPECT_FALSE(g.update(hi, true));
  EXPECT_FALSE(g.update(hi, true));
  EXPECT_FALSE(g.update(lo, true));  // glitch: counter reset
  EXPECT_FALSE(g.update(hi, true));
  EXPECT_FALSE(g.update(hi, false));  // invalid: ignored
  EXPECT_FALSE(g.update(hi, true));
  EXPECT_TRUE(g.update(hi, true));
  EXPECT_TRUE(g.update(lo, true));  // latched until reset
  g.reset();
  EXPECT_FALSE(g.tripped());
  EXPECT_EQ(g.configure(RateGuardConfig{0.0F, 3}), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::control::pointing

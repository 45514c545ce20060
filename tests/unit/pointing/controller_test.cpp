// Pointing controller properties (projection ⊥ B, magnet compensation, saturation, invalid
// inputs) and the rate guard.
#include <gtest/gtest.h>

#include <cmath>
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

TEST(PointingController, CompensatesTheEstimatedResidualDipoleWithTheMagnet) {
  // PointingInput::m_res_B (onboard residual-dipole estimate): at zero error the coils cancel
  // magnet + residual, duty · m = −(m_pm + m_res); a non-finite estimate is ignored.
  const PointingConfig cfg = PointingConfig::designed();
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  PointingInput in = input(math::Quatf(), math::Vec3f::Zero(), math::Vec3f(20, -10, 30));
  in.m_res_B = math::Vec3f(4e-4F, -3e-4F, 4e-4F);
  const PointingOutput out = pointing_step(cfg, in, ref);
  ASSERT_TRUE(out.m_B.valid);
  EXPECT_NEAR(cfg.duty * out.m_B.value.x(), -4e-4F, 1e-8F);
  EXPECT_NEAR(cfg.duty * out.m_B.value.y(), 3e-4F, 1e-8F);
  EXPECT_NEAR(cfg.duty * out.m_B.value.z(), 0.003F - 4e-4F, 1e-7F);
  in.m_res_B.x() = NAN;
  const PointingOutput o2 = pointing_step(cfg, in, ref);
  EXPECT_NEAR(cfg.duty * o2.m_B.value.z(), 0.003F, 1e-7F);
}

// PointingIntegral: τ_i = −k_i ⊙ δθ Δt per step (Δt from the time stamps), nothing at the first
// step, above the window or after a gap > 10 s, each axis clamped to ±integral_max_Nm.
TEST(PointingController, IntegralAccumulatesInsideTheWindowAndClamps) {
  PointingConfig cfg = PointingConfig::designed();
  cfg.ki_B = math::Vec3f(1e-11F, 2e-11F, 0.0F);
  cfg.integral_max_Nm = 5e-9F;
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  const math::Quatf q = math::from_rotation_vector<float>(math::Vec3f(0.02F, -0.01F, 0.03F));
  const math::Vec3f dth = math::small_angle_error(math::attitude_error(q, math::Quatf()));
  const math::Vec3f b(20, -10, 30);
  PointingIntegral st;
  PointingInput in = input(q, math::Vec3f::Zero(), b);
  for (int k = 0; k <= 10; ++k) {
    in.t_us = TimeUs(k) * 1000000U;  // 1 Hz
    (void)pointing_step(cfg, in, ref, &st);
  }
  // 10 steps of 1 s: −k_i δθ · 10 s.
  EXPECT_NEAR(st.tau_i_B.x(), -1e-11F * dth.x() * 10.0F, 1e-15F);
  EXPECT_NEAR(st.tau_i_B.y(), -2e-11F * dth.y() * 10.0F, 1e-15F);
  EXPECT_EQ(st.tau_i_B.z(), 0.0F);
  // The integral is in the output torque: τ_des differs from the PD's by τ_i.
  in.t_us += 1000000U;
  const math::Vec3f before = st.tau_i_B - math::Vec3f(1e-11F * dth.x(), 2e-11F * dth.y(), 0.0F);
  const PointingOutput with = pointing_step(cfg, in, ref, &st);
  const PointingOutput pd = pointing_step(cfg, in, ref);
  EXPECT_LT((with.tau_des_B - pd.tau_des_B - before).norm(), 1e-15F);
  // A gap > 10 s adds nothing; outside the window nothing either.
  const math::Vec3f held = st.tau_i_B;
  in.t_us += 60000000U;
  (void)pointing_step(cfg, in, ref, &st);
  EXPECT_EQ(st.tau_i_B, held);
  const PointingInput far = input(math::from_rotation_vector<float>(math::Vec3f(0.6F, 0, 0)), math::Vec3f::Zero(), b);
  PointingInput f2 = far;
  f2.t_us = in.t_us + 1000000U;
  (void)pointing_step(cfg, f2, ref, &st);
  EXPECT_EQ(st.tau_i_B, held);  // 34° > 20° window
  // Clamp: a large gain saturates at ±integral_max_Nm.
  cfg.ki_B = math::Vec3f::Constant(1e-6F);
  for (int k = 0; k < 5; ++k) {
    in.t_us += 1000000U;
    (void)pointing_step(cfg, in, ref, &st);
  }
  EXPECT_FLOAT_EQ(std::abs(st.tau_i_B.x()), 5e-9F);
  EXPECT_FLOAT_EQ(std::abs(st.tau_i_B.z()), 5e-9F);
  st.reset();
  EXPECT_EQ(st.tau_i_B, math::Vec3f::Zero());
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

// Rate limit (PointingConfig::rate_limit_rad_s): inside the limit the law is the plain PD;
// far outside, −k_p δθ is replaced by k_d times the clamped rate command.
TEST(PointingController, RateLimitClampsTheProportionalTermOnly) {
  PointingConfig plain = PointingConfig::tracking();
  plain.rate_limit_rad_s = 0.0F;
  const PointingConfig lim = PointingConfig::tracking();
  ASSERT_GT(lim.rate_limit_rad_s, 0.0F);
  ASSERT_EQ(validate(lim), Status::Ok);
  const StampedReference ref = inertial_hold_reference(math::Quatf(), 0);
  const math::Vec3f b(20, -10, 30), w(1e-3F, -2e-3F, 5e-4F);
  // 1° about x: (k_p/k_d) δθ = 0.025 · 0.0175 rad/s < the 0.0052 rad/s limit: identical.
  const math::Quatf small = math::from_axis_angle<float>(math::Vec3f::UnitX(), 0.01745F);
  EXPECT_LT((pointing_step(plain, input(small, w, b), ref).tau_des_B -
             pointing_step(lim, input(small, w, b), ref).tau_des_B).norm(), 1e-12F);
  // 90° about (1, 1, 0): the proportional part has norm k_d · limit, along −δθ.
  const math::Vec3f axis = math::Vec3f(1, 1, 0).normalized();
  const math::Quatf big = math::from_axis_angle<float>(axis, 1.5708F);
  const math::Vec3f zero = math::Vec3f::Zero();
  const PointingOutput o = pointing_step(lim, input(big, zero, b), ref);
  EXPECT_NEAR(o.tau_des_B.norm(), lim.kd * lim.rate_limit_rad_s, 1e-3F * lim.kd * lim.rate_limit_rad_s);
  EXPECT_NEAR(o.tau_des_B.normalized().dot(-axis), 1.0F, 1e-5F);
  // The plain PD at 90°: k_p |2 sin 45°| = 1.41 k_p, 5.4 × larger.
  EXPECT_GT(pointing_step(plain, input(big, zero, b), ref).tau_des_B.norm(), 5.0F * o.tau_des_B.norm());
  PointingConfig neg = lim;
  neg.rate_limit_rad_s = -1.0F;
  EXPECT_EQ(validate(neg), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::control::pointing

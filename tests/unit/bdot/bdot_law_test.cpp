// Control law m_B = −gain·Ḃ_B (+ magnet term), seed 001 Eq. 7.1–7.11, gain schedules, limits,
// and the meaning of the m_pm term of Eq. 7.2 checked numerically.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::kDeg;
using testsim::Quatd;
using testsim::Vec3d;

TEST(Law, SeedGainOnRamp) {
  // x = x0 + r t: Ḃ -> r·w_c T_s/(1 − a) (ZOH gain), m = −6000e-6·Ḃ (C_d in A m² s/uT).
  Bdot<float> c;
  ASSERT_EQ(c.configure(BdotConfig<float>::seed()), Status::Ok);
  const double r[3] = {0.5, -0.3, 0.2};  // [uT/s]
  BdotOutput<float> o{};
  for (int k = 0; k < 300; ++k) {
    MagSample<float> s;
    for (int i = 0; i < 3; ++i) s.b_B_uT[i] = static_cast<float>(20.0 - 10 * i + r[i] * 0.1 * k);
    s.valid = true;
    o = c.step(s, static_cast<TimeUs>(k) * 100000U);
  }
  const double g = 0.07 / (1 - std::exp(-0.07));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(o.b_dot_B.value[i], r[i] * g, 1e-4);
    EXPECT_NEAR(o.m_B.value[i], -6000e-6 * r[i] * g, 1e-6);  // seed §7.3 C_d = 6000
  }
  EXPECT_EQ(o.saturated_axes, 0);
}

TEST(Law, DissipatesRotationEnergy) {
  // Spin in a fixed field: coil torque (m × B)·ω = m·(B × ω) = m·Ḃ <= 0 (Eq. 7.11) at every
  // step once the filter has settled (its lag at 5 deg/s is atan(0.087/0.7) = 7°).
  for (int sched = 0; sched < 2; ++sched) {
    Bdot<float> c;
    ASSERT_EQ(c.configure(sched ? BdotConfig<float>::designed() : BdotConfig<float>::seed()), Status::Ok);
    Quatd q{};
    const Vec3d b_N(20, -15, 30);  // [uT]
    const Vec3d w = Vec3d(1, 2, -1).normalized() * 5 * kDeg;
    int checked = 0;
    for (int k = 0; k < 600; ++k) {
      const Vec3d b_B = math::rotate(q, b_N);
      MagSample<float> s{{static_cast<float>(b_B.x()), static_cast<float>(b_B.y()), static_cast<float>(b_B.z())}, true};
      const auto o = c.step(s, static_cast<TimeUs>(k) * 100000U);
      const Vec3d m(o.m_B.value.x, o.m_B.value.y, o.m_B.value.z);
      if (k > 60) {
        ASSERT_LT(m.cross(b_B * 1e-6).dot(w), 0.0) << k;
        ++checked;
      }
      q = math::propagate(q, w, 0.1);
    }
    EXPECT_GT(checked, 500);
  }
}

TEST(Law, InverseB2ScheduleAndFloor) {
  Bdot<QB> c;
  const auto cfg = BdotConfig<QB>::designed();
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  const double k = cfg.k_sched.to_double();
  // Avanzini–Giulietti k = 2n(1 + sin ξ_m) J_min with n(630 km), ξ_m = 98°, J_min = 0.0017.
  EXPECT_NEAR(k, 2 * testsim::mean_motion() * (1 + std::sin(98 * kDeg)) * 0.0017 * 1e6, 1e-3);
  for (double bmag : {30.0, 8.0}) {
    BdotOutput<QB> o{};
    for (int j = 0; j < 5; ++j) {
      const double x = bmag + 0.001 * j;
      o = c.step({{QB::from_double(x * 0.6), QB::from_double(x * 0.8), QB::from_int(0)}, true},
                 static_cast<TimeUs>(j + (bmag < 10 ? 100 : 0)) * 100000U);
    }
    const double xl = bmag + 0.004;  // last sample's |B|
    const double b2 = std::max(xl * xl, 100.0);  // |B| floor 10 uT
    EXPECT_NEAR(o.gain.to_double(), k / b2, 1e-4 * k / b2) << bmag;
  }
}

TEST(Law, PerAxisClipAtCoilLimit) {
  Bdot<float> c;
  ASSERT_EQ(c.configure(BdotConfig<float>::seed()), Status::Ok);
  BdotOutput<float> o{};
  for (int k = 0; k < 10; ++k) {  // 50 uT/s on x, 0.1 uT/s on y
    o = c.step({{5.0f * k, 20.0f + 0.01f * k, 30.0f}, true}, static_cast<TimeUs>(k) * 100000U);
  }
  const float lim = BdotConfig<float>::seed().m_max_B.x;
  EXPECT_EQ(o.m_B.value.x, -lim);
  EXPECT_EQ(o.saturated_axes, 0b001);
  EXPECT_LT(std::fabs(o.m_B.value.y), lim);
}

// ---- the m_pm term of Eq. 7.2 ----

struct PmRun {
  double e0 = 0, e_end = 0, e_max_rise = 0, angle_end_deg = 0;
};

// Fixed field, magnet m_pm_B = (0, 0, −0.003) A m² physically present. coil_extra is added to
// the controller's command (to test the literal "+m_pm on the coils" reading).
PmRun run_pm(PmTerm term, double coil_extra_sign, const Vec3d& w0_deg) {
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  cfg.pm_term = term;
  cfg.stuck_samples = 0;
  Bdot<float> c;
  PmRun r;
  if (c.configure(cfg) != Status::Ok) return r;
  testsim::Body body;
  body.w_B = w0_deg * kDeg;
  const Vec3d m_pm(0, 0, -0.003), b_N_T(25e-6, 0, 20e-6);
  auto energy = [&](const Vec3d& b_B) {  // Eq. 7.7: E_kin + |m||B|(1 − cos θ)
    return body.kinetic() + m_pm.norm() * b_B.norm() - m_pm.dot(b_B);
  };
  double e_prev = 0;
  for (int k = 0; k < 60000; ++k) {
    const Vec3d b_B = math::rotate(body.q_BN, b_N_T);
    const double e = energy(b_B);
    if (k == 0) r.e0 = e;
    if (k > 50) r.e_max_rise = std::max(r.e_max_rise, e - e_prev);
    e_prev = e;
    MagSample<float> s{{static_cast<float>(b_B.x() * 1e6), static_cast<float>(b_B.y() * 1e6),
                        static_cast<float>(b_B.z() * 1e6)}, true};
    const auto o = c.step(s, static_cast<TimeUs>(k) * 100000U);
    const Vec3d m_coil = Vec3d(o.m_B.value.x, o.m_B.value.y, o.m_B.value.z) + coil_extra_sign * m_pm;
    body.step((m_coil + m_pm).cross(b_B), 0.1);  // torque of coils and magnet (Eq. 3.4, 3.9)
    r.e_end = e;
    r.angle_end_deg = std::acos(m_pm.dot(b_B) / (m_pm.norm() * b_B.norm())) / kDeg;
  }
  return r;
}

TEST(PermanentMagnet, Eq72IsTheTotalDipole_CoilsCommandMinusCdBdot) {
  // Reading used by the seed's proof (Eq. 7.10–7.11): total dipole = −C_d Ḃ + m_pm, i.e. the
  // coils command −C_d Ḃ. Energy (Eq. 7.7) decays and the magnet aligns with B (compass,
  // §7.1 / Fig. 7.5 graph 3: −z along B).
  // All torques are ⟂ B, so in a fixed field the momentum along B is conserved: start with
  // J ω ⟂ B (25, 0, 20) uT so that all the energy can be dissipated.
  const PmRun r = run_pm(PmTerm::kNone, 0.0, Vec3d(1.0, -0.7, -0.0017 * 25 / (0.0022 * 20)));
  EXPECT_LT(r.e_end, 0.02 * r.e0);
  EXPECT_LT(r.angle_end_deg, 10.0);
  EXPECT_LT(r.e_max_rise, 1e-3 * r.e0);  // non-increasing up to filter/sampling effects
}

TEST(PermanentMagnet, CompensateCancelsTheMagnet) {
  // kCompensate: coils −C_d Ḃ − m_pm, total −C_d Ḃ: no compass torque. From rest at 128.7°
  // between m_pm and B the body stays put; with kNone the magnet swings it into alignment.
  const PmRun r = run_pm(PmTerm::kCompensate, 0.0, Vec3d(0, 0, 0));
  const PmRun n = run_pm(PmTerm::kNone, 0.0, Vec3d(0, 0, 0));
  EXPECT_NEAR(r.angle_end_deg, std::acos(-20.0 / std::hypot(25.0, 20.0)) / kDeg, 0.5);
  EXPECT_LT(n.angle_end_deg, 10.0);
  // Exactly cancelled: with a constant field the command is −m_pm.
  Bdot<float> c;
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  cfg.pm_term = PmTerm::kCompensate;
  cfg.stuck_samples = 0;
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  BdotOutput<float> o{};
  for (int k = 0; k < 5; ++k) o = c.step({{20, 5, 30}, true}, static_cast<TimeUs>(k) * 100000U);
  EXPECT_EQ(o.m_B.value.z, 0.003f);
  EXPECT_EQ(o.m_B.value.x, 0.0f);
}

TEST(PermanentMagnet, LiteralPlusMpmOnTheCoilsBreaksTheLyapunovArgument) {
  // If the coils commanded −C_d Ḃ + m_pm on top of the physical magnet, the derivative of
  // Eq. 7.7 would be −C_d|Ḃ|² + m_pm·Ḃ (Eq. 7.11 loses its cancellation): positive for slow
  // rates. Exact Ḃ = B × ω (Eq. 7.4) on random slow states:
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3d m_pm(0, 0, -0.003);
  int positive = 0;
  for (int k = 0; k < 1000; ++k) {
    const Vec3d b = Vec3d(u(rng), u(rng), u(rng)).normalized() * 30e-6;
    const Vec3d w = Vec3d(u(rng), u(rng), u(rng)) * 0.005;  // < 0.5 deg/s
    const Vec3d bd = b.cross(w);
    const double e_dot_literal = -6000 * bd.squaredNorm() + m_pm.dot(bd);
    const double e_dot_total = -6000 * bd.squaredNorm();
    EXPECT_LE(e_dot_total, 0.0);
    positive += e_dot_literal > 0 ? 1 : 0;
  }
  EXPECT_GT(positive, 100);
}

}  // namespace
}  // namespace adcs::control::bdot

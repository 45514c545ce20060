// Disturbance torques against hand-computed values (seed 001 §2.5, App. D).
#include <gtest/gtest.h>

#include "host_sim/truth/disturbances.hpp"

namespace adcs::sim {
namespace {

using math::Mat3d;
using math::Quatd;
using math::Vec3d;

constexpr double kR630 = 6378137.0 + 630e3;  // [m] 630 km circular orbit radius

TEST(GravityGradient, HandValueAt45DegreesEqualsAppD2WorstCase) {
  // 3μ/r³ = 3 · 3.986004418e14 / 7008137³ = 3.47417e-6 s⁻²; r̂ = (1,1,0)/√2 in the principal
  // frame of diag(0.0017, 0.0022, 0.0022): r̂ × J r̂ = (0, 0, (0.0022 − 0.0017)/2).
  // τz = 3.47417e-6 · 2.5e-4 = 0.868543 nN m (App. D.2 worst case: 0.87 nN m).
  const Mat3d J = Vec3d(0.0017, 0.0022, 0.0022).asDiagonal();
  const Vec3d t = gravity_gradient_torque(J, kR630 * Vec3d(1.0, 1.0, 0.0).normalized());
  EXPECT_NEAR(t.z(), 0.8685429e-9, 1e-15);
  EXPECT_NEAR(t.head<2>().norm(), 0.0, 1e-24);
  EXPECT_NEAR(t.norm(), 0.87e-9, 0.01e-9);
}

TEST(GravityGradient, ZeroAlongPrincipalAxesAndEvenInDirection) {
  const Mat3d J = Vec3d(0.0017, 0.0022, 0.0021).asDiagonal();
  EXPECT_NEAR(gravity_gradient_torque(J, kR630 * Vec3d::UnitY()).norm(), 0.0, 1e-25);
  const Vec3d r = kR630 * Vec3d(0.3, -0.5, 0.8).normalized();
  EXPECT_NEAR((gravity_gradient_torque(J, r) - gravity_gradient_torque(J, -r)).norm(), 0.0, 1e-24);
}

TEST(Drag, HeadOnFaceHandValue) {
  // Flow along +x_B at 7500 m/s, ρ = 5e-14 kg/m³, C_a = 2: q = ½·2·5e-14·7500² = 2.8125e-6 N/m².
  // Only the +x face (A = 0.011 m²) faces the flow: F = −q A x̂ = −3.09375e-8 N x̂ at
  // cop = g + (0.05, 0, 0), g = (0.93, 1.09, 12.02) mm: τ = cop × F = (0, −g_z qA, g_y qA)
  // = (0, −3.7186875e-10, 3.3721875e-11) N m.
  const SpacecraftConfig c = seed_e4_config();
  const Vec3d t = drag_torque(c.faces, 2.0, 5e-14, Vec3d(7500.0, 0.0, 0.0));
  EXPECT_NEAR(t.x(), 0.0, 1e-24);
  EXPECT_NEAR(t.y(), -3.7186875e-10, 1e-18);
  EXPECT_NEAR(t.z(), 3.3721875e-11, 1e-18);
}

TEST(Drag, BoxEqualsSeedPlateModelEq213) {
  // For a box every face has A_i · d_i = V/2, so the per-face sum equals the seed's plate model
  // τ = r_scp × F_as with A_sat the projected area (Eq. 2.13, 2.14, App. D.1).
  const SpacecraftConfig c = seed_e4_config();
  const Vec3d r_scp = 0.5 * c.size_S - c.com_S;
  for (const Vec3d& dir : {Vec3d(1, 2, 3), Vec3d(-0.3, 0.1, -2), Vec3d(0.7, -0.7, 0.1)}) {
    const Vec3d v = 7560.0 * dir.normalized();
    double a_proj = 0.0;
    for (const Face& f : c.faces) a_proj += f.area * std::max(0.0, f.normal_B.dot(v.normalized()));
    const Vec3d f_as = -0.5 * 2.0 * 1.454e-13 * v.squaredNorm() * v.normalized() * a_proj;
    EXPECT_NEAR((drag_torque(c.faces, 2.0, 1.454e-13, v) - r_scp.cross(f_as)).norm(), 0.0, 1e-20);
  }
}

TEST(Drag, AppD3WorstCaseIsReproduced) {
  // App. D.3: C_a = 2, ρ = 1.454e-13, |v| = 7.56 km/s, worst case over directions 1.65 nN m
  // (the seed iterates on a coarse grid; the maximum of this model on a 1° grid is 1.77 nN m, +7 %).
  const SpacecraftConfig c = seed_e4_config();
  double best = 0.0;
  for (int i = 0; i <= 180; ++i) {
    for (int j = 0; j < 360; j += 2) {
      const double th = math::deg2rad(1.0 * i), ph = math::deg2rad(1.0 * j);
      const Vec3d v = 7560.0 * Vec3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      best = std::max(best, drag_torque(c.faces, 2.0, 1.454e-13, v).norm());
    }
  }
  EXPECT_NEAR(best, 1.65e-9, 0.15e-9);
}

TEST(Drag, NoFlowNoTorque) {
  const SpacecraftConfig c = seed_e4_config();
  EXPECT_EQ(drag_torque(c.faces, 2.0, 5e-14, Vec3d::Zero()).norm(), 0.0);
  EXPECT_EQ(drag_torque(c.faces, 2.0, 0.0, Vec3d(7500, 0, 0)).norm(), 0.0);
}

TEST(Drag, CorotatingAtmosphereHandValue) {
  // ω_E ẑ × r for r = 7e6 m x̂: 7.292115e-5 · 7e6 = 510.448 m/s along ŷ.
  const Vec3d v = atmosphere_relative_velocity_N(Vec3d(7e6, 0, 0), Vec3d(0, 7500, 0), true);
  EXPECT_NEAR(v.y(), 7500.0 - 510.44805, 1e-6);
  EXPECT_EQ(atmosphere_relative_velocity_N(Vec3d(7e6, 0, 0), Vec3d(0, 7500, 0), false).y(), 7500.0);
}

TEST(Radiation, PressureAtOneAuIsAppD4Value) {
  EXPECT_NEAR(solar_pressure(kAstronomicalUnit), 4.5565e-6, 0.0001e-6);  // App. D.4
  EXPECT_NEAR(solar_pressure(2.0 * kAstronomicalUnit), 4.5565e-6 / 4.0, 0.0001e-6);
}

FaceSet single_face(double c_spec, double c_diff) {
  FaceSet f{};  // all areas zero
  f[0].normal_B = Vec3d::UnitZ();
  f[0].area = 0.01;
  f[0].cop_B = Vec3d(0.0, 0.02, 0.0);
  f[0].c_specular = c_spec;
  f[0].c_diffuse = c_diff;
  return f;
}

TEST(Radiation, OpticalObliqueHandValue) {
  // Sun 60° from the normal, ŝ = (sin 60°, 0, cos 60°), P = 4.5565e-6, A = 0.01, C_rs = C_rd = 0.3:
  // F = −P A cos θ [(1 − C_rs) ŝ + 2 (C_rs cos θ + C_rd/3) n̂]
  //   = (−1.3811157e-8, 0, −1.9365125e-8) N; τ = (0, 0.02, 0) × F = (0.02 Fz, 0, −0.02 Fx).
  const Vec3d s(std::sin(math::deg2rad(60.0)), 0.0, 0.5);
  const Vec3d t = srp_torque_optical(single_face(0.3, 0.3), s, 4.5565e-6, 1.0);
  EXPECT_NEAR(t.x(), 0.02 * -1.9365125e-8, 1e-18);
  EXPECT_NEAR(t.y(), 0.0, 1e-24);
  EXPECT_NEAR(t.z(), -0.02 * -1.381115663e-8, 1e-18);
}

TEST(Radiation, FaceOnOpticalEqualsCrkEq221) {
  // Seed Eq. (2.21): face-on, C_rk = 1 + C_rs + (2/3) C_rd. C_rs = 0.3, C_rd = 0.3 → 1.5.
  const Vec3d s = Vec3d::UnitZ();
  const Vec3d t_opt = srp_torque_optical(single_face(0.3, 0.3), s, 4.5565e-6, 1.0);
  const Vec3d t_crk = srp_torque_crk(single_face(0.0, 0.0), 1.5, s, 4.5565e-6, 1.0);
  EXPECT_NEAR((t_opt - t_crk).norm(), 0.0, 1e-22);
  // Hand value: F = −1.5 · 4.5565e-6 · 0.01 ẑ = −6.83475e-8 N ẑ, τx = 0.02 · Fz.
  EXPECT_NEAR(t_crk.x(), -1.36695e-9, 1e-18);
}

TEST(Radiation, IlluminationScalesAndBackFacesIgnored) {
  const Vec3d s = Vec3d(0.2, 0.1, 1.0).normalized();
  const FaceSet f = single_face(0.3, 0.3);
  const Vec3d full = srp_torque_optical(f, s, 4.5565e-6, 1.0);
  EXPECT_NEAR((srp_torque_optical(f, s, 4.5565e-6, 0.25) - 0.25 * full).norm(), 0.0, 1e-24);
  EXPECT_EQ(srp_torque_optical(f, -s, 4.5565e-6, 1.0).norm(), 0.0);
  EXPECT_EQ(srp_torque_crk(f, 1.5, -s, 4.5565e-6, 1.0).norm(), 0.0);
}

TEST(Radiation, AppD4WorstCaseIsReproduced) {
  // App. D.4: C_rk = 1.5, P = 4.5565e-6, worst case over Sun directions 1.36 nN m (grid).
  // This model's maximum on a 1° grid is 1.45 nN m (+7 %); the seed's own E.4 run found
  // 1.43 nN m, above its D.4 "worst case", so D.4 undershoots.
  const SpacecraftConfig c = seed_e4_config();
  double best = 0.0;
  for (int i = 0; i <= 180; ++i) {
    for (int j = 0; j < 360; j += 2) {
      const double th = math::deg2rad(1.0 * i), ph = math::deg2rad(1.0 * j);
      const Vec3d s(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      best = std::max(best, srp_torque_crk(c.faces, 1.5, s, 4.5565e-6, 1.0).norm());
    }
  }
  EXPECT_NEAR(best, 1.36e-9, 0.12e-9);
}

TEST(Magnetic, HandValueAndAppD5WorstCase) {
  // m = −0.003 ẑ, b = 48 µT x̂: m × b = (0, −0.003 · 48e-6, 0) = (0, −1.44e-7, 0) N m.
  const Vec3d t = magnetic_torque(Vec3d(0, 0, -0.003), Vec3d(48e-6, 0, 0));
  EXPECT_NEAR(t.y(), -1.44e-7, 1e-20);
  EXPECT_NEAR(t.x(), 0.0, 1e-24);
  // App. D.5: 0.001 A m² ⊥ 48 000 nT → 48 nN m.
  EXPECT_NEAR(magnetic_torque(Vec3d(0.001, 0, 0), Vec3d(0, 48e-6, 0)).norm(), 48e-9, 1e-20);
}

TEST(DisturbanceTorques, InputsAreRotatedIntoB) {
  // B = N turned +90° about z: x_N has B components (0, −1, 0) (quaternion.hpp convention).
  const SpacecraftConfig c = seed_e4_config();
  const Quatd q_BN = math::from_axis_angle<double>(Vec3d::UnitZ(), math::deg2rad(90.0));
  Environment env;
  env.r_N = Vec3d(kR630, 0, 0);
  env.v_N = Vec3d(0, 7500, 0);
  env.b_N = Vec3d(20e-6, 0, -30e-6);
  env.sun_N = Vec3d(0, 0, 1);
  env.density = 5e-14;
  env.illumination = 1.0;
  const DisturbanceTorques d = disturbance_torques(c, q_BN, env);
  const Mat3d dcm = math::to_dcm(q_BN);
  EXPECT_NEAR((d.gravity_gradient_B - gravity_gradient_torque(c.inertia_B, Vec3d(0, -kR630, 0))).norm(), 0, 1e-24);
  EXPECT_NEAR((d.drag_B - drag_torque(c.faces, 2.0, 5e-14, Vec3d(7500, 0, 0))).norm(), 0, 1e-22);
  EXPECT_NEAR((d.magnetic_B - magnetic_torque(c.fixed_dipole_B(), dcm * env.b_N)).norm(), 0, 1e-24);
  EXPECT_NEAR((d.radiation_B - srp_torque_crk(c.faces, 1.5, Vec3d::UnitZ(), solar_pressure(kAstronomicalUnit), 1.0)).norm(),
              0, 1e-24);
  EXPECT_NEAR((d.total_B() - (d.gravity_gradient_B + d.drag_B + d.radiation_B + d.magnetic_B)).norm(), 0, 1e-24);
  env.illumination = 0.0;
  EXPECT_EQ(disturbance_torques(c, q_BN, env).radiation_B.norm(), 0.0);
}

}  // namespace
}  // namespace adcs::sim

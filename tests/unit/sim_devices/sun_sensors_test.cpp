// Photodiodes, tilted cells, panels and face temperatures (seed 000 §3.8, §3.9, §5.4;
// seed 001 Table 3.4; seed 002 Eq. 1–2).
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/sun_sensors.hpp"
#include "stats.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;
using test::kSamples;
using test::Stats;

DeviceTruth sun_along(const Vec3d& s, double irradiance = 1367.0) {
  DeviceTruth t;
  t.sHat_B = s.normalized();
  t.sun_irradiance = irradiance;
  return t;
}

TEST(SunSensors, TiltedCellTable7CurrentsAndCutoff) {
  CurrentSensorParams p = SunSensorParams{}.cell;
  p.i_dark_A = 0.0;
  const Vec3d n = Vec3d::UnitX();
  // seed 000 Table 7: 121.4 mA at 0°, 10.6 mA at 85°, at E_cal and T_ref
  EXPECT_NEAR(sensor_current(p, n, sun_along(n), 28.0), 121.4e-3, 1e-12);
  const double a85 = math::deg2rad(85.0) - 1e-9;
  EXPECT_NEAR(sensor_current(p, n, sun_along(Vec3d(std::cos(a85), std::sin(a85), 0)), 28.0), 10.6e-3, 0.05e-3);
  const double a86 = math::deg2rad(86.0);
  EXPECT_EQ(sensor_current(p, n, sun_along(Vec3d(std::cos(a86), std::sin(a86), 0)), 28.0), 0.0);
  // temperature gradient (Table 3 scaled by area 7.24/26.31 cm²)
  EXPECT_NEAR(sensor_current(p, n, sun_along(n), 38.0) - 121.4e-3, 10 * 0.28e-3 * 7.24 / 26.31, 1e-12);
  // eclipse: zero irradiance
  EXPECT_EQ(sensor_current(p, n, sun_along(n, 0.0), 28.0), 0.0);
}

TEST(SunSensors, TiltedNormalsAreSeed000Layout) {
  const auto n = tilted_cell_normals(math::deg2rad(11.0));
  for (int k = 0; k < kTiltedCells; ++k) {
    EXPECT_NEAR(n[k].norm(), 1.0, 1e-15);
    EXPECT_NEAR(n[k].dot(face_normal(tilted_cell_face(k))), std::cos(math::deg2rad(11.0)), 1e-15) << k;
  }
  EXPECT_NEAR(n[0].z(), std::sin(math::deg2rad(11.0)), 1e-15);   // n1 = [cos i, 0, sin i]
  EXPECT_NEAR(n[11].y(), -std::sin(math::deg2rad(11.0)), 1e-15); // n12 = [0, −sin i, −cos i]
}

TEST(SunSensors, AlbedoAddsOnTheFacingSide) {
  CurrentSensorParams p = SunSensorParams{}.photodiode;
  DeviceTruth t = sun_along(Vec3d::UnitX(), 0.0);  // eclipse of the Sun, albedo only
  t.albedo_B = Vec3d(0, 0, -400.0);                // Earth below (−z), 400 W/m²
  EXPECT_NEAR(sensor_current(p, -Vec3d::UnitZ(), t, 28.0), 170e-6 * 400.0 / 1361.0 + 1.7e-6, 1e-15);
  EXPECT_NEAR(sensor_current(p, Vec3d::UnitZ(), t, 28.0), 1.7e-6, 1e-18);  // dark current only
}

TEST(SunSensors, PhotodiodeNoiseStatistics) {
  SunSensorParams sp;
  SunSensors s(sp, Rng(11));
  const Vec3d sun(1, 1, 0);
  s.update_truth(sun_along(sun, 1361.0));
  // Face temperature stays at the initial 20 °C (first update only sets the time).
  const double expect = sensor_current(sp.photodiode, Vec3d::UnitX(), sun_along(sun, 1361.0), 20.0);
  Stats st;
  for (int k = 0; k < kSamples; ++k) st.add(s.photodiode_current_A(0));
  EXPECT_NEAR(st.mean(), expect, 0.05 * sp.photodiode.sigma_A);
  EXPECT_NEAR(st.stddev(), sp.photodiode.sigma_A, 0.05 * sp.photodiode.sigma_A);
  EXPECT_NEAR(expect, 170e-6 * std::cos(math::deg2rad(45.0)) * (1 + 0.28 / 441.1 * (20 - 28)) + 1.7e-6, 1e-12);
}

TEST(SunSensors, PanelEq1Eq2) {
  PanelParams p;
  p.v_bus_V = 0.0;  // short circuit: current = I_sc = Eq. 1
  const double c60 = 0.5;
  EXPECT_NEAR(panel_operating_point(p, c60, 28.0).current_A, 0.4411 * 0.5, 1e-12);
  p.v_bus_V = 100.0;  // open circuit: voltage = V_oc = Eq. 2
  EXPECT_NEAR(panel_operating_point(p, c60, 28.0).voltage_V, 5.2 + 0.156 * std::log(0.5), 1e-12);
  EXPECT_EQ(panel_operating_point(p, c60, 28.0).current_A, 0.0);
  PanelParams q;  // at the MPP voltage and normal incidence the I–V curve passes through I_mpp
  EXPECT_NEAR(panel_operating_point(q, 1.0, 28.0).current_A, 0.42, 1e-9);
  EXPECT_EQ(panel_operating_point(q, 0.0, 28.0).voltage_V, 0.0);
}

TEST(SunSensors, FaceThermalSunlitAndEclipseEquilibria) {
  FaceThermalParams p;
  FaceThermal th(p);
  DeviceTruth t = sun_along(Vec3d::UnitX(), 1361.0);
  for (int k = 0; k <= 20000; ++k) {  // 20000 s of constant sun
    t.t_s = k;
    th.update(t);
  }
  // Equilibrium of α A E = ε A σ T⁴ + G (T − T_int) solved independently by bisection.
  auto residual = [&](double T, double q) {
    return q - p.emissivity * p.area_m2 * 5.670374419e-8 * (T * T * T * T - 256.0) - p.coupling_W_K * (T - p.interior_K);
  };
  auto solve = [&](double q) {
    double lo = 100, hi = 600;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (residual(mid, q) > 0 ? lo : hi) = mid;
    }
    return lo;
  };
  EXPECT_NEAR(th.temperature_K(0), solve(p.absorptivity * p.area_m2 * 1361.0), 0.01);
  EXPECT_NEAR(th.temperature_K(1), solve(0.0), 0.01);  // shaded face
  // Inside the −40..80 °C side-panel range of the Ørsted data quoted by seed 001 §3.5.1.
  EXPECT_GT(th.temperature_C(0), 30.0);
  EXPECT_LT(th.temperature_C(0), 80.0);
  EXPECT_LT(th.temperature_C(1), 10.0);
  EXPECT_GT(th.temperature_C(1), -40.0);
}

}  // namespace
}  // namespace adcs::sim

// Seed 001 App. E.4: uncontrolled satellite starting at rest, 10 orbits with disturbances.
// Maxima of the four disturbance torques against the seed's values (band 50–110 %) and the
// slow tumbling. Environment: analytic_environment.hpp (circular 630 km × 97.93° orbit,
// IGRF-13 tilted dipole, Sun of 17 Nov 2009 fixed in N, cylindrical shadow, ρ = 5e-14).
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/truth/disturbances.hpp"
#include "host_sim/truth/rigid_body.hpp"
#include "tests/unit/host_sim/analytic_environment.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

struct E4Result {
  double gg = 0, drag = 0, radiation = 0, magnetic = 0;  // [N m] maxima
  double rate = 0;        // [rad/s] max |ω|
  double b_max = 0;       // [T] max |B| along the orbit
  double turned = 0;      // [rad] max angle from the initial attitude
  double period = 0;      // [s]
};

test::CircularOrbit e4_orbit() {
  test::CircularOrbit o;
  o.a = kEarthRadius + seed001::kAltitudeE4;
  o.inclination = math::deg2rad(seed001::kInclinationE4_deg);
  o.raan = math::deg2rad(seed001::kRaanE4_deg);
  return o;
}

// dt = 1 s: the torques vary on the orbit time-scale and |ω| < 1 deg/s, so 1 s resolves
// the maxima (0.1 s changes them by < 1 %) and keeps the sanitiser run short.
E4Result run_e4(bool disturbances_on, double dt = 1.0) {
  const SpacecraftConfig cfg = seed_e4_config();
  const test::CircularOrbit orbit = e4_orbit();
  const Inertia inertia(cfg.inertia_B);
  RigidBodyState s;  // at rest, B = N
  const math::Quatd q0 = s.q_BN;
  E4Result r;
  r.period = orbit.period();
  const long n = std::lround(10.0 * r.period / dt);
  for (long k = 0; k < n; ++k) {
    const Environment env = test::e4_environment(orbit, k * dt, seed001::kDensityE4);
    const DisturbanceTorques d = disturbance_torques(cfg, s.q_BN, env);
    r.gg = std::max(r.gg, d.gravity_gradient_B.norm());
    r.drag = std::max(r.drag, d.drag_B.norm());
    r.radiation = std::max(r.radiation, d.radiation_B.norm());
    r.magnetic = std::max(r.magnetic, d.magnetic_B.norm());
    r.b_max = std::max(r.b_max, env.b_N.norm());
    step(s, inertia, disturbances_on ? d.total_B() : Vec3d::Zero(), dt);
    r.rate = std::max(r.rate, s.omega_BN_B.norm());
    r.turned = std::max(r.turned, math::angle_between(s.q_BN, q0));
  }
  return r;
}

void expect_in_band(const char* what, double value, double seed) {
  EXPECT_GE(value, 0.5 * seed) << what << ": " << value << " N m vs seed " << seed;
  EXPECT_LE(value, 1.1 * seed) << what << ": " << value << " N m vs seed " << seed;
}

// One test for the whole 10-orbit run: ctest starts each test in its own process, and the
// run costs ~3 s under the sanitisers.
TEST(SeedE4, TenOrbitsFromRest) {
  const E4Result r = run_e4(true);
  EXPECT_NEAR(r.period, 5840.0, 5.0);  // "10 orbits" of the ~5840 s AAUSAT-II orbit

  // §4.5 / Fig. E.5: 18 000 … 48 000 nT at 630 km (IGRF). The centred dipole reaches
  // 2·|g1|·(a/r)³ = 44 790 nT on its axis — about 7 % below the seed's maximum (documented).
  EXPECT_GT(r.b_max, 43000e-9);
  EXPECT_LT(r.b_max, 44800e-9);

  // App. E.4 maxima over the 10 orbits, band 50–110 %.
  expect_in_band("gravity gradient", r.gg, seed001::kMaxGravityGradientE4);
  expect_in_band("residual dipole", r.magnetic, seed001::kMaxResidualDipoleE4);
  expect_in_band("drag", r.drag, seed001::kMaxDragE4);
  expect_in_band("radiation", r.radiation, seed001::kMaxRadiationE4);

  // E.4: starting at rest the rate "varies slightly" and the attitude wanders over ±180°.
  // Bound: the residual dipole is a compass needle; from rest its swing reaches at most
  // ω = √(4 m |B|max / I_min) = √(4 · 0.001 · 44.8e-6 / 0.0017) = 0.59 deg/s in a static field,
  // plus twice the orbital rate 2n = 0.12 deg/s for the turning field direction: 0.71 deg/s.
  const double bound = std::sqrt(4.0 * seed001::kResidualDipole * r.b_max / 0.0017) +
                       2.0 * 2.0 * math::kPi<double> / r.period;
  EXPECT_LT(r.rate, bound) << "max rate " << math::rad2deg(r.rate) << " deg/s";
  EXPECT_GT(math::rad2deg(r.rate), 0.1);     // it does tumble ...
  EXPECT_GT(math::rad2deg(r.turned), 90.0);  // ... through large angles
}

TEST(SeedE4NoDisturbances, AttitudeDoesNotChange) {
  // E.4: "If the disturbances are removed, the attitude does not change during all 10 orbits."
  const E4Result r = run_e4(false, 10.0);
  EXPECT_EQ(r.rate, 0.0);
  EXPECT_EQ(r.turned, 0.0);
}

}  // namespace
}  // namespace adcs::sim

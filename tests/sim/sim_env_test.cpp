// Environment of the simulator (host_sim/env): albedo grid vs an independent quadrature of
// seed 001 Eq. (4.5) for uniform ρ, J2 orbit vs SGP4, field/Sun/eclipse sanity on the
// AAUSAT-II orbit.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/env/albedo.hpp"
#include "host_sim/env/environment_model.hpp"
#include "host_sim/env/orbit.hpp"

namespace {

using adcs::math::Vec3d;
constexpr double kR = 6378137.0;
const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

/// Eq. (4.5) integrated over the visible cap for a spacecraft above the sub-solar point: the
/// problem is axially symmetric, dA = 2π R² sin γ dγ, cos θ_sun = cos γ,
/// cos θ_sat = (r cos γ − R)/d, d² = r² + R² − 2 r R cos γ. Simpson, 20000 intervals.
/// nadir = true weights each cell by the cosine between its direction and nadir,
/// (r − R cos γ)/d: the norm of the vector sum Σ E_c ĝ_c.
double subsolar_albedo(double r, double rho, double e0, bool nadir = false) {
  const double gmax = std::acos(kR / r);
  const int n = 20000;
  auto f = [&](double g) {
    const double d2 = r * r + kR * kR - 2 * r * kR * std::cos(g);
    const double cs = (r * std::cos(g) - kR) / std::sqrt(d2);
    const double w = nadir ? (r - kR * std::cos(g)) / std::sqrt(d2) : 1.0;
    return w * rho * e0 * std::cos(g) * cs / (M_PI * d2) * 2 * M_PI * kR * kR * std::sin(g);
  };
  double s = f(0) + f(gmax);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(gmax * i / n);
  return s * gmax / (3 * n);
}

TEST(SimEnv, AlbedoMatchesQuadratureAboveTheSubsolarPoint) {
  const double r = kR + 630e3;
  const double ref = subsolar_albedo(r, 0.3, 1367.0);
  const double ref_nadir = subsolar_albedo(r, 0.3, 1367.0, true);
  // a nadir plate receives less than from an infinite lit plane (ρ E0) and more than the
  // far-field Lambert-sphere value (2/3) ρ E0 (R/r)²
  EXPECT_LT(ref_nadir, 0.3 * 1367.0);
  EXPECT_GT(ref_nadir, 2.0 / 3.0 * 0.3 * 1367.0 * (kR / r) * (kR / r));
  // sub-solar point off the grid's symmetry lines
  const Vec3d s = Vec3d(0.3, 0.5, 0.2).normalized();
  const adcs::sim::AlbedoModel coarse(36, 72, 0.3, 1367.0, kR), fine(180, 288, 0.3, 1367.0, kR);
  const auto c = coarse.evaluate(r * s, s), f = fine.evaluate(r * s, s);
  EXPECT_NEAR(f.total, ref, 0.005 * ref);
  EXPECT_NEAR(c.total, ref, 0.03 * ref);
  // symmetric cap: the vector sum points at the Earth's centre
  EXPECT_GT(-f.irradiance_E.normalized().dot(s), 0.9999);
  EXPECT_NEAR(f.irradiance_E.norm(), ref_nadir, 0.005 * ref_nadir);
  EXPECT_NEAR(c.irradiance_E.norm(), ref_nadir, 0.03 * ref_nadir);
  std::printf("albedo above sub-solar point at 630 km: sum quadrature %.3f, 1x1.25 deg %.3f, 5x5 deg %.3f W/m^2; "
              "vector quadrature %.3f, grids %.3f, %.3f\n",
              ref, f.total, c.total, ref_nadir, f.irradiance_E.norm(), c.irradiance_E.norm());
}

TEST(SimEnv, AlbedoIsZeroOverTheNightSide) {
  const adcs::sim::AlbedoModel m;
  const Vec3d s = Vec3d::UnitX();
  EXPECT_EQ(m.evaluate(-(kR + 630e3) * s, s).total, 0.0);
  EXPECT_EQ(m.evaluate(-(kR + 630e3) * s, s).cells, 0);
}

TEST(SimEnv, J2OrbitStaysCloseToSgp4OverOneOrbit) {
  const adcs::est::Tle tle = adcs::sim::parse_tle_or_throw(kL1, kL2);
  adcs::sim::Sgp4Orbit sgp4(tle, 0.0);
  adcs::sim::J2Orbit j2(sgp4.at(0.0));
  double max_err = 0.0;
  for (int k = 1; k <= 584; ++k) {
    const double t = 10.0 * k;
    max_err = std::fmax(max_err, (sgp4.at(t).r_N - j2.at(t).r_N).norm());
  }
  // osculating start vs mean-element theory: short-period J2 terms ~10 km, no drag difference
  std::printf("J2 vs SGP4, one orbit: max |dr| = %.2f km\n", max_err * 1e-3);
  EXPECT_LT(max_err, 50e3);
  EXPECT_GT(max_err, 1.0);  // they are different models
}

TEST(SimEnv, FieldSunAndEclipseOnTheAausat2Orbit) {
  adcs::sim::EnvConfig cfg;
  cfg.tle_line1 = kL1;
  cfg.tle_line2 = kL2;
  adcs::sim::EnvironmentModel env(cfg);
  double bmin = 1e9, bmax = 0, lit = 0;
  int n = 0;
  for (double t = 0; t < 5830.0; t += 1.0, ++n) {
    const auto& s = env.evaluate(t);
    const double b = s.env.b_N.norm() * 1e9;
    bmin = std::fmin(bmin, b);
    bmax = std::fmax(bmax, b);
    lit += s.env.illumination;
    EXPECT_NEAR(s.env.sun_N.norm(), 1.0, 1e-12);
    EXPECT_GT(s.env.density, 0.0);
  }
  // seed 001 §4.5.1: ~18 000 .. 48 000 nT at 630 km
  EXPECT_GT(bmin, 15000.0);
  EXPECT_LT(bmax, 52000.0);
  // estimation/sun README: umbra ~1979 s of 5830 s on this orbit
  EXPECT_NEAR(lit / n, 1.0 - 1979.0 / 5830.0, 0.01);
  std::printf("|b| %.0f .. %.0f nT, sunlit fraction %.4f\n", bmin, bmax, lit / n);
}

}  // namespace

// Environment of the simulator (host_sim/env): albedo grid vs an independent quadrature of
// seed 001 Eq. (4.5) for uniform ρ, the cap grid (GridAlbedoModel) vs a closed form and the
// global grid, the seeded reflectivity map, J2 orbit vs SGP4, field/Sun/eclipse sanity on the
// AAUSAT-II orbit.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/device_truth.hpp"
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

/// Closed form of Eq. (4.5) for a nadir-facing plate above the sub-solar point, uniform ρ
/// (derived for this test): with u = cos γ (γ the Earth central angle of a cell), x = R/r,
/// E = 2 ρ E_s R² ∫_x^1 u (r u − R)(r − R u) / d⁴ du, d² = r² + R² − 2 r R u, which gives
///   E = ρ E_s [4x⁴ + 2x³ + 2x − (1 − x²)² ln((1 + x)/(1 − x))] / (8x)
/// (sympy, and a scipy quadrature to 1e-14). Limits: ρ E_s for x → 1 (a lit plane filling the
/// lower half-space) and (2/3) ρ E_s x² for x → 0 (a Lambert sphere at zero phase angle, far
/// field; the uniform-radiance sphere would give the view factor x² instead).
double nadir_plate_closed_form(double r, double rho, double e_s) {
  const double x = kR / r;
  return rho * e_s * (4 * x * x * x * x + 2 * x * x * x + 2 * x - (1 - x * x) * (1 - x * x) * std::log((1 + x) / (1 - x))) /
         (8 * x);
}

TEST(SimEnv, GridAlbedoMatchesTheClosedFormAboveTheSubsolarPoint) {
  adcs::sim::ReflectivityConfig uni;
  uni.uniform = 0.3;
  const adcs::sim::GridAlbedoModel grid(24, 48, uni, kR), fine(96, 192, uni, kR);
  adcs::sim::DeviceTruth t;  // dcm_BN = I: body = N = E here
  for (double h_km : {400.0, 630.0, 1000.0}) {
    const double r = kR + h_km * 1e3;
    const Vec3d s = Vec3d(0.3, 0.5, 0.2).normalized();  // sub-solar = sub-satellite point
    const double ref = nadir_plate_closed_form(r, 0.3, 1361.0);
    adcs::sim::AlbedoResult sum;
    t.albedo_cells = grid.evaluate(r * s, s, adcs::math::Mat3d::Identity(), 1361.0, 0.0, &sum);
    const double e_grid = adcs::sim::albedo_on(t, -s);
    t.albedo_cells = fine.evaluate(r * s, s, adcs::math::Mat3d::Identity(), 1361.0, 0.0);
    const double e_fine = adcs::sim::albedo_on(t, -s);
    std::printf("nadir plate above the sub-solar point at %4.0f km: closed form %.3f, grid 24x48 %.3f (%+.2e), "
                "96x192 %.3f (%+.2e) W/m^2; total %.3f vs quadrature %.3f\n",
                h_km, ref, e_grid, e_grid / ref - 1, e_fine, e_fine / ref - 1, sum.total,
                subsolar_albedo(r, 0.3, 1361.0));
    // midpoint rule: measured +5.1e-3 / +3.4e-3 / +2.3e-3 (1152 cells) and +3.1e-4 / +2.1e-4 /
    // +1.4e-4 (4× finer: 16× smaller, second order) at 400 / 630 / 1000 km
    EXPECT_NEAR(e_grid, ref, 6e-3 * ref);
    EXPECT_NEAR(e_fine, ref, 4e-4 * ref);
    EXPECT_LT(std::fabs(e_fine - ref), std::fabs(e_grid - ref) / 8.0);
    EXPECT_NEAR(sum.total, subsolar_albedo(r, 0.3, 1361.0), 6e-3 * sum.total);
    EXPECT_EQ(sum.cells, 24 * 48);          // the whole visible cap is lit
  }
}

// Off the symmetric case: Sun 60° from the sub-satellite zenith (terminator crosses the cap),
// uniform ρ, grid total against the global 1° × 1.25° AlbedoModel (itself 2e-5 from the
// quadrature above); per-face sums against the same global grid's cells taken one by one.
TEST(SimEnv, GridAlbedoAgreesWithTheGlobalGridAtAnObliqueSun) {
  adcs::sim::ReflectivityConfig uni;
  uni.uniform = 0.3;
  const adcs::sim::GridAlbedoModel grid(24, 48, uni, kR);
  const adcs::sim::AlbedoModel global(180, 288, 0.3, 1361.0, kR);
  const double r = kR + 630e3;
  const Vec3d z = Vec3d(0.1, -0.7, 0.4).normalized();
  const Vec3d e1 = z.cross(Vec3d::UnitZ()).normalized();
  for (double sza_deg : {30.0, 60.0, 80.0}) {
    const double a = sza_deg * M_PI / 180.0;
    const Vec3d s = std::cos(a) * z + std::sin(a) * e1;
    adcs::sim::AlbedoResult sum;
    (void)grid.evaluate(r * z, s, adcs::math::Mat3d::Identity(), 1361.0, 0.0, &sum);
    const double ref = global.evaluate(r * z, s).total;
    std::printf("Sun %2.0f deg from zenith: cap grid total %.3f (%d lit cells), global 1x1.25 deg %.3f W/m^2\n",
                sza_deg, sum.total, sum.cells, ref);
    EXPECT_NEAR(sum.total, ref, 0.01 * ref);
  }
}

TEST(SimEnv, ReflectivityMapIsSeededAndZonal) {
  adcs::sim::ReflectivityConfig c;
  c.seed = 11;
  const adcs::sim::ReflectivityMap m1(c), m1b(c);
  c.seed = 12;
  const adcs::sim::ReflectivityMap m2(c);
  c.variation = 0.0;
  const adcs::sim::ReflectivityMap zonal(c);
  double diff = 0.0, mean = 0.0, wsum = 0.0;
  for (double lat = -85; lat <= 85; lat += 5) {
    for (double lon = -180; lon < 180; lon += 7.5) {
      const double la = lat * M_PI / 180, lo = lon * M_PI / 180;
      const Vec3d v(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la));
      EXPECT_EQ(m1.at(v, 0.3), m1b.at(v, 0.3));
      diff = std::fmax(diff, std::fabs(m1.at(v, 0.3) - m2.at(v, 0.3)));
      mean += m1.at(v, 0.0) * std::cos(la);
      wsum += std::cos(la);
      EXPECT_GE(m1.at(v, 1.0), 0.02);
      EXPECT_LE(m1.at(v, 1.0), 0.95);
    }
  }
  EXPECT_GT(diff, 0.05);  // another seed, other clouds
  // ECSS-E-ST-10-04C Eq. (F-1) without patches: equator a0 − a2/2 = 0.195, poles a0 + a2 ± c1
  EXPECT_NEAR(zonal.at(Vec3d::UnitX(), 1.0), 0.195, 1e-6);
  EXPECT_NEAR(zonal.at(Vec3d::UnitZ(), 1.0), 0.73, 1e-6);
  EXPECT_NEAR(zonal.at(-Vec3d::UnitZ(), 1.0), 0.53, 1e-6);
  EXPECT_NEAR(adcs::sim::ReflectivityMap::season_cos(2444960.5 + 365.25), 1.0, 1e-12);
  std::printf("reflectivity map: area-weighted mean of seed 11 %.3f\n", mean / wsum);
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

// Sun ephemeris against ERFA epv00 (tests/unit/sun/sun_oracle_data.hpp, produced by
// scripts/oracle_sun.py): 50 dates 2000..2030, compared in TEME (N), mean of date and J2000.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/sun/sun.hpp"
#include "tests/unit/sun/sun_oracle_data.hpp"

namespace adcs::est {
namespace {

constexpr double kRad2Deg = 180.0 / 3.14159265358979323846;

double angle_deg(const math::Vec3d& a, const double* b) {
  const math::Vec3d v(b[0], b[1], b[2]);
  return std::atan2(a.cross(v).norm(), a.dot(v)) * kRad2Deg;
}

struct Worst {
  double teme_app = 0, teme_geo = 0, mod_geo = 0, j2000_geo = 0, dist_rel = 0;
};

Worst compare_all() {
  Worst w;
  for (const auto& r : oracle::kSunRows) {
    const JulianDate tt{r.tt1, r.tt2};
    const SunVector n = sun_N(tt), m = sun_mod(tt), j = sun_J2000(tt);
    w.teme_app = std::fmax(w.teme_app, angle_deg(n.sHat, r.teme_app));
    w.teme_geo = std::fmax(w.teme_geo, angle_deg(n.sHat, r.teme));
    w.mod_geo = std::fmax(w.mod_geo, angle_deg(m.sHat, r.mod));
    w.j2000_geo = std::fmax(w.j2000_geo, angle_deg(j.sHat, r.j2000));
    w.dist_rel = std::fmax(w.dist_rel, std::abs(n.dist_km / r.dist_km - 1.0));
  }
  return w;
}

TEST(Sun, WithinTwoHundredthsOfADegreeOfErfaInTeme) {
  const Worst w = compare_all();
  std::printf("sun vs erfa (max over %zu dates): TEME apparent %.4f deg, TEME geometric %.4f deg, "
              "MOD geometric %.4f deg, J2000 geometric %.4f deg, distance %.2e rel\n",
              sizeof(oracle::kSunRows) / sizeof(oracle::kSunRows[0]), w.teme_app, w.teme_geo, w.mod_geo,
              w.j2000_geo, w.dist_rel);
  // Requirement: 0.02 deg in the frame N (TEME), against the apparent direction.
  EXPECT_LT(w.teme_app, 0.02);
  // The geometric direction differs by the 20.5" aberration (0.0057 deg) on top.
  EXPECT_LT(w.teme_geo, 0.02);
  EXPECT_LT(w.mod_geo, 0.02);
  EXPECT_LT(w.j2000_geo, 0.02);
  EXPECT_LT(w.dist_rel, 1e-4);  // ~15 000 km of 1 AU
}

TEST(Sun, FrameMattersAtThisLevel) {
  // Comparing the TEME result with the J2000 oracle would show the precession since 2000
  // (0.35 deg by 2026, ARCHITECTURE.md): the test above is not passing by accident.
  const auto& r = oracle::kSunRows[40];  // a date in the 2020s
  EXPECT_GT(angle_deg(sun_N(JulianDate{r.tt1, r.tt2}).sHat, r.j2000), 0.2);
}

TEST(Sun, EquinoxAndSolsticeSanity) {
  // Near the March 2026 equinox (2026-03-20 14:46 UTC) the Sun is on the equator, at x.
  const SunVector s = sun_mod(JulianDate{2461119.5, (14.0 * 60 + 46 + 1.15) / 1440.0});
  EXPECT_NEAR(std::asin(s.sHat.z()) * kRad2Deg, 0.0, 0.02);
  EXPECT_NEAR(std::atan2(s.sHat.y(), s.sHat.x()) * kRad2Deg, 0.0, 0.05);
  EXPECT_NEAR(s.sHat.norm(), 1.0, 1e-15);
  // Declination at the June 2026 solstice (06-21 08:24 UTC) = +ε = 23.436 deg.
  const SunVector j = sun_mod(JulianDate{2461212.5, (8.0 * 60 + 24 + 1.15) / 1440.0});
  EXPECT_NEAR(std::asin(j.sHat.z()) * kRad2Deg, 23.436, 0.01);
}

}  // namespace
}  // namespace adcs::est

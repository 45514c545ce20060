// Input domain, poles, frame helpers and physical consistency (div B = 0, curl B = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "estimation/frames/geodetic.hpp"
#include "estimation/frames/ned.hpp"
#include "estimation/igrf/igrf_model.hpp"
#include "tests/unit/igrf/igrf_test_util.hpp"

namespace adcs::est {
namespace {

using math::Vec3d;
using test::deg;

TEST(IgrfDomain, DatesOutside1900To2030Rejected) {
  IgrfModel<double, 13> m;
  EXPECT_EQ(m.set_date(1899.999), Status::OutOfRange);
  EXPECT_EQ(m.set_date(2030.001), Status::OutOfRange);
  EXPECT_EQ(m.set_date(std::numeric_limits<double>::quiet_NaN()), Status::OutOfRange);
  EXPECT_FALSE(m.date_set());
  EXPECT_EQ(m.field_ned_nT(7e6, 1.0, 1.0).status(), Status::NotReady);
  EXPECT_EQ(m.set_date(1900.0), Status::Ok);
  EXPECT_EQ(m.set_date(2030.0), Status::Ok);
  EXPECT_EQ(m.set_date(2031.0), Status::OutOfRange);
  EXPECT_EQ(m.decimal_year(), 2030.0);  // failed call keeps the previous date
  IgrfModel<float, 8> f;
  EXPECT_EQ(f.set_date(1899.9f), Status::OutOfRange);
  EXPECT_EQ(f.set_date(2030.1f), Status::OutOfRange);
  EXPECT_EQ(f.set_date(2026.5f), Status::Ok);
}

TEST(IgrfDomain, BadPositionRejected) {
  IgrfModel<float, 10> m;
  ASSERT_EQ(m.set_date(2026.5f), Status::Ok);
  EXPECT_EQ(m.field_ned_nT(0.0f, 1.0f, 1.0f).status(), Status::InvalidArgument);
  EXPECT_EQ(m.field_ned_nT(-7e6f, 1.0f, 1.0f).status(), Status::InvalidArgument);
  EXPECT_EQ(m.field_ned_nT(std::numeric_limits<float>::infinity(), 1.0f, 1.0f).status(),
            Status::InvalidArgument);
  EXPECT_EQ(m.field_ned_nT(7e6f, std::numeric_limits<float>::quiet_NaN(), 1.0f).status(),
            Status::InvalidArgument);
  EXPECT_EQ(m.field_ecef_nT(math::Vec3f::Zero()).status(), Status::InvalidArgument);
}

// At the poles sin(colat) = 0: the values must be finite and equal to the limit from nearby
// colatitudes (continuity, 1e-6 deg (0.1 m) away the field changes by about 1e-3 nT).
TEST(IgrfDomain, PolesFiniteAndContinuous) {
  for (double year : {1900.0, 1965.0, 2026.5, 2030.0}) {
    IgrfModel<double, 13> m;
    IgrfModel<float, 13> f;
    ASSERT_EQ(m.set_date(year), Status::Ok);
    ASSERT_EQ(f.set_date(static_cast<float>(year)), Status::Ok);
    for (double lon : {-150.0, 0.0, 37.0}) {
      const Vec3d n0 = test::ned_at(m, 6378.0, 0.0, lon);
      const Vec3d n1 = test::ned_at(m, 6378.0, 1e-6, lon);
      const Vec3d s0 = test::ned_at(m, 6378.0, 180.0, lon);
      const Vec3d s1 = test::ned_at(m, 6378.0, 180.0 - 1e-6, lon);
      EXPECT_TRUE(n0.allFinite() && s0.allFinite());
      EXPECT_LT((n0 - n1).norm(), 0.01) << year;
      EXPECT_LT((s0 - s1).norm(), 0.01) << year;
      EXPECT_GT(n0.z(), 40000.0);   // field points down near the north (magnetic S) pole
      EXPECT_LT(s0.z(), -40000.0);  // and up near the south pole
      const auto fn = test::ned_at(f, 6378.0, 0.0, lon);
      const auto fs = test::ned_at(f, 6378.0, 180.0, lon);
      EXPECT_TRUE(fn.allFinite() && fs.allFinite());
      EXPECT_LT((fn.cast<double>() - n0).norm(), 1.0);
      EXPECT_LT((fs.cast<double>() - s0).norm(), 1.0);
    }
  }
}

TEST(IgrfDomain, EcefMatchesNedRotatedAndAxisPoint) {
  IgrfModel<double, 13> m;
  ASSERT_EQ(m.set_date(2026.5), Status::Ok);
  const double r = 7008137.0, th = deg(61.0), ph = deg(-123.0);
  const Vec3d r_E(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                  r * std::cos(th));
  const Vec3d b_ned = m.field_ned_nT(r, th, ph).value();
  const Vec3d b_E = m.field_ecef_nT(r_E).value();
  // Independent unit vectors: north = -d r_hat / d theta ... written out by hand.
  const Vec3d north(-std::cos(th) * std::cos(ph), -std::cos(th) * std::sin(ph), std::sin(th));
  const Vec3d east(-std::sin(ph), std::cos(ph), 0.0);
  const Vec3d down = -r_E.normalized();
  EXPECT_NEAR(b_E.dot(north), b_ned.x(), 1e-6);
  EXPECT_NEAR(b_E.dot(east), b_ned.y(), 1e-6);
  EXPECT_NEAR(b_E.dot(down), b_ned.z(), 1e-6);
  // On the spin axis: ECEF result equals the geocentric pole value rotated at lon 0.
  const Vec3d b_pole_E = m.field_ecef_nT(Vec3d(0, 0, r)).value();
  const Vec3d b_pole_ned = m.field_ned_nT(r, 0.0, 0.0).value();
  EXPECT_NEAR(b_pole_E.x(), -b_pole_ned.x(), 1e-6);
  EXPECT_NEAR(b_pole_E.y(), b_pole_ned.y(), 1e-6);
  EXPECT_NEAR(b_pole_E.z(), -b_pole_ned.z(), 1e-6);
}

// Geodetic input: the geodetic NED vector expressed in ECEF through the ellipsoid-normal
// unit vectors must equal the ECEF field at the same point; at the equator geodetic and
// geocentric coincide.
TEST(IgrfDomain, GeodeticConsistentWithEcef) {
  IgrfModel<double, 13> m;
  ASSERT_EQ(m.set_date(2026.5), Status::Ok);
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2 - f);
  for (double lat_deg : {-89.0, -45.0, 0.0, 30.0, 57.0, 90.0}) {
    const double lat = deg(lat_deg), lon = deg(10.0), h = 630e3;
    const double nu = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
    const Vec3d r_E((nu + h) * std::cos(lat) * std::cos(lon), (nu + h) * std::cos(lat) * std::sin(lon),
                    (nu * (1 - e2) + h) * std::sin(lat));
    const Vec3d north(-std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat));
    const Vec3d east(-std::sin(lon), std::cos(lon), 0.0);
    const Vec3d down(-std::cos(lat) * std::cos(lon), -std::cos(lat) * std::sin(lon), -std::sin(lat));
    const Vec3d b_gd = m.field_geodetic_ned_nT(lat, lon, h).value();
    const Vec3d b_E = m.field_ecef_nT(r_E).value();
    EXPECT_NEAR(b_E.dot(north), b_gd.x(), 1e-6) << lat_deg;
    EXPECT_NEAR(b_E.dot(east), b_gd.y(), 1e-6) << lat_deg;
    EXPECT_NEAR(b_E.dot(down), b_gd.z(), 1e-6) << lat_deg;
  }
  const Vec3d eq_gd = m.field_geodetic_ned_nT(0.0, deg(10.0), 0.0).value();
  const Vec3d eq_gc = m.field_ned_nT(a, deg(90.0), deg(10.0)).value();
  EXPECT_NEAR((eq_gd - eq_gc).norm(), 0.0, 1e-6);
}

// Cross-check against the frames module (estimation/frames: ecef_from_geodetic, dcm_EL), an
// implementation written separately from the IGRF module's local WGS-84 helper.
TEST(IgrfDomain, GeodeticAndEcefAgreeWithFramesModule) {
  IgrfModel<double, 13> m;
  ASSERT_EQ(m.set_date(2026.5), Status::Ok);
  for (double lat_deg : {-72.0, -10.0, 45.0, 88.0}) {
    for (double lon_deg : {-170.0, 5.0, 120.0}) {
      const Geodetic<double> g{deg(lat_deg), deg(lon_deg), 630e3};
      const Vec3d r_E = ecef_from_geodetic(g);
      const Vec3d b_E = m.field_ecef_nT(r_E).value();
      const Vec3d b_gd = m.field_geodetic_ned_nT(g.lat, g.lon, g.alt).value();
      EXPECT_LT((dcm_EL(g.lat, g.lon) * b_gd - b_E).norm(), 1e-6) << lat_deg << " " << lon_deg;
      const double lat_gc = std::atan2(r_E.z(), std::hypot(r_E.x(), r_E.y()));
      const Vec3d b_gc = m.field_ned_nT(r_E.norm(), deg(90.0) - lat_gc, g.lon).value();
      EXPECT_LT((dcm_EL(lat_gc, g.lon) * b_gc - b_E).norm(), 1e-6) << lat_deg << " " << lon_deg;
    }
  }
}

// B = -grad V with V harmonic: div B = 0 and curl B = 0. Central differences of the ECEF
// field (step 1 km; truncation error of the difference about 1e-5 nT/m scale, field
// gradients about 3e-2 nT/m at 630 km). A sign error in any of X, Y, Z breaks both.
TEST(IgrfDomain, DivergenceAndCurlFree) {
  IgrfModel<double, 13> m;
  ASSERT_EQ(m.set_date(2026.5), Status::Ok);
  const double hstep = 1000.0;
  for (const Vec3d& p : {Vec3d(4.1e6, -3.3e6, 4.4e6), Vec3d(-6.9e6, 0.9e6, -0.3e6),
                         Vec3d(0.2e6, 0.1e6, 7.0e6)}) {
    double jac[3][3];
    for (int j = 0; j < 3; ++j) {
      Vec3d dp = Vec3d::Zero();
      dp[j] = hstep;
      const Vec3d d = (m.field_ecef_nT(p + dp).value() - m.field_ecef_nT(p - dp).value()) /
                      (2 * hstep);
      for (int i = 0; i < 3; ++i) jac[i][j] = d[i];  // dB_i/dx_j
    }
    const double scale = std::fabs(jac[0][0]) + std::fabs(jac[1][1]) + std::fabs(jac[2][2]);
    EXPECT_GT(scale, 1e-3);
    EXPECT_LT(std::fabs(jac[0][0] + jac[1][1] + jac[2][2]), 1e-5 * scale + 1e-9);
    EXPECT_LT(std::fabs(jac[0][1] - jac[1][0]), 1e-5 * scale + 1e-9);
    EXPECT_LT(std::fabs(jac[0][2] - jac[2][0]), 1e-5 * scale + 1e-9);
    EXPECT_LT(std::fabs(jac[1][2] - jac[2][1]), 1e-5 * scale + 1e-9);
  }
}

}  // namespace
}  // namespace adcs::est

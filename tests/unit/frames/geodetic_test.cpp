#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/frames/ecef.hpp"
#include "estimation/frames/geodetic.hpp"
#include "estimation/time/gmst.hpp"

namespace adcs::est {
namespace {

constexpr double kDeg = math::kPi<double> / 180.0;

TEST(Geodetic, EquatorAndPole) {
  const math::Vec3d e = ecef_from_geodetic(Geodetic<double>{0.0, 0.0, 0.0});
  EXPECT_NEAR(e.x(), 6378137.0, 1e-9);
  EXPECT_NEAR(e.norm(), 6378137.0, 1e-9);
  // Polar radius b = a (1 - f) = 6356752.3142 m (NIMA TR8350.2 Table 3.3).
  const math::Vec3d p = ecef_from_geodetic(Geodetic<double>{90.0 * kDeg, 0.0, 0.0});
  EXPECT_NEAR(p.z(), 6356752.3142, 1e-4);
  const auto g = geodetic_from_ecef<double>(math::Vec3d(0.0, 0.0, 6356752.3142 + 500e3));
  ASSERT_TRUE(g.ok());
  EXPECT_NEAR(g.value().lat, 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(g.value().alt, 500e3, 1e-4);
}

TEST(Geodetic, ValladoExample3_3) {
  // Vallado 4th ed. Example 3-3: r_ECEF = (6524.834, 6862.875, 6448.296) km ->
  // φ_gd = 34.352496 deg, λ = 46.4464 deg, h_ellp = 5085.22 km.
  const auto g = geodetic_from_ecef<double>(math::Vec3d(6524.834e3, 6862.875e3, 6448.296e3));
  ASSERT_TRUE(g.ok());
  EXPECT_NEAR(g.value().lat / kDeg, 34.352496, 1e-6);
  EXPECT_NEAR(g.value().lon / kDeg, 46.4464, 1e-4);
  EXPECT_NEAR(g.value().alt / 1e3, 5085.22, 0.01);
}

TEST(Geodetic, GeocentricLatitudeOnSurface) {
  // tan φ' = (1 - e²) tan φ on the ellipsoid (Vallado Eq. 3-11).
  const double lat = 45.0 * kDeg;
  const Geocentric<double> c = geocentric_from_ecef(ecef_from_geodetic(Geodetic<double>{lat, 0.3, 0.0}));
  EXPECT_NEAR(std::tan(c.lat), (1.0 - kWgs84E2<double>) * std::tan(lat), 1e-14);
  EXPECT_NEAR(c.lon, 0.3, 1e-15);
  EXPECT_LT((ecef_from_geocentric(c) - ecef_from_geodetic(Geodetic<double>{lat, 0.3, 0.0})).norm(), 1e-8);
}

TEST(Geodetic, RoundTripNtoEtoGeodeticAndBack) {
  // N -> E -> geodetic -> E -> N returns the input to <= 1 mm (requirement), LEO to GEO,
  // all latitudes including the poles.
  double worst = 0.0;
  int n = 0;
  for (int i = 0; i <= 36; ++i) {
    for (int j = 0; j < 12; ++j) {
      for (double radius : {6500e3, 6778e3, 7200e3, 42164e3}) {
        const double lat = (-90.0 + 5.0 * i) * kDeg, lon = (-180.0 + 30.0 * j + 7.0) * kDeg;
        const math::Vec3d r_N(radius * std::cos(lat) * std::cos(lon), radius * std::cos(lat) * std::sin(lon),
                              radius * std::sin(lat));
        const JulianDate jd{2461000.5, 0.013 * (i + j)};
        const double g = gmst82_rad(jd);
        const math::Vec3d r_E = r_E_from_N(r_N, g);
        const auto geo = geodetic_from_ecef(r_E);
        ASSERT_TRUE(geo.ok());
        const math::Vec3d back = r_N_from_E(ecef_from_geodetic(geo.value()), g);
        worst = std::fmax(worst, (back - r_N).norm());
        ++n;
      }
    }
  }
  EXPECT_LT(worst, 1e-3);
  std::printf("N->E->geodetic->E->N: max %.3g m over %d points\n", worst, n);
}

TEST(Geodetic, FloatVersionAndBadInput) {
  const auto g = geodetic_from_ecef<float>(math::Vec3f(4000e3f, 3000e3f, 5000e3f));
  ASSERT_TRUE(g.ok());
  const math::Vec3f back = ecef_from_geodetic(g.value());
  EXPECT_LT((back - math::Vec3f(4000e3f, 3000e3f, 5000e3f)).norm(), 5.0f);  // float: ~0.5 m/ulp at 7e6 m
  EXPECT_EQ(geodetic_from_ecef<double>(math::Vec3d::Zero()).status(), Status::InvalidArgument);
  EXPECT_EQ(geodetic_from_ecef<double>(math::Vec3d(NAN, 0, 0)).status(), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::est

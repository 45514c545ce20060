// IGRF-14 degree 13 against the BGS check values (British Geological Survey, IGRF-14 release
// check values, as recorded in /work/shared/design/VERIFIED-RECIPES.md): geocentric input,
// X/Y/Z in nT, printed to 0.01 nT. Tolerance 0.02 nT per component (two print units).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/igrf/igrf_model.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/igrf/igrf_test_util.hpp"

namespace adcs::est {
namespace {

struct BgsCheck {
  double year, colat_deg, lon_deg, r_km;
  double x_nT, y_nT, z_nT;
};

constexpr BgsCheck kBgs[] = {
    {1900.0, 175.0, -150.0, 6300.0, -5072.93, 10620.34, -67233.55},
    {1960.0, 95.0, -30.0, 6500.0, 23647.00, -9302.27, -3610.73},
    {2020.0, 15.0, 90.0, 6700.0, 3734.07, 1294.17, 50833.13},
    {2030.0, 45.0, -5.0, 6375.0, 22959.82, 224.80, 40764.14},
};

TEST(IgrfBgs, Degree13DoubleMatchesBgsCheckValues) {
  double worst = 0.0;
  for (const BgsCheck& c : kBgs) {
    IgrfModel<double, 13> m;
    ASSERT_EQ(m.set_date(c.year), Status::Ok);
    const auto b = test::ned_at(m, c.r_km, c.colat_deg, c.lon_deg);
    EXPECT_NEAR(b.x(), c.x_nT, 0.02) << "year " << c.year;
    EXPECT_NEAR(b.y(), c.y_nT, 0.02) << "year " << c.year;
    EXPECT_NEAR(b.z(), c.z_nT, 0.02) << "year " << c.year;
    std::printf("BGS %.1f: dX %+.4f dY %+.4f dZ %+.4f nT\n", c.year, b.x() - c.x_nT,
                b.y() - c.y_nT, b.z() - c.z_nT);
    worst = std::fmax(worst, (b - math::Vec3d(c.x_nT, c.y_nT, c.z_nT)).cwiseAbs().maxCoeff());
  }
  adcs::test::report("IGRF.bgs_check_values_deg13_double", worst, "nT", "<= 0.02 nT per component",
               worst <= 0.02);
}

// Same points in float degree 13: within 1 nT of BGS (float budget of the onboard build).
TEST(IgrfBgs, Degree13FloatWithinOneNanotesla) {
  for (const BgsCheck& c : kBgs) {
    IgrfModel<float, 13> m;
    ASSERT_EQ(m.set_date(static_cast<float>(c.year)), Status::Ok);
    const auto b = test::ned_at(m, c.r_km, c.colat_deg, c.lon_deg);
    EXPECT_NEAR(b.x(), c.x_nT, 1.0) << "year " << c.year;
    EXPECT_NEAR(b.y(), c.y_nT, 1.0) << "year " << c.year;
    EXPECT_NEAR(b.z(), c.z_nT, 1.0) << "year " << c.year;
    std::printf("BGS float %.1f: dX %+.4f dY %+.4f dZ %+.4f nT\n", c.year,
                static_cast<double>(b.x()) - c.x_nT, static_cast<double>(b.y()) - c.y_nT,
                static_cast<double>(b.z()) - c.z_nT);
  }
}

// The 2030 column is 2025 + 5 SV (SHC header, IGRF-14 SV for 2025-2030): at 2027.5 every
// coefficient is the mean of the two columns, i.e. g(2025) + 2.5 SV. g(1,0): 2025 -29350.0,
// SV +12.6 nT/yr (IGRF-14 table) -> -29318.5 nT.
TEST(IgrfBgs, SecularVariationExtrapolationAfter2025) {
  IgrfModel<double, 13> m;
  ASSERT_EQ(m.set_date(2027.5), Status::Ok);
  EXPECT_NEAR(m.g_nT(1, 0), -29350.0 + 2.5 * 12.6, 1e-9);
  ASSERT_EQ(m.set_date(2025.0), Status::Ok);
  EXPECT_NEAR(m.g_nT(1, 0), -29350.0, 1e-9);
  EXPECT_NEAR(m.h_nT(1, 1), 4545.5, 1e-9);
  // Linear between DGRF epochs: 1962.5 is midway 1960 (-30421) .. 1965 (-30334).
  ASSERT_EQ(m.set_date(1962.5), Status::Ok);
  EXPECT_NEAR(m.g_nT(1, 0), -30377.5, 1e-9);
}

}  // namespace
}  // namespace adcs::est

// Float builds agree with double to <= 1 nT per component over a grid of points and dates
// (the onboard budget; magnetometer noise is hundreds of nT).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/igrf/igrf_model.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/igrf/igrf_test_util.hpp"

namespace adcs::est {
namespace {

template <int N>
double max_float_double_diff() {
  double worst = 0.0;
  for (double year : {1900.0, 1932.7, 1987.1, 2005.0, 2024.99, 2026.5, 2030.0}) {
    IgrfModel<double, N> d;
    IgrfModel<float, N> f;
    EXPECT_EQ(d.set_date(year), Status::Ok);
    EXPECT_EQ(f.set_date(static_cast<float>(year)), Status::Ok);
    for (double r_km : {6371.2, 6378.0 + 400.0, 6378.0 + 630.0, 6378.0 + 2000.0}) {
      for (double colat = 0.0; colat <= 180.0; colat += 7.5) {
        for (double lon = -180.0; lon < 180.0; lon += 15.0) {
          const math::Vec3d bd = test::ned_at(d, r_km, colat, lon);
          const math::Vec3d bf = test::ned_at(f, r_km, colat, lon).template cast<double>();
          // Dates: float(year) differs from year by up to 6e-5 yr; SV is below 100 nT/yr,
          // so that alone is below 0.01 nT. The rest is float arithmetic.
          worst = std::fmax(worst, (bd - bf).cwiseAbs().maxCoeff());
        }
      }
    }
  }
  return worst;
}

TEST(IgrfFloat, FloatAgreesWithDoubleWithinOneNanotesla) {
  const double w13 = max_float_double_diff<13>();
  const double w10 = max_float_double_diff<10>();
  const double w8 = max_float_double_diff<8>();
  std::printf("float vs double max |component| diff: N=13 %.4f nT, N=10 %.4f nT, N=8 %.4f nT\n",
              w13, w10, w8);
  const double w = std::fmax(w13, std::fmax(w10, w8));
  adcs::test::report("IGRF.float_vs_double_max", w, "nT", "<= 1 nT per component", w <= 1.0);
  EXPECT_LE(w13, 1.0);
  EXPECT_LE(w10, 1.0);
  EXPECT_LE(w8, 1.0);
}

}  // namespace
}  // namespace adcs::est

// Truncation error of low-degree IGRF along a sun-synchronous-like orbit, compared with seed
// 001 App. E.3 Table E.3 (std of |B|13 - |B|N along AAUSAT-II orbits, 630 km):
//   13-10: 5.34, 13-9: 12.36, 13-8: 33.36, 13-7: 56.16, 13-6: 156.31 nT.
// The seed used IGRF-10 (2009); we evaluate IGRF-14 at the seed's epoch (2009.88, TLE of
// 17 Nov 2009) and at 2026.5. Orbit: circular, radius 6378.137 + 630 km, inclination 97.9 deg,
// 8 orbits sampled every 10 s, Earth rotating under it (ECEF = Rz(-w t) * inertial).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/igrf/igrf_model_impl.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/igrf/igrf_test_util.hpp"

namespace adcs::est {
namespace {

using math::Vec3d;

struct TruncStats {
  double std_dF, mean_dF, min_dF, max_dF;  //!< [nT] of |B13| - |BN|
  double max_dB;                           //!< [nT] max vector |B13 - BN|
};

std::vector<Vec3d> orbit_ecef() {
  const double mu = 3.986004418e14, r = 6378137.0 + 630e3, inc = test::deg(97.9);
  const double n = std::sqrt(mu / (r * r * r)), we = 7.2921159e-5;
  const double period = 2 * math::kPi<double> / n;
  std::vector<Vec3d> pts;
  for (double t = 0; t < 8 * period; t += 10.0) {
    const double u = n * t;
    const Vec3d r_N(r * std::cos(u), r * std::sin(u) * std::cos(inc), r * std::sin(u) * std::sin(inc));
    const double th = we * t;
    pts.emplace_back(std::cos(th) * r_N.x() + std::sin(th) * r_N.y(),
                     -std::sin(th) * r_N.x() + std::cos(th) * r_N.y(), r_N.z());
  }
  return pts;
}

template <int N>
TruncStats truncation(double year) {
  IgrfModel<double, 13> full;
  IgrfModel<double, N> low;
  EXPECT_EQ(full.set_date(year), Status::Ok);
  EXPECT_EQ(low.set_date(year), Status::Ok);
  TruncStats s{0, 0, 1e9, -1e9, 0};
  double sum = 0, sum2 = 0;
  const std::vector<Vec3d> pts = orbit_ecef();
  for (const Vec3d& p : pts) {
    const Vec3d b13 = full.field_ecef_nT(p).value();
    const Vec3d bn = low.field_ecef_nT(p).value();
    const double df = b13.norm() - bn.norm();
    sum += df;
    sum2 += df * df;
    s.min_dF = std::fmin(s.min_dF, df);
    s.max_dF = std::fmax(s.max_dF, df);
    s.max_dB = std::fmax(s.max_dB, (b13 - bn).norm());
  }
  const double k = static_cast<double>(pts.size());
  s.mean_dF = sum / k;
  s.std_dF = std::sqrt(sum2 / k - s.mean_dF * s.mean_dF);
  return s;
}

void print(const char* what, double year, const TruncStats& s) {
  std::printf("%.2f 13-%s: std %7.2f mean %+7.2f min %+8.2f max %+8.2f max|dB| %7.2f nT\n", year,
              what, s.std_dF, s.mean_dF, s.min_dF, s.max_dF, s.max_dB);
}

// Documented bounds (docs/IGRF.md): along this orbit, at dates 2009.88..2030, degree 10
// max |dB| < 30 nT and degree 8 max |dB| < 130 nT (measured maxima about 25 and 113 nT);
// and the std of the intensity difference within a factor 1.5 of seed Table E.3 for
// degrees 10, 9, 8, 7 (different IGRF generation and orbit, so not closer than that).
TEST(IgrfTruncation, Degree8And10AgainstSeedTableE3) {
  double worst10 = 0.0, worst8 = 0.0;
  for (double year : {2009.88, 2015.0, 2020.0, 2026.5, 2030.0}) {
    const TruncStats s10 = truncation<10>(year);
    const TruncStats s9 = truncation<9>(year);
    const TruncStats s8 = truncation<8>(year);
    const TruncStats s7 = truncation<7>(year);
    const TruncStats s6 = truncation<6>(year);
    print("10", year, s10);
    print(" 9", year, s9);
    print(" 8", year, s8);
    print(" 7", year, s7);
    print(" 6", year, s6);
    worst10 = std::fmax(worst10, s10.max_dB);
    worst8 = std::fmax(worst8, s8.max_dB);
    EXPECT_LT(s10.max_dB, 30.0) << year;
    EXPECT_LT(s8.max_dB, 130.0) << year;
    const double seed_e3[] = {5.34, 12.36, 33.36, 56.16};  // 13-10, 13-9, 13-8, 13-7
    const double ours[] = {s10.std_dF, s9.std_dF, s8.std_dF, s7.std_dF};
    for (int i = 0; i < 4; ++i) {
      EXPECT_GT(ours[i], seed_e3[i] / 1.5) << year << " degree " << 10 - i;
      EXPECT_LT(ours[i], seed_e3[i] * 1.5) << year << " degree " << 10 - i;
    }
    // Monotone in degree.
    EXPECT_LT(s10.max_dB, s9.max_dB);
    EXPECT_LT(s9.max_dB, s8.max_dB);
    EXPECT_LT(s8.max_dB, s7.max_dB);
    EXPECT_LT(s7.max_dB, s6.max_dB);
  }
  adcs::test::report("IGRF.truncation_deg10_max_dB_630km", worst10, "nT", "< 30 nT (docs/IGRF.md)",
               worst10 < 30.0);
  adcs::test::report("IGRF.truncation_deg8_max_dB_630km", worst8, "nT", "< 130 nT (docs/IGRF.md)",
               worst8 < 130.0);
}

}  // namespace
}  // namespace adcs::est

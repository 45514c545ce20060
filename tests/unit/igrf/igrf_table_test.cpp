// The checked-in generated table equals data/igrf/IGRF14.SHC (independent C++ parser), and
// the compile-time recurrence constants equal their std::sqrt values.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "estimation/igrf/igrf14_coeffs.hpp"
#include "estimation/igrf/schmidt_recurrence.hpp"

namespace adcs::est {
namespace {

TEST(IgrfTable, GeneratedHeaderEqualsShcFile) {
  std::ifstream f(std::string(ADCS_SOURCE_DIR) + "/data/igrf/IGRF14.SHC");
  ASSERT_TRUE(f.good());
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(f, line)) {
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), 2u + igrf14::kCoeffCount);
  {
    std::istringstream hdr(rows[0]);
    int nmin = 0, nmax = 0, ntimes = 0;
    hdr >> nmin >> nmax >> ntimes;
    EXPECT_EQ(nmin, 1);
    EXPECT_EQ(nmax, igrf14::kMaxDegree);
    EXPECT_EQ(ntimes, igrf14::kEpochCount);
  }
  {
    std::istringstream ep(rows[1]);
    for (int e = 0; e < igrf14::kEpochCount; ++e) {
      double year = 0;
      ep >> year;
      EXPECT_EQ(year, igrf14::kFirstEpoch + e * igrf14::kEpochStep);
    }
  }
  for (int k = 0; k < igrf14::kCoeffCount; ++k) {
    std::istringstream in(rows[2 + k]);
    int n = 0, m = 0;
    in >> n >> m;
    // Packed order documented in the header: g(n,0) at n*n-1, g/h(n,m) at n*n-2+2m / n*n-1+2m.
    const int g_k = m == 0 ? n * n - 1 : n * n - 2 + 2 * m;
    EXPECT_TRUE(k == g_k || (m > 0 && k == g_k + 1)) << "row " << k;
    for (int e = 0; e < igrf14::kEpochCount; ++e) {
      double v = 0;
      in >> v;
      EXPECT_EQ(std::lround(v * 100.0), igrf14::kGh_cnT[e][k]) << "row " << k << " epoch " << e;
    }
  }
}

TEST(IgrfTable, ConstexprSqrtMatchesStdSqrt) {
  for (int i = 0; i <= 700; ++i) {
    const double v = 0.37 * i;
    EXPECT_NEAR(igrf_detail::constexpr_sqrt(v), std::sqrt(v), 4.5e-16 * std::sqrt(v)) << v;  // within 2 ulp
  }
}

// Closed forms of Schmidt semi-normalised functions (Langel 1987 table): R = P / sin^m.
// P(2,0) = (3x^2-1)/2, P(2,1) = sqrt(3) x u, P(2,2) = sqrt(3)/2 u^2,
// P(3,3) = sqrt(5/8) u^3, P(3,1) = sqrt(3/8) u (5x^2-1).
TEST(IgrfTable, RecurrenceReproducesClosedForms) {
  const auto& rec = igrf_detail::kSchmidt<double, 13>;
  const double x = 0.3;
  auto col = [&](int m, int n_want) {
    double r2 = 0, r1 = rec.diag[m];
    for (int n = m + 1; n <= n_want; ++n) {
      const int k = igrf_detail::tri(n, m);
      const double rn = rec.a[k] * x * r1 - rec.b[k] * r2;
      r2 = r1;
      r1 = rn;
    }
    return r1;
  };
  EXPECT_NEAR(col(0, 2), (3 * x * x - 1) / 2, 1e-15);
  EXPECT_NEAR(col(1, 2), std::sqrt(3.0) * x, 1e-15);
  EXPECT_NEAR(col(2, 2), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(col(3, 3), std::sqrt(5.0 / 8.0), 1e-15);
  EXPECT_NEAR(col(1, 3), std::sqrt(3.0 / 8.0) * (5 * x * x - 1), 1e-15);
}

}  // namespace
}  // namespace adcs::est

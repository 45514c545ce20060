// GMST, precession, nutation and the TEME chain against ERFA (checked-in oracle numbers
// from scripts/oracle_sun.py: erfa.gmst82, pmat76, nut80, obl80, eqeq94).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/math/quaternion.hpp"
#include "estimation/frames/ecef.hpp"
#include "estimation/frames/precession_nutation.hpp"
#include "estimation/time/gmst.hpp"
#include "tests/unit/frames/frames_oracle_data.hpp"

namespace adcs::est {
namespace {

constexpr double kArcsec = 4.848136811095359935899141e-6;

double angle_between_dcms(const math::Mat3d& a, const math::Mat3d& b) {
  const double c = ((a * b.transpose()).trace() - 1.0) / 2.0;
  return std::acos(c > 1.0 ? 1.0 : c);
}

math::Mat3d mat(const double* p) {
  math::Mat3d m;
  m << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8];
  return m;
}

TEST(Rotations, MatchQuaternionConvention) {
  const double a = 0.7;
  const math::Mat3d q = math::to_dcm(math::from_axis_angle<double>(math::Vec3d::UnitZ(), a));
  EXPECT_LT((rot3(a) - q).norm(), 1e-15);
  EXPECT_LT((rot1(a) - math::to_dcm(math::from_axis_angle<double>(math::Vec3d::UnitX(), a))).norm(), 1e-15);
  EXPECT_LT((rot2(a) - math::to_dcm(math::from_axis_angle<double>(math::Vec3d::UnitY(), a))).norm(), 1e-15);
}

TEST(Erfa, Gmst82) {
  double worst = 0.0;
  for (const auto& r : oracle::kFrameRows) {
    double d = gmst82_rad(JulianDate{r.ut1_1, r.ut1_2}) - r.gmst;
    d = std::remainder(d, 2.0 * math::kPi<double>);
    worst = std::fmax(worst, std::abs(d));
  }
  EXPECT_LT(worst, 1e-11);  // [rad]; measured ~1e-13
  std::printf("gmst82 vs erfa: max %.3g rad over %zu dates\n", worst,
              sizeof(oracle::kFrameRows) / sizeof(oracle::kFrameRows[0]));
}

TEST(Erfa, PrecessionIau76) {
  double worst = 0.0;
  for (const auto& r : oracle::kFrameRows) {
    const math::Mat3d p = dcm_MJ_iau76(centuries_since_j2000(JulianDate{r.tt1, r.tt2}));
    worst = std::fmax(worst, (p - mat(r.p)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  std::printf("pmat76: max element difference %.3g\n", worst);
}

TEST(Erfa, NutationAndEquationOfEquinoxes) {
  double w_psi = 0.0, w_eps = 0.0, w_obl = 0.0, w_eqeq = 0.0;
  for (const auto& r : oracle::kFrameRows) {
    const Nutation n = nutation_lowprec(centuries_since_j2000(JulianDate{r.tt1, r.tt2}));
    w_psi = std::fmax(w_psi, std::abs(n.dpsi - r.dpsi));
    w_eps = std::fmax(w_eps, std::abs(n.deps - r.deps));
    w_obl = std::fmax(w_obl, std::abs(n.eps_mean - r.eps));
    w_eqeq = std::fmax(w_eqeq, std::abs(equation_of_equinoxes_rad(n) - r.eqeq));
  }
  // Meeus' 4-term series: 0.5" in Δψ, 0.1" in Δε (stated accuracy); obliquity is exact.
  EXPECT_LT(w_psi, 0.6 * kArcsec);
  EXPECT_LT(w_eps, 0.15 * kArcsec);
  EXPECT_LT(w_obl, 1e-12);
  EXPECT_LT(w_eqeq, 0.6 * kArcsec);
  std::printf("nutation vs erfa: dpsi %.3f\", deps %.3f\", eqeq %.3f\"\n", w_psi / kArcsec,
              w_eps / kArcsec, w_eqeq / kArcsec);
}

TEST(Erfa, TemeFromJ2000) {
  // Oracle chain with ERFA's numbers in our (separately checked) elementary rotations:
  // R3(eqeq94) * N(obl80, nut80) * pmat76.
  double worst = 0.0;
  for (const auto& r : oracle::kFrameRows) {
    const Nutation ne{r.dpsi, r.deps, r.eps};
    const math::Mat3d ref = rot3(r.eqeq) * dcm_TM(ne) * mat(r.p);
    worst = std::fmax(worst, angle_between_dcms(dcm_NJ(JulianDate{r.tt1, r.tt2}), ref));
  }
  EXPECT_LT(worst, 1.0 * kArcsec);
  std::printf("dcm_NJ vs erfa chain: max %.3f arcsec\n", worst / kArcsec);
}

TEST(Erfa, TemeToEarthFixedMatchesApparentSiderealTime) {
  // TEME is defined so that R3(GMST) takes it to the Earth-fixed (PEF) frame, while the true
  // of date frame needs R3(GAST) (erfa.gst94 = gmst82 + eqeq94). So
  // R3(GMST) * dcm_NM must equal R3(GAST) * dcm_TM: this pins the sign of the R3(Eq_eq) step.
  double worst = 0.0;
  for (const auto& r : oracle::kFrameRows) {
    const JulianDate tt{r.tt1, r.tt2};
    const Nutation n = nutation_lowprec(centuries_since_j2000(tt));
    const math::Mat3d via_teme = dcm_EN(gmst82_rad(JulianDate{r.ut1_1, r.ut1_2})) * dcm_NM(tt);
    const math::Mat3d via_tod = rot3(r.gst) * dcm_TM(n);
    worst = std::fmax(worst, angle_between_dcms(via_teme, via_tod));
  }
  EXPECT_LT(worst, 0.7 * kArcsec);  // our 4-term Eq_eq vs eqeq94 (measured 0.2")
  std::printf("R3(GMST) dcm_NM vs R3(gst94) dcm_TM: max %.3f arcsec\n", worst / kArcsec);
}

TEST(Teme, DiffersFromJ2000ByPrecessionIn2026) {
  // ARCHITECTURE.md: "about 0.35 degrees in 2026". 26.2 years x 50.3"/yr = 0.366 deg.
  const JulianDate tt{2461119.5, 0.0};  // 2026-03-20
  const double ang = angle_between_dcms(dcm_NJ(tt), math::Mat3d::Identity());
  EXPECT_NEAR(ang * 180.0 / math::kPi<double>, 0.366, 0.01);
}

TEST(Ecef, HandCases) {
  const double g = math::deg2rad(90.0);
  // E is N turned +90 deg about z: x_N has E components (0, -1, 0).
  const math::Vec3d r = r_E_from_N<double>(math::Vec3d::UnitX(), g);
  EXPECT_LT((r - math::Vec3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((r_N_from_E<double>(r, g) - math::Vec3d::UnitX()).norm(), 1e-15);
  // A point fixed on the Earth has zero velocity in E.
  const math::Vec3d r_N(6778e3, 1000e3, 300e3);
  const math::Vec3d v_N = math::Vec3d(0, 0, kOmegaEarth<double>).cross(r_N);
  EXPECT_LT(v_E_from_N<double>(r_N, v_N, 1.234).norm(), 1e-9);
}

}  // namespace
}  // namespace adcs::est

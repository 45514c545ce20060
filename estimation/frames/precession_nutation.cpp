#include "estimation/frames/precession_nutation.hpp"

#include <cmath>

#include "estimation/frames/rotations.hpp"

namespace adcs::est {
namespace {

constexpr double kArcsec = 4.848136811095359935899141e-6;  // [rad]
constexpr double kDeg = 1.745329251994329576923691e-2;     // [rad]

}  // namespace

double mean_obliquity_rad(double t) {
  return (84381.448 + t * (-46.8150 + t * (-0.00059 + t * 0.001813))) * kArcsec;
}

Nutation nutation_lowprec(double t) {
  // Meeus Ch. 22: Ω (Moon's ascending node), L (Sun's mean longitude), L' (Moon's).
  const double om = (125.04452 + t * (-1934.136261 + t * (0.0020708 + t / 450000.0))) * kDeg;
  const double l_sun = (280.4665 + 36000.7698 * t) * kDeg;
  const double l_moon = (218.3165 + 481267.8813 * t) * kDeg;
  Nutation n;
  n.dpsi = (-17.20 * std::sin(om) - 1.32 * std::sin(2.0 * l_sun) - 0.23 * std::sin(2.0 * l_moon) +
            0.21 * std::sin(2.0 * om)) * kArcsec;
  n.deps = (9.20 * std::cos(om) + 0.57 * std::cos(2.0 * l_sun) + 0.10 * std::cos(2.0 * l_moon) -
            0.09 * std::cos(2.0 * om)) * kArcsec;
  n.eps_mean = mean_obliquity_rad(t);
  return n;
}

double equation_of_equinoxes_rad(const Nutation& n) { return n.dpsi * std::cos(n.eps_mean); }

math::Mat3d dcm_MJ_iau76(double t) {
  const double zeta = t * (2306.2181 + t * (0.30188 + t * 0.017998)) * kArcsec;
  const double theta = t * (2004.3109 + t * (-0.42665 - t * 0.041833)) * kArcsec;
  const double z = t * (2306.2181 + t * (1.09468 + t * 0.018203)) * kArcsec;
  return rot3(-z) * rot2(theta) * rot3(-zeta);
}

math::Mat3d dcm_TM(const Nutation& n) {
  return rot1(-(n.eps_mean + n.deps)) * rot3(-n.dpsi) * rot1(n.eps_mean);
}

math::Mat3d dcm_NM(const JulianDate& jd_tt) {
  const Nutation n = nutation_lowprec(centuries_since_j2000(jd_tt));
  return rot3(equation_of_equinoxes_rad(n)) * dcm_TM(n);
}

math::Mat3d dcm_NJ(const JulianDate& jd_tt) {
  return dcm_NM(jd_tt) * dcm_MJ_iau76(centuries_since_j2000(jd_tt));
}

}  // namespace adcs::est

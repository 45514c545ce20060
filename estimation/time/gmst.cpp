#include "estimation/time/gmst.hpp"

#include <cmath>

namespace adcs::est {

double gmst82_rad(const JulianDate& jd_ut1) {
  constexpr double kTwoPi = 6.283185307179586476925287;
  // 876600 h · T = 86400 s · (days since J2000): only the fraction of that day count
  // matters modulo one day, and the split JD gives it without cancellation.
  const double dd = jd_ut1.day - kJdJ2000;
  const double fd = (dd - std::floor(dd)) + jd_ut1.frac;
  const double t = (dd + jd_ut1.frac) / kDaysPerCentury;
  const double sec = 67310.54841 + kSecondsPerDay * (fd - std::floor(fd)) +
                     t * (8640184.812866 + t * (0.093104 - 6.2e-6 * t));
  double g = std::fmod(sec, kSecondsPerDay) * (kTwoPi / kSecondsPerDay);
  if (g < 0.0) {
    g += kTwoPi;
  }
  return g;
}

}  // namespace adcs::est

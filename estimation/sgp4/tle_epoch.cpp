#include "estimation/sgp4/tle_epoch.hpp"

namespace adcs::est {

double jd_of_jan1(std::int32_t year) {
  // Vallado alg. 14 with month = 1, day = 1, 0h: the (month+9)/12 term is 0 in January and
  // INT(275*1/9) = 30, so JD = 367*Y - INT(7*Y/4) + 30 + 1 + 1721013.5 (integer arithmetic
  // is exact here; Y > 0 so C++ division truncation equals INT()).
  const std::int32_t whole = 367 * year - (7 * year) / 4 + 30 + 1 + 1721013;
  return static_cast<double>(whole) + 0.5;
}

void tle_epoch_to_jd(std::int32_t year, std::int32_t day_of_year, double day_fraction,
                     double& jd_day, double& jd_fraction) {
  // Day 1.0 of the TLE is Jan 1 0h, so whole day d adds (d - 1) days to Jan 1.
  jd_day = jd_of_jan1(year) + static_cast<double>(day_of_year - 1);
  jd_fraction = day_fraction;
}

double tle_age_days(const Tle& tle, double jd_day, double jd_fraction) {
  // Difference the large parts first (exact for JDs in the TLE range), then the fractions.
  return (jd_day - tle.epoch_jd_day) + (jd_fraction - tle.epoch_jd_fraction);
}

double tle_minutes_since_epoch(const Tle& tle, double jd_day, double jd_fraction) {
  return tle_age_days(tle, jd_day, jd_fraction) * 1440.0;
}

}  // namespace adcs::est

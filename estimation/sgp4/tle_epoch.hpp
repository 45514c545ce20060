// TLE epoch -> Julian date (split form), and the age of a TLE.
//
// Julian dates are carried as two doubles, jd_day + jd_fraction, as in Vallado's 2006+ code
// (jdsatepoch + jdsatepochF): jd_day is the JD of 0h UTC (ends in .5), jd_fraction the part
// of the day in [0,1). Keeping the two apart preserves ~1e-11 day (1 us) resolution that a
// single double near 2.45e6 (resolution ~4e-10 day = 40 us) would lose.
//
// Algorithm: Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed., alg. 14
// (JD from calendar date, valid 1900-2100) applied to Jan 1 of the epoch year, as his
// days2mdhms + jday do; the TLE day-of-year then adds whole days and the fraction.
#pragma once
#include <cstdint>

#include "estimation/sgp4/tle.hpp"

namespace adcs::est {

/// Two-digit TLE year -> 4-digit year: 57..99 -> 1957..1999, 00..56 -> 2000..2056.
constexpr std::int32_t tle_full_year(std::int32_t yy) { return yy < 57 ? 2000 + yy : 1900 + yy; }

/// Julian date of Jan 1, 0h UTC of a Gregorian year in [1901, 2099] (ends in .5).
double jd_of_jan1(std::int32_t year);

/// Julian date of a TLE epoch: year (4 digits), whole day of year (1-based) and fraction.
void tle_epoch_to_jd(std::int32_t year, std::int32_t day_of_year, double day_fraction,
                     double& jd_day, double& jd_fraction);

/// [day] time from the TLE epoch to the split Julian date (jd_day, jd_fraction), UTC.
/// Positive when the date is after the epoch. Firmware uses |age| to distrust stale TLEs.
double tle_age_days(const Tle& tle, double jd_day, double jd_fraction);

/// [min] time since epoch, the SGP4 propagation argument, for a split Julian date (UTC).
double tle_minutes_since_epoch(const Tle& tle, double jd_day, double jd_fraction);

}  // namespace adcs::est

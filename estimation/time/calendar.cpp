#include "estimation/time/calendar.hpp"

#include <cmath>

namespace adcs::est {

std::int64_t days_from_civil(int year, int month, int day) {
  // Hinnant's days_from_civil: eras of 400 years (146097 days), March-based years.
  const std::int64_t y = static_cast<std::int64_t>(year) - (month <= 2 ? 1 : 0);
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t yoe = y - era * 400;                                    // [0, 399]
  const std::int64_t mp = (month + 9) % 12;                                  // March = 0
  const std::int64_t doy = (153 * mp + 2) / 5 + day - 1;                     // [0, 365]
  const std::int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;            // [0, 146096]
  return era * 146097 + doe - 719468;
}

void civil_from_days(std::int64_t days, int* year, int* month, int* day) {
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  const std::int64_t d = doy - (153 * mp + 2) / 5 + 1;
  const std::int64_t m = mp < 10 ? mp + 3 : mp - 9;
  *year = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
  *month = static_cast<int>(m);
  *day = static_cast<int>(d);
}

int days_in_month(int year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12) {
    return 0;
  }
  const bool leap = (year % 4 == 0 && year % 100 != 0) || (year % 400 == 0);
  return kDays[month - 1] + ((month == 2 && leap) ? 1 : 0);
}

Status validate(const CalendarDate& c) {
  if (c.year < 1 || c.year > 9999 || c.month < 1 || c.month > 12) {
    return Status::OutOfRange;
  }
  if (c.day < 1 || c.day > days_in_month(c.year, c.month)) {
    return Status::OutOfRange;
  }
  if (c.hour < 0 || c.hour > 23 || c.minute < 0 || c.minute > 59) {
    return Status::OutOfRange;
  }
  if (!std::isfinite(c.second) || c.second < 0.0) {
    return Status::OutOfRange;
  }
  const double limit = (c.hour == 23 && c.minute == 59) ? 61.0 : 60.0;
  return c.second < limit ? Status::Ok : Status::OutOfRange;
}

Result<JulianDate> jd_from_calendar(const CalendarDate& c) {
  const Status s = validate(c);
  if (!ok(s)) {
    return s;
  }
  const std::int64_t d = days_from_civil(c.year, c.month, c.day);
  JulianDate jd;
  jd.day = static_cast<double>(d) + (40587.0 + kMjdOffset);  // MJD 40587 = 1970-01-01
  jd.frac = (static_cast<double>(c.hour * 3600 + c.minute * 60) + c.second) / kSecondsPerDay;
  return normalized(jd);
}

JulianDate normalized(const JulianDate& jd) {
  const double whole = std::floor(jd.frac);
  return JulianDate{jd.day + whole, jd.frac - whole};
}

CalendarDate calendar_from_jd(const JulianDate& jd_in) {
  // Re-split so that day is a 0h boundary (x.5) and frac in [0, 1).
  const double d0 = std::floor(jd_in.day - 0.5) + 0.5;
  JulianDate jd = normalized(JulianDate{d0, (jd_in.day - d0) + jd_in.frac});
  // Round to the microsecond so that 0.999999999 s does not print as 59.999999 at the
  // wrong minute; carry into the next day if needed.
  double sod = std::round(jd.frac * kSecondsPerDay * 1e6) / 1e6;
  if (sod >= kSecondsPerDay) {
    sod -= kSecondsPerDay;
    jd.day += 1.0;
  }
  const std::int64_t days = static_cast<std::int64_t>(jd.day - (40587.0 + kMjdOffset));
  CalendarDate c;
  civil_from_days(days, &c.year, &c.month, &c.day);
  const int isec = static_cast<int>(sod);
  c.hour = isec / 3600;
  c.minute = (isec % 3600) / 60;
  c.second = sod - static_cast<double>(c.hour * 3600 + c.minute * 60);
  return c;
}

double centuries_since_j2000(const JulianDate& jd) {
  return ((jd.day - kJdJ2000) + jd.frac) / kDaysPerCentury;
}

}  // namespace adcs::est

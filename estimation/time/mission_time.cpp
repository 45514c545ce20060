#include "estimation/time/mission_time.hpp"

#include <cmath>

#include "estimation/time/time_scales.hpp"

namespace adcs::est {
namespace {

constexpr std::int64_t kSecPerDay = 86400;
constexpr std::int64_t kHalfDay = 43200;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

std::int64_t epoch_days() { return days_from_civil(2000, 1, 1); }

/// Mission seconds at which entry i of the table takes effect (0h UTC of its month).
std::int64_t entry_start_s(const LeapSecondEntry& e) {
  const std::int64_t days = days_from_civil(e.year, e.month, 1) - epoch_days();
  return days * kSecPerDay - kHalfDay + (e.tai_minus_utc_s - kEpochTaiMinusUtcS);
}

CalendarDate calendar_from_uniform(std::int64_t uniform_s, std::int32_t us) {
  // uniform_s: seconds since 2000-01-01T00:00:00 UTC counting 86400 s per day.
  const std::int64_t days = floor_div(uniform_s, kSecPerDay);
  const std::int64_t sod = uniform_s - days * kSecPerDay;
  CalendarDate c;
  civil_from_days(days + epoch_days(), &c.year, &c.month, &c.day);
  c.hour = static_cast<int>(sod / 3600);
  c.minute = static_cast<int>((sod % 3600) / 60);
  c.second = static_cast<double>(sod % 60) + static_cast<double>(us) * 1e-6;
  return c;
}

}  // namespace

MissionTime from_us(std::int64_t total_us) {
  const std::int64_t s = floor_div(total_us, 1000000);
  return MissionTime{s, static_cast<std::int32_t>(total_us - s * 1000000)};
}

MissionTime add_us(const MissionTime& t, std::int64_t dt_us) { return from_us(to_us(t) + dt_us); }

Result<MissionTime> mission_time_from_utc(const CalendarDate& utc, const LeapSecondTable& table) {
  const Result<int> dat = tai_minus_utc_s(utc, table);
  if (!dat.ok()) {
    return dat.status();
  }
  const double whole = std::floor(utc.second);
  const std::int64_t total_us_in_sec = static_cast<std::int64_t>(std::llround((utc.second - whole) * 1e6));
  const std::int64_t days = days_from_civil(utc.year, utc.month, utc.day) - epoch_days();
  const std::int64_t s = days * kSecPerDay + std::int64_t{utc.hour} * 3600 + std::int64_t{utc.minute} * 60 +
                         static_cast<std::int64_t>(whole) - kHalfDay + (dat.value() - kEpochTaiMinusUtcS);
  return add_us(MissionTime{s, 0}, total_us_in_sec);
}

Result<CalendarDate> utc_from_mission_time(const MissionTime& t, const LeapSecondTable& table) {
  if (t.us < 0 || t.us > 999999 || table.count == 0) {
    return Status::InvalidArgument;
  }
  for (std::size_t i = table.count; i > 0; --i) {
    const LeapSecondEntry& e = table.entries[i - 1];
    const std::int64_t start = entry_start_s(e);
    // NOLINTNEXTLINE(bugprone-signed-char-misuse): the table stores TAI-UTC as a signed int8 on purpose
    const int dat = e.tai_minus_utc_s;
    CalendarDate c;
    if (t.s >= start) {
      c = calendar_from_uniform(t.s + kHalfDay - (dat - kEpochTaiMinusUtcS), t.us);
    } else if (i > 1 && t.s == start - 1 && dat - table.entries[i - 2].tai_minus_utc_s == 1) {
      // Inside the inserted second 23:59:60 of the day before entry i.
      // With the changed TAI−UTC this second would read 23:59:59 (the one before it, with the
      // old value, already did): label it 23:59:00 + 60 s.
      c = calendar_from_uniform(t.s + kHalfDay - (dat - kEpochTaiMinusUtcS) - 59, t.us);
      c.second += 60.0;
    } else {
      continue;
    }
    if (days_from_civil(c.year, c.month, c.day) >
        days_from_civil(table.valid_until_year, table.valid_until_month, table.valid_until_day)) {
      return Status::OutOfRange;
    }
    return c;
  }
  return Status::OutOfRange;
}

Result<JulianDate> jd_utc_from_mission_time(const MissionTime& t, const LeapSecondTable& table) {
  const Result<CalendarDate> c = utc_from_mission_time(t, table);
  if (!c.ok()) {
    return c.status();
  }
  return jd_from_calendar(c.value());
}

JulianDate jd_tt_from_mission_time(const MissionTime& t) {
  // Epoch in TT: 2000-01-01T12:00:00 UTC + 32 s + 32.184 s.
  const double sec = static_cast<double>(t.s) + static_cast<double>(t.us) * 1e-6 +
                     (static_cast<double>(kEpochTaiMinusUtcS) + kTtMinusTaiS);
  // Keep the whole days in the day part so the fraction stays small and exact-ish.
  const double days = std::floor(sec / kSecondsPerDay);
  return normalized(JulianDate{kJdJ2000 + days, (sec - days * kSecondsPerDay) / kSecondsPerDay});
}

}  // namespace adcs::est

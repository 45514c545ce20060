// Leap-second table and mission time.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/time/mission_time.hpp"
#include "estimation/time/time_scales.hpp"

namespace adcs::est {
namespace {

TEST(LeapSeconds, TableValuesAndSteps) {
  // IERS Bulletin C values.
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{1972, 1, 1, 0, 0, 0.0}).value(), 10);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2000, 1, 1, 12, 0, 0.0}).value(), kEpochTaiMinusUtcS);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2016, 12, 31, 23, 59, 59.0}).value(), 36);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2016, 12, 31, 23, 59, 60.5}).value(), 36);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2017, 1, 1, 0, 0, 0.0}).value(), 37);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2026, 3, 20, 12, 0, 0.0}).value(), 37);
  const auto& t = default_leap_seconds();
  for (std::size_t i = 1; i < t.count; ++i) {
    EXPECT_EQ(t.entries[i].tai_minus_utc_s - t.entries[i - 1].tai_minus_utc_s, 1);
  }
}

TEST(LeapSeconds, ValidityAndErrors) {
  EXPECT_TRUE(tai_minus_utc_s(CalendarDate{2027, 6, 30, 23, 59, 59.9}).ok());
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2027, 7, 1, 0, 0, 0.0}).status(), Status::OutOfRange);
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{1971, 12, 31, 0, 0, 0.0}).status(), Status::OutOfRange);
  // 2015-12-31 had no leap second (2015-06-30 had one).
  EXPECT_EQ(tai_minus_utc_s(CalendarDate{2015, 12, 31, 23, 59, 60.0}).status(), Status::InvalidArgument);
  EXPECT_TRUE(has_leap_second(2015, 6, 30));
  EXPECT_FALSE(has_leap_second(2015, 12, 31));
  EXPECT_EQ(jd_tt_from_utc(CalendarDate{2030, 1, 1, 0, 0, 0.0}).status(), Status::OutOfRange);
}

TEST(MissionTime, EpochAndTt) {
  const auto t0 = mission_time_from_utc(CalendarDate{2000, 1, 1, 12, 0, 0.0});
  ASSERT_TRUE(t0.ok());
  EXPECT_EQ(t0.value().s, 0);
  EXPECT_EQ(t0.value().us, 0);
  const JulianDate tt = jd_tt_from_mission_time(MissionTime{0, 0});
  EXPECT_NEAR((tt.day - 2451545.0 + tt.frac) * 86400.0, 64.184, 1e-6);
}

TEST(MissionTime, CountsTheLeapSecond) {
  const auto a = mission_time_from_utc(CalendarDate{2016, 12, 31, 23, 59, 59.0});
  const auto l = mission_time_from_utc(CalendarDate{2016, 12, 31, 23, 59, 60.0});
  const auto b = mission_time_from_utc(CalendarDate{2017, 1, 1, 0, 0, 0.0});
  ASSERT_TRUE(a.ok() && l.ok() && b.ok());
  EXPECT_EQ(l.value().s - a.value().s, 1);
  EXPECT_EQ(b.value().s - a.value().s, 2);
  // And labels it back as 23:59:60.
  const auto c = utc_from_mission_time(add_us(l.value(), 250000));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.value().day, 31);
  EXPECT_EQ(c.value().hour, 23);
  EXPECT_EQ(c.value().minute, 59);
  EXPECT_NEAR(c.value().second, 60.25, 1e-9);
  const auto d = utc_from_mission_time(b.value());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value().year, 2017);
  EXPECT_EQ(d.value().hour, 0);
  EXPECT_EQ(d.value().second, 0.0);
  // 17 years of 86400 s days plus the 5 leap seconds 2005..2016 (TAI−UTC 32 -> 37).
  const std::int64_t uniform = (days_from_civil(2017, 1, 1) - days_from_civil(2000, 1, 1)) * 86400 - 43200;
  EXPECT_EQ(b.value().s, uniform + 5);
}

TEST(MissionTime, RoundTripAndTtConsistency) {
  for (int k = 0; k < 300; ++k) {
    const CalendarDate c{1975 + k / 6, 1 + k % 12, 1 + (k * 5) % 28, (k * 7) % 24, (k * 11) % 60,
                         static_cast<double>((k * 19) % 60) + 0.000001 * k};
    const auto t = mission_time_from_utc(c);
    ASSERT_TRUE(t.ok());
    const auto b = utc_from_mission_time(t.value());
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b.value().year, c.year);
    EXPECT_EQ(b.value().month, c.month);
    EXPECT_EQ(b.value().day, c.day);
    EXPECT_EQ(b.value().hour, c.hour);
    EXPECT_EQ(b.value().minute, c.minute);
    EXPECT_NEAR(b.value().second, c.second, 1e-9);
    // TT from the count (no table) equals TT from the calendar (table).
    const JulianDate tt1 = jd_tt_from_mission_time(t.value());
    const JulianDate tt2 = jd_tt_from_utc(c).value();
    EXPECT_NEAR(((tt1.day - tt2.day) + (tt1.frac - tt2.frac)) * 86400.0, 0.0, 2e-6);
  }
}

TEST(MissionTime, OutOfRangePastValidity) {
  const auto last = mission_time_from_utc(CalendarDate{2027, 6, 30, 23, 59, 59.0});
  ASSERT_TRUE(last.ok());
  EXPECT_TRUE(utc_from_mission_time(last.value()).ok());
  EXPECT_EQ(utc_from_mission_time(add_us(last.value(), 1000000)).status(), Status::OutOfRange);
  EXPECT_EQ(jd_utc_from_mission_time(add_us(last.value(), 1000000)).status(), Status::OutOfRange);
  EXPECT_EQ(utc_from_mission_time(MissionTime{-1000000000, 0}).status(), Status::OutOfRange);  // 1968
  EXPECT_EQ(utc_from_mission_time(MissionTime{0, 1000000}).status(), Status::InvalidArgument);
}

TEST(MissionTime, MicrosecondArithmetic) {
  const MissionTime t = add_us(MissionTime{10, 999999}, 2);
  EXPECT_EQ(t.s, 11);
  EXPECT_EQ(t.us, 1);
  const MissionTime n = add_us(MissionTime{0, 0}, -1);
  EXPECT_EQ(n.s, -1);
  EXPECT_EQ(n.us, 999999);
  EXPECT_EQ(to_us(n), -1);
}

}  // namespace
}  // namespace adcs::est

#include <gtest/gtest.h>

#include "estimation/time/iso8601.hpp"

namespace adcs::est {
namespace {

TEST(Iso8601, ParsesValid) {
  const auto r = parse_iso8601_utc("2026-03-20T12:00:00Z");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().year, 2026);
  EXPECT_EQ(r.value().month, 3);
  EXPECT_EQ(r.value().day, 20);
  EXPECT_EQ(r.value().hour, 12);
  EXPECT_EQ(r.value().minute, 0);
  EXPECT_EQ(r.value().second, 0.0);
  const auto f = parse_iso8601_utc("2009-10-06T19:53:57.468768Z");
  ASSERT_TRUE(f.ok());
  EXPECT_NEAR(f.value().second, 57.468768, 1e-12);
  EXPECT_TRUE(parse_iso8601_utc("2016-12-31T23:59:60.5Z").ok());  // leap second syntax
}

TEST(Iso8601, SyntaxErrors) {
  const char* bad[] = {"", "2026-03-20 12:00:00Z", "2026-03-20T12:00:00", "2026-3-20T12:00:00Z",
                       "2026-03-20T12:00:00ZX", "2026-03-20T12:00:00.Z", "2026-03-20T12:00:00+01:00",
                       "x026-03-20T12:00:00Z", "2026-03-20T12:00:00.1234567890Z"};
  for (const char* s : bad) {
    EXPECT_EQ(parse_iso8601_utc(s).status(), Status::InvalidArgument) << s;
  }
  EXPECT_EQ(parse_iso8601_utc(nullptr).status(), Status::InvalidArgument);
  // Not NUL-terminated within max_len.
  const char buf[8] = {'2', '0', '2', '6', '-', '0', '3', '-'};
  EXPECT_EQ(parse_iso8601_utc(buf, sizeof buf).status(), Status::InvalidArgument);
}

TEST(Iso8601, RangeErrors) {
  const char* bad[] = {"2026-13-20T12:00:00Z", "2026-02-29T12:00:00Z", "2026-03-20T24:00:00Z",
                       "2026-03-20T12:60:00Z", "2026-03-20T12:00:60Z", "2026-00-10T12:00:00Z"};
  for (const char* s : bad) {
    EXPECT_EQ(parse_iso8601_utc(s).status(), Status::OutOfRange) << s;
  }
}

}  // namespace
}  // namespace adcs::est

// Flight-safe parser of the UTC timestamps used in telecommands and scenario files:
//   "YYYY-MM-DDTHH:MM:SS[.f…]Z"   (ISO 8601 extended format, UTC designator required,
//                                   1..9 fraction digits, 23:59:60 allowed for leap seconds)
// No heap, no locale, bounded scan (at most max_len characters are read).
#pragma once
#include <cstddef>

#include "common/core/status.hpp"
#include "estimation/time/calendar.hpp"

namespace adcs::est {

/// Parses text (NUL-terminated within max_len). InvalidArgument for a null pointer or any
/// syntax error (wrong separator, missing 'Z', trailing characters, too long);
/// OutOfRange for well-formed fields outside their range (month 13, Feb 30, 24:00, :61).
Result<CalendarDate> parse_iso8601_utc(const char* text, std::size_t max_len = 40);

}  // namespace adcs::est

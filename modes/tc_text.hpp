// Bounded reason texts for telecommand replies (flight code: no printf, no heap, integer only).
#pragma once
#include <cstddef>
#include <cstdint>

#include "modes/tc_dispatch.hpp"

namespace adcs::modes {

/// Append s to the reply (truncated at kTcReplyMax).
inline void text(TcReply& r, const char* s) {
  for (std::size_t k = 0; s != nullptr && s[k] != '\0' && r.len < kTcReplyMax; ++k) {
    r.data[r.len++] = static_cast<std::uint8_t>(s[k]);
  }
}

/// Append v in decimal.
inline void text_int(TcReply& r, std::int64_t v) {
  char digits[20];
  std::size_t n = 0;
  std::uint64_t m = v < 0 ? 0U - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  do {
    digits[n++] = static_cast<char>('0' + static_cast<int>(m % 10U));
    m /= 10U;
  } while (m != 0U && n < sizeof digits);
  if (v < 0 && r.len < kTcReplyMax) {
    r.data[r.len++] = '-';
  }
  while (n > 0 && r.len < kTcReplyMax) {
    r.data[r.len++] = static_cast<std::uint8_t>(digits[--n]);
  }
}

/// "[lo, hi] unit"
inline void text_range(TcReply& r, std::int64_t lo, std::int64_t hi, const char* unit) {
  text(r, "[");
  text_int(r, lo);
  text(r, ", ");
  text_int(r, hi);
  text(r, "]");
  if (unit != nullptr && !(unit[0] == '-' && unit[1] == '\0')) {
    text(r, " ");
    text(r, unit);
  }
}

/// Names of the states in a dictionary state mask, comma separated.
inline void text_states(TcReply& r, std::uint8_t mask) {
  bool first = true;
  for (std::size_t s = 0; s < dict::kNumStates; ++s) {
    if ((mask & (1U << s)) != 0U) {
      text(r, first ? "" : ", ");
      text(r, dict::kStateNames[s]);
      first = false;
    }
  }
}

}  // namespace adcs::modes

#include "hal/console.hpp"

namespace adcs::hal {

void Console::print_uint(std::uint64_t v) {
  char buf[21];
  int i = 20;
  buf[i] = '\0';
  do {
    buf[--i] = static_cast<char>('0' + static_cast<int>(v % 10U));
    v /= 10U;
  } while (v != 0U && i > 0);
  write(&buf[i]);
}

void Console::print_int(std::int64_t v) {
  if (v < 0) {
    write("-");
    // two's complement magnitude without overflow on INT64_MIN
    print_uint(~static_cast<std::uint64_t>(v) + 1U);
  } else {
    print_uint(static_cast<std::uint64_t>(v));
  }
}

void Console::print_hex(std::uint64_t v, int digits) {
  static constexpr char kHex[] = "0123456789abcdef";
  char buf[17];
  if (digits < 1) {
    digits = 1;
  }
  if (digits > 16) {
    digits = 16;
  }
  for (int i = 0; i < digits; ++i) {
    buf[digits - 1 - i] = kHex[(v >> (4 * i)) & 0xFU];
  }
  buf[digits] = '\0';
  write(buf);
}

}  // namespace adcs::hal

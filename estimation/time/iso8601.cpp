#include "estimation/time/iso8601.hpp"

namespace adcs::est {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Reads exactly n digits at text[*pos] into *out; false on a non-digit.
bool read_digits(const char* text, std::size_t max_len, std::size_t* pos, int n, int* out) {
  int v = 0;
  for (int i = 0; i < n; ++i) {
    if (*pos >= max_len || !is_digit(text[*pos])) {
      return false;
    }
    v = v * 10 + (text[*pos] - '0');
    ++*pos;
  }
  *out = v;
  return true;
}

bool expect(const char* text, std::size_t max_len, std::size_t* pos, char c) {
  if (*pos >= max_len || text[*pos] != c) {
    return false;
  }
  ++*pos;
  return true;
}

}  // namespace

Result<CalendarDate> parse_iso8601_utc(const char* text, std::size_t max_len) {
  if (text == nullptr) {
    return Status::InvalidArgument;
  }
  CalendarDate c;
  int sec = 0;
  std::size_t p = 0;
  const bool fields = read_digits(text, max_len, &p, 4, &c.year) && expect(text, max_len, &p, '-') &&
                      read_digits(text, max_len, &p, 2, &c.month) && expect(text, max_len, &p, '-') &&
                      read_digits(text, max_len, &p, 2, &c.day) && expect(text, max_len, &p, 'T') &&
                      read_digits(text, max_len, &p, 2, &c.hour) && expect(text, max_len, &p, ':') &&
                      read_digits(text, max_len, &p, 2, &c.minute) && expect(text, max_len, &p, ':') &&
                      read_digits(text, max_len, &p, 2, &sec);
  if (!fields) {
    return Status::InvalidArgument;
  }
  double frac = 0.0;
  if (p < max_len && text[p] == '.') {
    ++p;
    double scale = 0.1;
    int n = 0;
    while (p < max_len && is_digit(text[p]) && n < 9) {  // bounded: at most 9 digits
      frac += scale * static_cast<double>(text[p] - '0');
      scale *= 0.1;
      ++p;
      ++n;
    }
    if (n == 0) {
      return Status::InvalidArgument;
    }
  }
  if (!expect(text, max_len, &p, 'Z') || p >= max_len || text[p] != '\0') {
    return Status::InvalidArgument;
  }
  c.second = static_cast<double>(sec) + frac;
  const Status s = validate(c);
  if (!ok(s)) {
    return s;
  }
  return c;
}

}  // namespace adcs::est

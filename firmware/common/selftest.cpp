#include "firmware/common/selftest.hpp"

namespace adcs::fw {

void SelfTest::check(bool ok, const char* name) {
  ++checks_;
  if (!ok) {
    ++failures_;
    out_.print("  FAIL ");
    out_.println(name);
  }
}

std::uint32_t SelfTest::finish(const char* board) {
  out_.print("SELFTEST ");
  out_.print(board);
  out_.print(failures_ == 0 ? " PASS" : " FAIL");
  out_.print(" checks=");
  out_.print_uint(checks_);
  out_.print(" failures=");
  out_.print_uint(failures_);
  out_.print("\n");
  return failures_;
}

}  // namespace adcs::fw

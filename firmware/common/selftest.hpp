// Board self-test: the core-library checks, run on the target under QEMU (and on host by
// tests/unit/firmware) so that the same numbers are verified by the cross compiler's code.
// Integer/fixed-point checks run on both boards; float checks only on ADCS2 (ADCS1 is
// float-free by design and its image may not contain a float routine).
#pragma once
#include <cstdint>

#include "hal/console.hpp"

namespace adcs::fw {

class SelfTest {
 public:
  explicit SelfTest(hal::Console& out) : out_(out) {}

  /// Records one check; prints a line only on failure (and a summary at the end).
  void check(bool ok, const char* name);
  /// Prints "SELFTEST <board> PASS|FAIL checks=N failures=M" and returns failures.
  std::uint32_t finish(const char* board);

  std::uint32_t checks() const { return checks_; }
  std::uint32_t failures() const { return failures_; }
  hal::Console& console() { return out_; }

 private:
  hal::Console& out_;
  std::uint32_t checks_ = 0;
  std::uint32_t failures_ = 0;
};

/// Q-format arithmetic, rounding and saturation edges; integer square root.
void selftest_fixed_point(SelfTest& t);
/// StaticVector / RingBuffer capacity behaviour, Result/Status.
void selftest_containers(SelfTest& t);
/// Scheduler release times and overrun accounting.
void selftest_scheduler(SelfTest& t);
/// Quaternion convention (+90° about z), compose vs DCM, Euler 1-2-3, in float and double.
/// ADCS2 only.
void selftest_quaternion(SelfTest& t);

}  // namespace adcs::fw

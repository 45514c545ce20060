// Two test tiers from one test source:
//  * `./adcs test` (CI) runs each acceptance test at reduced size;
//  * `./adcs verify` sets ADCS_VERIFY=1, runs the same tests at full size, and collects the
//    "VERIFY|item|measured|target|PASS" lines they print into its table.
// Tests still assert: report() only makes the measured number visible.
#pragma once
#include <cstdio>
#include <cstdlib>

namespace adcs::test {

/// True under `./adcs verify` (full acceptance size).
inline bool full_size() {
  const char* e = std::getenv("ADCS_VERIFY");
  return e != nullptr && e[0] == '1';
}

/// ci_count in CI, full_count under `./adcs verify`.
template <class T>
T scaled(T ci_count, T full_count) { return full_size() ? full_count : ci_count; }

/// One row of the verify table: item id, measured value, target (text), pass.
inline void report(const char* item, double measured, const char* unit, const char* target, bool pass) {
  std::printf("VERIFY|%s|%.6g %s|%s|%s|%s\n", item, measured, unit, target, pass ? "PASS" : "FAIL",
              full_size() ? "full" : "reduced");
  std::fflush(stdout);
}

}  // namespace adcs::test

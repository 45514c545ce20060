// NEGATIVE RUN CHECK: a self-test that fails. Its image must make qemu-system-arm exit
// non-zero, proving that a failing board self-test cannot look like a pass.
#include "firmware/common/selftest.hpp"

namespace adcs::fw {
void selftest_fixed_point(SelfTest& t) { t.check(false, "deliberate failure"); }
}  // namespace adcs::fw

// NEGATIVE BUILD CHECK: a float operation in ADCS1 flight code. Linking this into the ADCS1
// image must fail (toolchains/check_image.sh: "floating point on ADCS1").
#include "firmware/common/selftest.hpp"

namespace adcs::fw {
namespace {
volatile float g_gain = 1.5F;
volatile int g_counts = 7;
}  // namespace
void selftest_fixed_point(SelfTest& t) {
  const float scaled = g_gain * static_cast<float>(g_counts);
  t.check(scaled > 10.0F, "float");
}
}  // namespace adcs::fw

// NEGATIVE BUILD CHECK: a flight source that allocates. Linking this into a board image
// must fail (toolchains/check_image.sh: "heap use"). Built only by `./adcs test`, which
// expects the failure; never part of a real image.
#include "firmware/common/selftest.hpp"

namespace adcs::fw {
namespace {
int* volatile g_escape = nullptr;  // the allocation escapes, so it cannot be optimised away
}
void selftest_fixed_point(SelfTest& t) {
  g_escape = new int(5);
  t.check(*g_escape == 5, "heap");
}
}  // namespace adcs::fw

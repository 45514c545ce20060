// Core-library kernels for the target benchmark: fixed point on both boards, quaternion
// math in float on ADCS2 only (the ADCS1 image must stay float-free).
#include "bench/target/kernels.hpp"
#include "common/fixed/q_format.hpp"

namespace adcs::bench {
namespace {

using Q16 = fixed::Q<16>;
volatile std::int32_t g_raw_a = 123456, g_raw_b = -98765;

void q16_mul(void* /*ctx*/) {
  const Q16 r = Q16::from_raw(g_raw_a) * Q16::from_raw(g_raw_b);
  do_not_optimize(r);
}
void q16_div(void* /*ctx*/) {
  const Q16 r = Q16::from_raw(g_raw_a) / Q16::from_raw(g_raw_b);
  do_not_optimize(r);
}
void q16_sqrt(void* /*ctx*/) {
  const Q16 r = fixed::sqrt(Q16::from_raw(g_raw_a));
  do_not_optimize(r);
}

}  // namespace

void run_fixed_kernels(TargetBench& b) {
  b.run({"q16_mul", &q16_mul, nullptr, 1000});
  b.run({"q16_div", &q16_div, nullptr, 1000});
  b.run({"q16_sqrt", &q16_sqrt, nullptr, 200});
}

}  // namespace adcs::bench

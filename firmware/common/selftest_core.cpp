// Integer and fixed-point self-tests (both boards). Expected values are exact and
// hand-derived; see tests/unit/common/fixed_test.cpp for the wider host versions.
#include "common/containers/ring_buffer.hpp"
#include "common/containers/static_vector.hpp"
#include "common/core/status.hpp"
#include "common/fixed/q_format.hpp"
#include "firmware/common/scheduler.hpp"
#include "firmware/common/selftest.hpp"

namespace adcs::fw {

using fixed::Q;

void selftest_fixed_point(SelfTest& t) {
  using Q16 = Q<16>;
  const Q16 three = Q16::from_int(3), quarter = Q16::from_ratio(1, 4);
  t.check((three + quarter).raw() == 212992, "q16 add 3.25");
  t.check((three * quarter).raw() == 49152, "q16 mul 0.75");
  t.check((three / quarter).raw() == 12 * 65536, "q16 div 12");
  t.check((Q16::from_raw(3) * Q16::from_ratio(1, 2)).raw() == 2, "q16 mul rounds to nearest");
  t.check((Q16::from_raw(-3) * Q16::from_ratio(1, 2)).raw() == -2, "q16 mul rounds symmetric");
  t.check(Q16::from_ratio(2, 3).raw() == 43691, "q16 ratio 2/3");
  const std::uint32_t sat0 = fixed::saturation_count();
  t.check(Q16::max() + Q16::from_raw(1) == Q16::max(), "q16 add saturates high");
  t.check(Q16::min() - Q16::from_raw(1) == Q16::min(), "q16 sub saturates low");
  t.check(-Q16::min() == Q16::max(), "q16 negate min saturates");
  t.check(Q16::from_int(300) * Q16::from_int(-300) == Q16::min(), "q16 mul saturates");
  t.check(Q16::from_int(1) / Q16::from_raw(0) == Q16::max(), "q16 div by zero saturates");
  t.check(fixed::saturation_count() - sat0 == 5U, "saturation counter");
  t.check(Q16::from_int(200).as<24>() == Q<24>::max(), "format change saturates");
  t.check(Q<24>::from_ratio(1, 3).as<16>().raw() == 21845, "format change rounds");
  t.check(fixed::sqrt(Q16::from_int(2)).raw() == 92681, "q16 sqrt(2)");  // floor(1.41421356*65536)
  t.check(fixed::isqrt64(0xFFFFFFFFFFFFFFFFULL) == 0xFFFFFFFFU, "isqrt64 max");
}

void selftest_containers(SelfTest& t) {
  StaticVector<int, 2> v;
  t.check(v.push_back(1) && v.push_back(2) && !v.push_back(3), "static vector capacity");
  RingBuffer<int, 3> r;
  for (int i = 0; i < 10; ++i) {
    r.push_overwrite(i);
  }
  int out = -1;
  t.check(r.size() == 3U && r.overwrites() == 7U, "ring overwrite count");
  t.check(r.pop(out) && out == 7, "ring fifo order");
  const Result<int> bad(Status::OutOfRange);
  t.check(!bad.ok() && bad.value_or(-1) == -1, "result carries status");
}

namespace {
struct Counter {
  int calls = 0;
};
void count_slot(void* ctx, TimeUs /*now*/) { ++static_cast<Counter*>(ctx)->calls; }
}  // namespace

void selftest_scheduler(SelfTest& t) {
  Scheduler<2> s;
  Counter fast, slow;
  t.check(ok(s.add("control", 100000, 0, &count_slot, &fast)), "add 10 Hz slot");
  t.check(ok(s.add("estimation", 1000000, 50000, &count_slot, &slow)), "add 1 Hz slot");
  for (TimeUs now = 0; now < 2000000; now += 10000) {
    (void)s.run_due(now);
  }
  t.check(fast.calls == 20 && slow.calls == 2, "10 Hz / 1 Hz release counts over 2 s");
  (void)s.run_due(2500000);  // 500 ms late for the 10 Hz slot: runs once, counts overruns
  t.check(fast.calls == 21 && s.slot(0).overruns == 5U, "late slot runs once and counts overruns");
}

}  // namespace adcs::fw

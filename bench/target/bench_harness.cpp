#include "bench/target/bench_harness.hpp"

#include "hal/cortexm/systick.hpp"

namespace adcs::bench {
namespace {

// Exactly 2 instructions per iteration (subs + taken/not-taken bne).
__attribute__((noinline)) void spin(std::uint32_t iterations) {
  __asm__ volatile(
      ".syntax unified\n"
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+l"(iterations)
      :
      : "cc");
}

void empty_kernel(void* /*ctx*/) {}

}  // namespace

void TargetBench::calibrate() {
  constexpr std::uint32_t kIterations = 2000000;
  const std::uint64_t t0 = hal::systick_ticks();
  spin(kIterations);
  const std::uint64_t t1 = hal::systick_ticks();
  const std::uint64_t ticks = t1 - t0;
  milli_ipt_ = ticks == 0 ? 1000 : (std::uint64_t{2} * kIterations * 1000U + ticks / 2) / ticks;
  out_.print("BENCH_CALIBRATION instructions_per_tick_x1000 ");
  out_.print_uint(milli_ipt_);
  out_.print("\n");
}

std::uint64_t TargetBench::ticks_for(KernelFn fn, void* ctx, std::uint32_t reps) {
  const std::uint64_t t0 = hal::systick_ticks();
  for (std::uint32_t i = 0; i < reps; ++i) {
    fn(ctx);
  }
  return hal::systick_ticks() - t0;
}

void TargetBench::run(const Kernel& k) {
  const std::uint64_t with = ticks_for(k.fn, k.ctx, k.reps);
  const std::uint64_t without = ticks_for(&empty_kernel, nullptr, k.reps);
  const std::uint64_t net = with > without ? with - without : 0;
  // instructions per call, in tenths: net ticks * ipt / reps
  const std::uint64_t tenths = (net * milli_ipt_ / 100U + k.reps / 2U) / k.reps;
  out_.print("BENCH ");
  out_.print(k.name);
  out_.print(" ");
  out_.print_uint(tenths / 10U);
  out_.print(".");
  out_.print_uint(tenths % 10U);
  out_.print("\n");
}

}  // namespace adcs::bench

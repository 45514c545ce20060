// Deterministic instruction counts on the QEMU boards.
//
// QEMU runs the image with -icount shift=0: every guest instruction advances virtual time by
// exactly 1 ns, and SysTick (processor clock) counts that virtual time. A calibration loop of
// known length gives instructions per SysTick tick; a kernel run `reps` times, minus the same
// loop with an empty body, gives instructions per call. Same numbers on every run, whatever
// else the host is doing. Integer arithmetic only (ADCS1 has no float).
#pragma once
#include <cstdint>

#include "hal/console.hpp"

namespace adcs::bench {

using KernelFn = void (*)(void* ctx);

struct Kernel {
  const char* name;
  KernelFn fn;
  void* ctx;
  std::uint32_t reps;
};

class TargetBench {
 public:
  explicit TargetBench(hal::Console& out) : out_(out) {}

  /// Measures instructions per SysTick tick with a loop of 2 instructions per iteration.
  void calibrate();
  /// Prints "BENCH <name> <instructions per call>" (rounded to 0.1 as integer tenths).
  void run(const Kernel& k);
  std::uint64_t milli_instructions_per_tick() const { return milli_ipt_; }

 private:
  std::uint64_t ticks_for(KernelFn fn, void* ctx, std::uint32_t reps);

  hal::Console& out_;
  std::uint64_t milli_ipt_ = 1000;  //!< [1e-3 instructions / tick]
};

/// Keeps a value alive so the optimiser cannot delete the kernel's work.
template <class T>
inline void do_not_optimize(const T& value) {
  __asm__ volatile("" : : "r"(&value) : "memory");
}

}  // namespace adcs::bench

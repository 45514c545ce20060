// Cooperative scheduler: fixed table of periodic slots, run to completion, no preemption.
// The board's main loop calls run_due(now) as often as it can; every slot whose release
// time has come runs once (a late slot runs once, then is re-phased — it never bursts).
// The watchdog is kicked by the caller only if all_ran_since_last_check() says so.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"

namespace adcs::fw {

using SlotFn = void (*)(void* ctx, TimeUs now_us);

struct Slot {
  const char* name = "";
  TimeUs period_us = 0;   //!< [us]
  TimeUs offset_us = 0;   //!< [us] phase of the first release
  SlotFn fn = nullptr;
  void* ctx = nullptr;
  // run-time bookkeeping
  TimeUs next_us = 0;
  std::uint32_t runs = 0;
  std::uint32_t overruns = 0;  //!< releases missed because the slot started late
  bool ran_since_check = false;
};

template <std::size_t N>
class Scheduler {
 public:
  /// Adds a slot; NoResource when the table is full, InvalidArgument for a zero period.
  Status add(const char* name, TimeUs period_us, TimeUs offset_us, SlotFn fn, void* ctx) {
    if (count_ >= N) {
      return Status::NoResource;
    }
    if (period_us == 0 || fn == nullptr) {
      return Status::InvalidArgument;
    }
    Slot& s = slots_[count_++];
    s.name = name;
    s.period_us = period_us;
    s.offset_us = offset_us;
    s.fn = fn;
    s.ctx = ctx;
    s.next_us = offset_us;
    return Status::Ok;
  }

  /// Runs every due slot once, in table order. Returns how many ran.
  std::size_t run_due(TimeUs now_us) {
    std::size_t ran = 0;
    for (std::size_t i = 0; i < count_; ++i) {
      Slot& s = slots_[i];
      if (now_us < s.next_us) {
        continue;
      }
      s.fn(s.ctx, now_us);
      ++s.runs;
      ++ran;
      s.ran_since_check = true;
      const TimeUs late = now_us - s.next_us;
      const TimeUs missed = late / s.period_us;
      s.overruns += static_cast<std::uint32_t>(missed);
      s.next_us += (missed + 1U) * s.period_us;
    }
    return ran;
  }

  /// Earliest next release time (the board may sleep until then).
  TimeUs next_release_us() const {
    TimeUs next = ~TimeUs{0};
    for (std::size_t i = 0; i < count_; ++i) {
      next = slots_[i].next_us < next ? slots_[i].next_us : next;
    }
    return next;
  }

  /// True if every slot ran at least once since the previous call (watchdog policy).
  bool all_ran_since_last_check() {
    bool all = count_ > 0;
    for (std::size_t i = 0; i < count_; ++i) {
      all = all && slots_[i].ran_since_check;
      slots_[i].ran_since_check = false;
    }
    return all;
  }

  const Slot& slot(std::size_t i) const { return slots_[i]; }
  std::size_t size() const { return count_; }

 private:
  Slot slots_[N]{};
  std::size_t count_ = 0;
};

}  // namespace adcs::fw

// What both board applications share: the slot table (10 Hz control, 1 Hz estimation or
// housekeeping), cycle counters, and the watchdog policy (kick only when every slot ran).
// Board-specific work lives in Adcs1App / Adcs2App, which provide the two slot bodies.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "firmware/common/scheduler.hpp"
#include "hal/clock.hpp"
#include "hal/watchdog.hpp"

namespace adcs::fw {

constexpr TimeUs kControlPeriodUs = 100000;      //!< [us] 10 Hz control slot (seed 001 §3.4.3)
constexpr TimeUs kSlowPeriodUs = 1000000;        //!< [us] 1 Hz estimation slot (seed 001 §6.3)
constexpr TimeUs kSlowOffsetUs = 50000;          //!< [us] keeps the 1 Hz slot off the 10 Hz edge
constexpr TimeUs kWatchdogCheckUs = 2000000;     //!< [us] every slot must have run in this window
constexpr std::uint32_t kWatchdogTimeoutMs = 5000;  //!< [ms] > 2 check windows: one missed check resets

struct AppCounters {
  std::uint32_t control_cycles = 0;
  std::uint32_t slow_cycles = 0;
  std::uint32_t watchdog_kicks = 0;
  std::uint32_t watchdog_withheld = 0;  //!< checks where some slot had not run
};

class BoardApp {
 public:
  struct Slots {
    const char* slow_name;  //!< "estimation" (ADCS2) or "housekeeping" (ADCS1)
    SlotFn control;         //!< 10 Hz
    SlotFn slow;            //!< 1 Hz
    void* ctx;
  };

  BoardApp(hal::Clock& clock, const Slots& slots) : clock_(clock), slots_(slots) {}

  /// The board's independent watchdog (nullptr: none). Started by init(), kicked only when
  /// every slot ran since the previous check; a hung slot therefore resets the board.
  void set_watchdog(hal::Watchdog* wd) { watchdog_ = wd; }
  Status init();
  /// One pass of the main loop: runs due slots, applies the watchdog policy.
  void poll() { poll_at(clock_.now_us()); }
  /// Same with the time already read by the caller (one clock read per main-loop pass).
  void poll_at(TimeUs now_us);
  const AppCounters& counters() const { return counters_; }
  AppCounters& counters() { return counters_; }

 private:
  hal::Clock& clock_;
  hal::Watchdog* watchdog_ = nullptr;
  Slots slots_;
  Scheduler<4> scheduler_;
  AppCounters counters_;
  TimeUs next_watchdog_check_us_ = kWatchdogCheckUs;
};

}  // namespace adcs::fw

#include "firmware/common/board_app.hpp"

namespace adcs::fw {

Status BoardApp::init() {
  const Status a = scheduler_.add("control", kControlPeriodUs, 0, slots_.control, slots_.ctx);
  if (!ok(a)) {
    return a;
  }
  return scheduler_.add(slots_.slow_name, kSlowPeriodUs, kSlowOffsetUs, slots_.slow, slots_.ctx);
}

void BoardApp::poll_at(TimeUs now) {
  (void)scheduler_.run_due(now);
  if (now >= next_watchdog_check_us_) {
    next_watchdog_check_us_ = now + kWatchdogCheckUs;
    if (scheduler_.all_ran_since_last_check()) {
      ++counters_.watchdog_kicks;  // the board's watchdog driver is kicked here (issue F)
    } else {
      ++counters_.watchdog_withheld;
    }
  }
}

}  // namespace adcs::fw

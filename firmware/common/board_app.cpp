#include "firmware/common/board_app.hpp"

namespace adcs::fw {

Status BoardApp::init() {
  if (watchdog_ != nullptr) watchdog_->start(kWatchdogTimeoutMs);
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
      ++counters_.watchdog_kicks;
      if (watchdog_ != nullptr) watchdog_->kick();
    } else {
      ++counters_.watchdog_withheld;
    }
  }
}

}  // namespace adcs::fw

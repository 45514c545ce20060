#include "can_protocol/bus_monitor.hpp"

namespace adcs::csp {

bool BusMonitor::update(const hal::CanErrorCounters& ec, std::uint64_t now_us,
                        IfCounters& c) {
  const bool off_now = ec.state == hal::CanBusState::BusOff;
  const bool was_off = health_ == BusHealth::BusOff || health_ == BusHealth::Recovering;
  if (off_now && !was_off) {
    health_ = BusHealth::BusOff;
    since_us_ = now_us;
    ++c.busoff_events;
    ++run_;
    if (run_ >= cfg_.escalate_after) {
      escalated_ = true;
    }
    return false;
  }
  if (off_now) {
    const std::uint64_t ref = health_ == BusHealth::BusOff ? since_us_ : requested_us_;
    if (now_us - ref >= cfg_.recovery_delay_us) {
      health_ = BusHealth::Recovering;
      requested_us_ = now_us;
      ++c.recoveries;
      return true;
    }
    return false;
  }
  const BusHealth next =
      ec.state == hal::CanBusState::ErrorPassive ? BusHealth::Passive : BusHealth::Active;
  if (was_off || next != health_) {
    if (next == BusHealth::Passive && health_ == BusHealth::Active) {
      ++c.error_passive_events;
    }
    health_ = next;
    since_us_ = now_us;
  }
  if (health_ == BusHealth::Active && now_us - since_us_ >= cfg_.stable_us) {
    run_ = 0;
  }
  return false;
}

}  // namespace adcs::csp

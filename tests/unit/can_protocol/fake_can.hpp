// Test double for hal::CanController: a bounded frame queue per direction plus settable
// error counters. Two of them can be wired as a bus with Bus::pump().
#pragma once
#include <cstddef>

#include "hal/can.hpp"

namespace adcs::csp::test {

class FakeCan final : public hal::CanController {
 public:
  static constexpr std::size_t kDepth = 256;
  Status send(const hal::CanFrame& f) override {
    if (tx_n >= tx_limit || tx_n >= kDepth) {
      return Status::Busy;
    }
    tx[tx_n++] = f;
    return Status::Ok;
  }
  Status receive(hal::CanFrame& f) override {
    if (rx_head == rx_n) {
      return Status::NotReady;
    }
    f = rx[rx_head++];
    return Status::Ok;
  }
  hal::CanErrorCounters error_counters() const override { return ec; }
  void request_recovery() override { ++recovery_requests; }

  void inject(const hal::CanFrame& f) {
    if (rx_n < kDepth) rx[rx_n++] = f;
  }
  void reset_rx() { rx_head = rx_n = 0; }

  hal::CanFrame tx[kDepth]{};
  std::size_t tx_n = 0;
  std::size_t tx_limit = kDepth;
  hal::CanFrame rx[kDepth]{};
  std::size_t rx_n = 0;
  std::size_t rx_head = 0;
  hal::CanErrorCounters ec{};
  int recovery_requests = 0;
};

/// Move everything a sent into b's receive queue (and clear a's transmit log).
inline void pump(FakeCan& a, FakeCan& b) {
  b.reset_rx();
  for (std::size_t i = 0; i < a.tx_n; ++i) b.inject(a.tx[i]);
  a.tx_n = 0;
}

}  // namespace adcs::csp::test

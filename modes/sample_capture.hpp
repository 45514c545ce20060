// SAMPLE capture buffer (Table H.1 ADCS2_SAMPLE_0001: "samples 0001 seconds of data and puts
// it in a buffer", 0000-6000 s): time-stamped records in RAM, bounded by Capacity. The record
// period is 1 s, or longer when DURATION does not fit: period = ceil(duration / Capacity) s,
// so the whole requested span is covered. Flight code: no heap, bounded.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "modes/ring_log.hpp"

namespace adcs::modes {

template <std::size_t Capacity>
class SampleCapture {
  static_assert(Capacity > 0u, "empty capture");

 public:
  /// Restart: DURATION seconds from now_ms (0 stops and empties the buffer).
  void start(std::uint16_t duration_s, std::uint64_t now_ms) {
    count_ = 0;
    duration_s_ = duration_s;
    period_ms_ = 1000u * ((duration_s + Capacity - 1u) / Capacity);
    if (period_ms_ < 1000u) {
      period_ms_ = 1000u;
    }
    start_ms_ = now_ms;
    next_ms_ = now_ms;
    active_ = duration_s > 0u;
  }
  /// Whether a record is due at now_ms (also ends the capture after DURATION).
  bool due(std::uint64_t now_ms) {
    if (active_ && (now_ms >= start_ms_ + 1000u * static_cast<std::uint64_t>(duration_s_) || count_ >= Capacity)) {
      active_ = false;
    }
    return active_ && now_ms >= next_ms_;
  }
  /// Store one record (seq = its index + 1); call when due().
  void push(const std::uint8_t (&payload)[kLogPayload], std::uint64_t now_ms) {
    if (count_ >= Capacity) {
      return;
    }
    LogRecord& r = rows_[count_];
    r.seq = static_cast<std::uint32_t>(++count_);
    std::memcpy(r.payload, payload, kLogPayload);
    next_ms_ = now_ms + period_ms_;
  }

  bool active() const { return active_; }
  std::size_t count() const { return count_; }
  std::uint32_t period_ms() const { return period_ms_; }  //!< [ms]
  const LogRecord& at(std::size_t i) const { return rows_[i < Capacity ? i : 0u]; }
  static constexpr std::size_t capacity() { return Capacity; }

 private:
  LogRecord rows_[Capacity]{};
  std::size_t count_ = 0;
  std::uint16_t duration_s_ = 0;
  std::uint32_t period_ms_ = 1000;
  std::uint64_t start_ms_ = 0;
  std::uint64_t next_ms_ = 0;
  bool active_ = false;
};

}  // namespace adcs::modes

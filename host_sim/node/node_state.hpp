// RAM state of a bare CSP node besides the mode machine and the parameter store
// (node_core.hpp): the on-board UTC, the last TLE, SAMPLE and the housekeeping buffer,
// test_gain. Flight code.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/dictionary/decoder.hpp"

namespace adcs::node {

inline constexpr std::size_t kNumTelemetry = dict::count_of(dict::kTelemetry);
inline constexpr std::size_t kNumBuffers = dict::count_of(dict::kBuffers);
inline constexpr std::size_t kMaxBufferRows = 64;    //!< per buffer
inline constexpr std::size_t kMaxRowBytes = 32;      //!< per row

/// Bytes of one row of buffer b (sum of its columns' wire sizes).
constexpr std::size_t row_bytes(const dict::BufferSpec& b) {
  std::size_t n = 0;
  for (std::size_t c = 0; c < b.n_cols; ++c) {
    n += dict::wire_size(dict::kTelemetry[dict::kBufferColumns[b.first_col + c]].type);
  }
  return n;
}

constexpr bool buffers_fit() {
  for (const dict::BufferSpec& b : dict::kBuffers) {
    if (b.rows == 0u || b.rows > kMaxBufferRows || row_bytes(b) == 0u || row_bytes(b) > kMaxRowBytes) {
      return false;
    }
  }
  return true;
}
static_assert(buffers_fit(), "a dictionary buffer exceeds the node's storage");

/// Ring of fixed-size encoded rows.
struct RowRing {
  std::uint8_t rows[kMaxBufferRows][kMaxRowBytes]{};
  std::size_t head = 0;   //!< oldest row
  std::size_t count = 0;
  void clear() { head = count = 0; }
  std::uint8_t* push(std::size_t capacity) {
    if (capacity == 0u || capacity > kMaxBufferRows) {
      return rows[0];  // unreachable for dictionary buffers (static_assert above)
    }
    if (count < capacity) {
      return rows[(head + count++) % capacity];
    }
    std::uint8_t* r = rows[head];
    head = (head + 1) % capacity;
    return r;
  }
  const std::uint8_t* at(std::size_t i, std::size_t capacity) const {
    return capacity == 0u ? rows[0] : rows[(head + i) % capacity];
  }
};

struct NodeState {
  bool time_valid = false;
  std::uint64_t sync_unix_ms = 0;  //!< [ms] UTC at sync_at_us
  std::uint64_t sync_at_us = 0;    //!< [us] uptime of the last TIME_SYNC
  std::uint8_t tle[2 * dict::kTleLineLen]{};
  bool tle_valid = false;
  std::uint8_t tle_epoch_year = 0;        //!< two-digit year of the TLE epoch
  std::uint32_t tle_epoch_day_x1e3 = 0;   //!< day of year x 1000
  std::uint32_t sample_remaining_s = 0;   //!< [s] SAMPLE still recording
  bool sample_requested = false;          //!< SAMPLE accepted, not yet started
  std::uint16_t sample_request = 0;       //!< [s] its duration
  RowRing buffers[kNumBuffers]{};
  dict::Value test_gain{};                //!< test parameter (RAM only; NodeCore sets the default)

  /// [ms] UTC now, 0 before the first TIME_SYNC.
  std::uint64_t unix_ms(std::uint64_t now_us) const {
    return time_valid ? sync_unix_ms + (now_us - sync_at_us) / 1000u : 0u;
  }
};

}  // namespace adcs::node

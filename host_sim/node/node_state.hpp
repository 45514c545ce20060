// RAM state of the CSP node besides the application's (fw::AppTcTarget keeps the UTC, the
// TLE, the SAMPLE request, test_gain): SAMPLE progress and the housekeeping buffers.
// Flight code.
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
  std::uint32_t sample_remaining_s = 0;   //!< [s] SAMPLE still recording
  RowRing buffers[kNumBuffers]{};
};

}  // namespace adcs::node

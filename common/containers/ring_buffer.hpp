// FIFO ring buffer with fixed capacity N stored inline (no heap).
// push() on a full buffer returns false; push_overwrite() drops the oldest element instead
// (used for logs and measurement windows) and counts the overwrite.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/assert.hpp"

namespace adcs {

template <class T, std::size_t N>
class RingBuffer {
  static_assert(N > 0, "RingBuffer needs capacity");

 public:
  [[nodiscard]] bool push(const T& v) {
    if (count_ == N) {
      return false;
    }
    data_[(head_ + count_) % N] = v;
    ++count_;
    return true;
  }
  void push_overwrite(const T& v) {
    if (count_ == N) {
      head_ = (head_ + 1) % N;
      --count_;
      ++overwrites_;
    }
    data_[(head_ + count_) % N] = v;
    ++count_;
  }
  [[nodiscard]] bool pop(T& out) {
    if (count_ == 0) {
      return false;
    }
    out = data_[head_];
    head_ = (head_ + 1) % N;
    --count_;
    return true;
  }
  /// i-th oldest element (0 = oldest).
  const T& operator[](std::size_t i) const {
    ADCS_ASSERT(i < count_);
    return data_[(head_ + i) % N];
  }
  const T& newest() const {
    ADCS_ASSERT(count_ > 0);
    return data_[(head_ + count_ - 1) % N];
  }
  void clear() { head_ = count_ = 0; }
  std::size_t size() const { return count_; }
  static constexpr std::size_t capacity() { return N; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == N; }
  std::uint32_t overwrites() const { return overwrites_; }

 private:
  T data_[N]{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint32_t overwrites_ = 0;
};

}  // namespace adcs

// Vector with fixed capacity N stored inline: the flight-code replacement for std::vector.
// push_back() on a full vector returns false and changes nothing.
#pragma once
#include <cstddef>

#include "common/core/assert.hpp"

namespace adcs {

template <class T, std::size_t N>
class StaticVector {
 public:
  static constexpr std::size_t kCapacity = N;

  [[nodiscard]] bool push_back(const T& v) {
    if (size_ >= N) {
      return false;
    }
    data_[size_++] = v;
    return true;
  }
  [[nodiscard]] bool pop_back() {
    if (size_ == 0) {
      return false;
    }
    --size_;
    return true;
  }
  void clear() { size_ = 0; }
  /// Removes element i, keeping order (O(n)). Returns false if i is out of range.
  [[nodiscard]] bool erase(std::size_t i) {
    if (i >= size_) {
      return false;
    }
    for (std::size_t k = i; k + 1 < size_; ++k) {
      data_[k] = data_[k + 1];
    }
    --size_;
    return true;
  }

  std::size_t size() const { return size_; }
  static constexpr std::size_t capacity() { return N; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }

  T& operator[](std::size_t i) {
    ADCS_ASSERT(i < size_);
    return data_[i];
  }
  const T& operator[](std::size_t i) const {
    ADCS_ASSERT(i < size_);
    return data_[i];
  }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }

 private:
  T data_[N]{};
  std::size_t size_ = 0;
};

}  // namespace adcs

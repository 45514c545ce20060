// Bounded FIFO of machine events for the log and telemetry (seed 001 App. H.1.1: "State
// transitions (output to LOG)", errors, warnings). When full, the oldest event is dropped and
// counted: the newest state of the machine is what the ground needs most.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::modes {

template <class E, std::size_t N>
class EventQueue {
  static_assert(N > 0, "capacity");

 public:
  void push(const E& e) {
    if (count_ == N) {
      head_ = (head_ + 1) % N;
      --count_;
      ++dropped_;
    }
    buf_[(head_ + count_) % N] = e;
    ++count_;
  }
  /// Oldest event; false when empty.
  bool pop(E& out) {
    if (count_ == 0) return false;
    out = buf_[head_];
    head_ = (head_ + 1) % N;
    --count_;
    return true;
  }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  std::uint32_t dropped() const { return dropped_; }  //!< events lost to overflow
  static constexpr std::size_t capacity() { return N; }

 private:
  E buf_[N]{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint32_t dropped_ = 0;
};

}  // namespace adcs::modes

// Byte reader for the libFuzzer harnesses: takes fields off the front of the fuzzer's input
// and yields zeros once it is exhausted, so every input is a valid (if short) scenario.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace adcs::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  bool empty() const { return n_ == 0; }
  std::uint8_t u8() {
    if (n_ == 0) {
      return 0;
    }
    --n_;
    return *p_++;
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() << 8 | u8()); }
  std::uint32_t u32() {
    const std::uint32_t hi = u16();
    return hi << 16 | u16();
  }
  void bytes(std::uint8_t* out, std::size_t k) {
    for (std::size_t i = 0; i < k; ++i) {
      out[i] = u8();
    }
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

/// A violated property is a crash for libFuzzer (the input is saved as a reproducer).
#define FUZZ_CHECK(cond) \
  do {                   \
    if (!(cond)) {       \
      std::abort();      \
    }                    \
  } while (0)

}  // namespace adcs::fuzz

// HAL: text console (semihosting on the QEMU boards, stdout on host). Integer formatting
// only, so ADCS1 needs no float routine and nothing needs printf (which would pull in malloc).
#pragma once
#include <cstdint>

namespace adcs::hal {

class Console {
 public:
  virtual void write(const char* text) = 0;

  void print(const char* text) { write(text); }
  void print_int(std::int64_t v);
  void print_uint(std::uint64_t v);
  void print_hex(std::uint64_t v, int digits);
  void println(const char* text) {
    write(text);
    write("\n");
  }

 protected:
  ~Console() = default;
};

}  // namespace adcs::hal

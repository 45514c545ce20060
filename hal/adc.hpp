// HAL: analog-to-digital converter, raw counts per channel.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

class Adc {
 public:
  virtual Status read(std::uint8_t channel, std::uint16_t& counts) = 0;
  virtual std::uint8_t resolution_bits() const = 0;
  virtual std::uint32_t reference_uV() const = 0;  //!< [uV] full-scale reference

 protected:
  ~Adc() = default;
};

}  // namespace adcs::hal

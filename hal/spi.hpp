// HAL: SPI master. One full-duplex transfer with chip select asserted throughout.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

class SpiMaster {
 public:
  /// tx or rx may be nullptr (send zeros / discard). cs selects the device.
  virtual Status transfer(std::uint8_t cs, const std::uint8_t* tx, std::uint8_t* rx,
                          std::size_t len) = 0;

 protected:
  ~SpiMaster() = default;
};

}  // namespace adcs::hal

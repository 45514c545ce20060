// HAL: I2C master (7-bit addresses). Transfers are blocking with a timeout chosen by the
// implementation; a NACK or bus error returns Status::Io, nothing is retried here.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

class I2cMaster {
 public:
  virtual Status write(std::uint8_t addr7, const std::uint8_t* data, std::size_t len) = 0;
  virtual Status read(std::uint8_t addr7, std::uint8_t* data, std::size_t len) = 0;
  /// Write then repeated-start read (register access).
  virtual Status write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t tx_len,
                            std::uint8_t* rx, std::size_t rx_len) = 0;

 protected:
  ~I2cMaster() = default;
};

}  // namespace adcs::hal

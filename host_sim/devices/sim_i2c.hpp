// I2C bus model: a hal::I2cMaster routing transfers by 7-bit address to device models.
// A transfer to an address with no device (or a device that NACKs) returns Status::Io, as the
// HAL specifies; nothing is retried. Fault injection: force NACKs per address.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/i2c.hpp"

namespace adcs::sim {

/// A device on the simulated bus. Returning false = NACK.
class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  virtual bool on_write(const std::uint8_t* data, std::size_t len) = 0;
  virtual bool on_read(std::uint8_t* data, std::size_t len) = 0;
};

class SimI2cBus final : public hal::I2cMaster {
 public:
  void attach(std::uint8_t addr7, I2cDevice* device);
  void set_forced_nack(std::uint8_t addr7, bool nack) { nack_[addr7 & 0x7F] = nack; }

  Status write(std::uint8_t addr7, const std::uint8_t* data, std::size_t len) override;
  Status read(std::uint8_t addr7, std::uint8_t* data, std::size_t len) override;
  Status write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t tx_len, std::uint8_t* rx,
                    std::size_t rx_len) override;

  std::uint64_t transfers() const { return transfers_; }
  std::uint64_t nacks() const { return nacks_; }

 private:
  I2cDevice* target(std::uint8_t addr7);
  std::array<I2cDevice*, 128> dev_{};
  std::array<bool, 128> nack_{};
  std::uint64_t transfers_ = 0;
  std::uint64_t nacks_ = 0;
};

}  // namespace adcs::sim

#include "host_sim/devices/sim_i2c.hpp"

namespace adcs::sim {

void SimI2cBus::attach(std::uint8_t addr7, I2cDevice* device) { dev_[addr7 & 0x7F] = device; }

I2cDevice* SimI2cBus::target(std::uint8_t addr7) {
  ++transfers_;
  if (addr7 > 0x7F || nack_[addr7] || dev_[addr7] == nullptr) {
    ++nacks_;
    return nullptr;
  }
  return dev_[addr7];
}

Status SimI2cBus::write(std::uint8_t addr7, const std::uint8_t* data, std::size_t len) {
  I2cDevice* d = target(addr7);
  if (d == nullptr || (len > 0 && data == nullptr)) return Status::Io;
  if (!d->on_write(data, len)) {
    ++nacks_;
    return Status::Io;
  }
  return Status::Ok;
}

Status SimI2cBus::read(std::uint8_t addr7, std::uint8_t* data, std::size_t len) {
  I2cDevice* d = target(addr7);
  if (d == nullptr || (len > 0 && data == nullptr)) return Status::Io;
  if (!d->on_read(data, len)) {
    ++nacks_;
    return Status::Io;
  }
  return Status::Ok;
}

Status SimI2cBus::write_read(std::uint8_t addr7, const std::uint8_t* tx, std::size_t tx_len, std::uint8_t* rx,
                             std::size_t rx_len) {
  const Status s = write(addr7, tx, tx_len);
  if (s != Status::Ok) return s;
  return read(addr7, rx, rx_len);
}

}  // namespace adcs::sim

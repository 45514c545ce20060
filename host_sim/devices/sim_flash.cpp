#include "host_sim/devices/sim_flash.hpp"

#include <algorithm>

namespace adcs::sim {

SimExternalFlash::SimExternalFlash(std::size_t sector_size, std::size_t sector_count)
    : sector_size_(sector_size), mem_(sector_size * sector_count, 0xFF), erases_(sector_count, 0) {}

Status SimExternalFlash::read(std::size_t addr, std::uint8_t* data, std::size_t len) {
  if (data == nullptr && len > 0) return Status::InvalidArgument;
  if (addr > mem_.size() || len > mem_.size() - addr) return Status::OutOfRange;
  std::copy_n(mem_.begin() + static_cast<std::ptrdiff_t>(addr), len, data);
  return Status::Ok;
}

Status SimExternalFlash::program(std::size_t addr, const std::uint8_t* data, std::size_t len) {
  if (data == nullptr && len > 0) return Status::InvalidArgument;
  if (addr > mem_.size() || len > mem_.size() - addr) return Status::OutOfRange;
  std::size_t n = len;
  if (cut_armed_) {
    cut_armed_ = false;
    n = std::min(cut_bytes_, len);
  }
  for (std::size_t i = 0; i < n; ++i) mem_[addr + i] &= data[i];  // NOR: bits only cleared
  return n == len ? Status::Ok : Status::Io;
}

Status SimExternalFlash::erase_sector(std::size_t sector) {
  if (sector >= erases_.size()) return Status::OutOfRange;
  ++erases_[sector];
  std::size_t n = sector_size_;
  if (cut_armed_) {
    cut_armed_ = false;
    n = std::min(cut_bytes_, sector_size_);
  }
  std::fill_n(mem_.begin() + static_cast<std::ptrdiff_t>(sector * sector_size_), n, std::uint8_t{0xFF});
  return n == sector_size_ ? Status::Ok : Status::Io;
}

}  // namespace adcs::sim

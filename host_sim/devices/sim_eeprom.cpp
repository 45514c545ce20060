#include "host_sim/devices/sim_eeprom.hpp"

#include <algorithm>

namespace adcs::sim {

SimEeprom::SimEeprom(std::size_t page_size, std::size_t page_count)
    : page_size_(page_size), page_count_(page_count), mem_(page_size * page_count, 0xFF), writes_(page_count, 0) {}

Status SimEeprom::read(std::size_t offset, std::uint8_t* data, std::size_t len) {
  if (data == nullptr && len > 0) return Status::InvalidArgument;
  if (offset > mem_.size() || len > mem_.size() - offset) return Status::OutOfRange;
  std::copy_n(mem_.begin() + static_cast<std::ptrdiff_t>(offset), len, data);
  return Status::Ok;
}

Status SimEeprom::write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) {
  if (data == nullptr && len > 0) return Status::InvalidArgument;
  if (offset > mem_.size() || len > mem_.size() - offset) return Status::OutOfRange;
  if (len == 0) return Status::Ok;
  if (offset / page_size_ != (offset + len - 1) / page_size_) return Status::InvalidArgument;
  ++writes_[offset / page_size_];
  std::size_t n = len;
  if (cut_armed_) {
    cut_armed_ = false;
    n = std::min(cut_bytes_, len);
    std::fill_n(mem_.begin() + static_cast<std::ptrdiff_t>(offset + n), len - n, std::uint8_t{0xFF});
  }
  std::copy_n(data, n, mem_.begin() + static_cast<std::ptrdiff_t>(offset));
  return n == len ? Status::Ok : Status::Io;
}

}  // namespace adcs::sim

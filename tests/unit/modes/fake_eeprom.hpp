// EEPROM fake behind hal::Nvm with the semantics of host_sim/devices/sim_eeprom.hpp: erased
// 0xFF; a power cut armed for the n-th next write_page stores only its first `bytes` bytes and
// leaves the rest of the written range erased, returns Io; bit flips; snapshots.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/nvm.hpp"

namespace adcs::modes::fakes {

class FakeEeprom final : public hal::Nvm {
 public:
  explicit FakeEeprom(std::size_t page_size = 64, std::size_t pages = 64)
      : ps_(page_size), pages_(pages), mem_(page_size * pages, 0xFF) {}
  std::size_t page_size() const override { return ps_; }
  std::size_t page_count() const override { return pages_; }
  Status read(std::size_t off, std::uint8_t* d, std::size_t n) override {
    if (off + n > mem_.size()) return Status::OutOfRange;
    for (std::size_t i = 0; i < n; ++i) d[i] = mem_[off + i];
    return Status::Ok;
  }
  Status write_page(std::size_t off, const std::uint8_t* d, std::size_t n) override {
    if (off + n > mem_.size() || n == 0 || off / ps_ != (off + n - 1) / ps_) return Status::InvalidArgument;
    ++writes_;
    if (dead_) return Status::Io;  // after a power cut nothing more is written
    std::size_t keep = n;
    const bool cut = cut_armed_ && cut_countdown_ == 0;
    if (cut_armed_ && cut_countdown_ > 0) --cut_countdown_;
    if (cut) keep = cut_bytes_ < n ? cut_bytes_ : n;
    for (std::size_t i = 0; i < n; ++i) mem_[off + i] = i < keep ? d[i] : 0xFF;
    if (cut) {
      cut_armed_ = false;
      dead_ = true;
      return Status::Io;
    }
    return Status::Ok;
  }
  /// Cut power during the (skip+1)-th next page write, keeping `bytes` bytes of it.
  void arm_cut(std::size_t skip, std::size_t bytes) {
    cut_armed_ = true;
    cut_countdown_ = skip;
    cut_bytes_ = bytes;
  }
  void revive() { dead_ = false; }
  void flip(std::size_t off, int bit) { mem_[off] ^= static_cast<std::uint8_t>(1U << bit); }
  std::uint64_t writes() const { return writes_; }
  std::vector<std::uint8_t>& raw() { return mem_; }

 private:
  std::size_t ps_, pages_;
  std::vector<std::uint8_t> mem_;
  std::uint64_t writes_ = 0;
  bool cut_armed_ = false, dead_ = false;
  std::size_t cut_countdown_ = 0, cut_bytes_ = 0;
};

}  // namespace adcs::modes::fakes

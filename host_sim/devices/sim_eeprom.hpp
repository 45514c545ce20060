// EEPROM model behind hal::Nvm: page writes, erased state 0xFF, fault injection
//  * power cut: the next write_page stores only its first `bytes_written` bytes, the rest of
//    the written range is left erased (0xFF, the cells were being programmed), returns Io;
//  * bit flips (radiation single-event upsets, seed 001 §3.5.1).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/nvm.hpp"

namespace adcs::sim {

class SimEeprom final : public hal::Nvm {
 public:
  SimEeprom(std::size_t page_size = 64, std::size_t page_count = 64);

  std::size_t page_size() const override { return page_size_; }
  std::size_t page_count() const override { return page_count_; }
  Status read(std::size_t offset, std::uint8_t* data, std::size_t len) override;
  Status write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) override;

  void inject_power_cut(std::size_t bytes_written) { cut_armed_ = true; cut_bytes_ = bytes_written; }
  bool power_cut_pending() const { return cut_armed_; }
  void flip_bit(std::size_t offset, int bit) { mem_.at(offset) ^= static_cast<std::uint8_t>(1U << bit); }
  std::uint64_t page_writes(std::size_t page) const { return writes_.at(page); }
  std::vector<std::uint8_t>& raw() { return mem_; }

 private:
  std::size_t page_size_, page_count_;
  std::vector<std::uint8_t> mem_;
  std::vector<std::uint64_t> writes_;
  bool cut_armed_ = false;
  std::size_t cut_bytes_ = 0;
};

}  // namespace adcs::sim

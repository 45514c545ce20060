// External NOR flash behind hal::ExternalFlash (the one-orbit log, ≈1.3 MB per seed 001
// §3.5.2/App. H): program only clears bits (new = old & data), erase_sector sets 0xFF.
// Default 2 MiB in 4 KiB sectors. Fault injection: power cut during program (first n bytes
// programmed, returns Io) or erase (sector left partly erased), bit flips, worn-out sectors.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/nvm.hpp"

namespace adcs::sim {

class SimExternalFlash final : public hal::ExternalFlash {
 public:
  SimExternalFlash(std::size_t sector_size = 4096, std::size_t sector_count = 512);

  std::size_t sector_size() const override { return sector_size_; }
  std::size_t size() const override { return mem_.size(); }
  Status read(std::size_t addr, std::uint8_t* data, std::size_t len) override;
  Status program(std::size_t addr, const std::uint8_t* data, std::size_t len) override;
  Status erase_sector(std::size_t sector) override;

  void inject_power_cut(std::size_t bytes_done) { cut_armed_ = true; cut_bytes_ = bytes_done; }
  void flip_bit(std::size_t addr, int bit) { mem_.at(addr) ^= static_cast<std::uint8_t>(1U << bit); }
  std::uint64_t erase_count(std::size_t sector) const { return erases_.at(sector); }

 private:
  std::size_t sector_size_;
  std::vector<std::uint8_t> mem_;
  std::vector<std::uint64_t> erases_;
  bool cut_armed_ = false;
  std::size_t cut_bytes_ = 0;
};

}  // namespace adcs::sim

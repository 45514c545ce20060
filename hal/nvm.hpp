// HAL: non-volatile memory with EEPROM-like pages (parameter store) and external flash
// (one-orbit log). Page writes may be torn by a power cut: callers design for that.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

class Nvm {
 public:
  virtual std::size_t page_size() const = 0;
  virtual std::size_t page_count() const = 0;
  virtual Status read(std::size_t offset, std::uint8_t* data, std::size_t len) = 0;
  /// Writes within one page (offset..offset+len must not cross a page boundary).
  virtual Status write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) = 0;

 protected:
  ~Nvm() = default;
};

class ExternalFlash {
 public:
  virtual std::size_t sector_size() const = 0;
  virtual std::size_t size() const = 0;
  virtual Status read(std::size_t addr, std::uint8_t* data, std::size_t len) = 0;
  /// NOR semantics: program can only clear bits; erase sets a sector to 0xFF.
  virtual Status program(std::size_t addr, const std::uint8_t* data, std::size_t len) = 0;
  virtual Status erase_sector(std::size_t sector) = 0;

 protected:
  ~ExternalFlash() = default;
};

}  // namespace adcs::hal

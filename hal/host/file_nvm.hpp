// Host NVM backed by a file (created filled with 0xFF, as erased EEPROM reads).
// The whole image is kept in memory and written through on every page write.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hal/nvm.hpp"

namespace adcs::hal {

class FileNvm final : public Nvm {
 public:
  /// Opens (or creates) path with page_count pages of page_size bytes.
  FileNvm(std::string path, std::size_t page_size, std::size_t page_count);

  std::size_t page_size() const override { return page_size_; }
  std::size_t page_count() const override { return page_count_; }
  Status read(std::size_t offset, std::uint8_t* data, std::size_t len) override;
  Status write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) override;
  /// False if the backing file could not be opened or written.
  bool healthy() const { return healthy_; }

 private:
  bool flush();

  std::string path_;
  std::size_t page_size_;
  std::size_t page_count_;
  std::vector<std::uint8_t> image_;
  bool healthy_ = true;
};

}  // namespace adcs::hal

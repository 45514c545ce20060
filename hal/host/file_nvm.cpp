#include "hal/host/file_nvm.hpp"

#include <cstring>
#include <fstream>

namespace adcs::hal {

FileNvm::FileNvm(std::string path, std::size_t page_size, std::size_t page_count)
    : path_(std::move(path)), page_size_(page_size), page_count_(page_count),
      image_(page_size * page_count, 0xFF) {
  std::ifstream in(path_, std::ios::binary);
  if (in) {
    in.read(reinterpret_cast<char*>(image_.data()), static_cast<std::streamsize>(image_.size()));
  } else {
    healthy_ = flush();
  }
}

Status FileNvm::read(std::size_t offset, std::uint8_t* data, std::size_t len) {
  if (offset > image_.size() || len > image_.size() - offset) {
    return Status::OutOfRange;
  }
  std::memcpy(data, image_.data() + offset, len);
  return Status::Ok;
}

Status FileNvm::write_page(std::size_t offset, const std::uint8_t* data, std::size_t len) {
  if (offset > image_.size() || len > image_.size() - offset) {
    return Status::OutOfRange;
  }
  if (len > 0 && offset / page_size_ != (offset + len - 1) / page_size_) {
    return Status::InvalidArgument;  // crosses a page boundary
  }
  std::memcpy(image_.data() + offset, data, len);
  healthy_ = flush();
  return healthy_ ? Status::Ok : Status::Io;
}

bool FileNvm::flush() {
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(image_.data()), static_cast<std::streamsize>(image_.size()));
  return static_cast<bool>(out);
}

}  // namespace adcs::hal

#include "modes/crc32.hpp"

namespace adcs::modes {

namespace {
// Nibble table of the reflected polynomial 0xEDB88320: kNibble[i] = CRC of the 4-bit value i.
constexpr std::uint32_t kNibble[16] = {
    0x00000000U, 0x1DB71064U, 0x3B6E20C8U, 0x26D930ACU, 0x76DC4190U, 0x6B6B51F4U,
    0x4DB26158U, 0x5005713CU, 0xEDB88320U, 0xF00F9344U, 0xD6D6A3E8U, 0xCB61B38CU,
    0x9B64C2B0U, 0x86D3D2D4U, 0xA00AE278U, 0xBDBDF21CU};
}  // namespace

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t len) {
  for (std::size_t i = 0; i < len; ++i) {
    crc ^= data[i];
    crc = (crc >> 4) ^ kNibble[crc & 0x0FU];
    crc = (crc >> 4) ^ kNibble[crc & 0x0FU];
  }
  return crc;
}

}  // namespace adcs::modes

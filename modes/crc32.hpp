// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF; check
// value of "123456789" = 0xCBF43926) with a 16-entry nibble table: small enough for ADCS1.
// Koopman, "32-bit cyclic redundancy codes for Internet applications" (DSN 2002): Hamming
// distance 5 up to 2974 data bits, so every record copy below 370 bytes detects 4 bit errors.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::modes {

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t len);

inline std::uint32_t crc32(const std::uint8_t* data, std::size_t len) {
  return crc32_update(0xFFFFFFFFU, data, len) ^ 0xFFFFFFFFU;
}

}  // namespace adcs::modes

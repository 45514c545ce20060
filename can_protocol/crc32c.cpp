#include "can_protocol/crc32c.hpp"

#include "can_protocol/byte_order.hpp"
#include "can_protocol/csp_header.hpp"

namespace adcs::csp {
namespace {

// Bitwise form (8 steps per byte) instead of libcsp's 1 KiB table: flash is tight on ADCS1.
constexpr std::uint32_t kPolyReflected = 0x82F63B78u;

std::uint32_t step(std::uint32_t c, std::uint8_t byte) {
  c ^= byte;
  for (int k = 0; k < 8; ++k) {
    c = (c & 1u) != 0u ? (c >> 1) ^ kPolyReflected : (c >> 1);
  }
  return c;
}

}  // namespace

void Crc32c::update(const std::uint8_t* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    state_ = step(state_, data[i]);
  }
}

std::uint32_t crc32c(const std::uint8_t* data, std::size_t n) {
  Crc32c c;
  c.update(data, n);
  return c.value();
}

Status crc32_append(Packet& p) {
  if (p.length + 4u > kMtu) {
    return Status::NoResource;
  }
  store_be32(&p.data[p.length], crc32c(p.data, p.length));
  p.length = static_cast<std::uint16_t>(p.length + 4u);
  return Status::Ok;
}

Status crc32_verify(Packet& p, Version v) {
  if (p.length < 4u || p.length > kMtu) {
    return Status::InvalidArgument;
  }
  const std::size_t body = p.length - 4u;
  const std::uint32_t got = load_be32(&p.data[body]);
  bool match = crc32c(p.data, body) == got;
  if (!match) {
    std::uint8_t hdr[6]{};
    if (ok(write_header(p.id, v, hdr))) {
      Crc32c c;
      c.update(hdr, header_size(v));
      c.update(p.data, body);
      match = c.value() == got;
    }
  }
  if (!match) {
    return Status::Crc;
  }
  p.length = static_cast<std::uint16_t>(body);
  return Status::Ok;
}

}  // namespace adcs::csp

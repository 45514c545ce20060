#include "can_protocol/csp_header.hpp"

#include "can_protocol/byte_order.hpp"

namespace adcs::csp {

bool header_fits(const CspId& id, Version v) {
  const std::uint16_t amax = max_address(v);
  return id.prio <= 3u && id.src <= amax && id.dst <= amax && id.dport <= port::kMax &&
         id.sport <= port::kMax && (id.flags & ~flag_mask(v)) == 0u;
}

Result<std::uint32_t> pack_v1(const CspId& id) {
  if (!header_fits(id, Version::V1)) {
    return Status::InvalidArgument;
  }
  const std::uint32_t w = (static_cast<std::uint32_t>(id.prio) << 30) |
                          (static_cast<std::uint32_t>(id.src) << 25) |
                          (static_cast<std::uint32_t>(id.dst) << 20) |
                          (static_cast<std::uint32_t>(id.dport) << 14) |
                          (static_cast<std::uint32_t>(id.sport) << 8) | id.flags;
  return w;
}

Result<std::uint64_t> pack_v2(const CspId& id) {
  if (!header_fits(id, Version::V2)) {
    return Status::InvalidArgument;
  }
  const std::uint64_t w = (static_cast<std::uint64_t>(id.prio) << 46) |
                          (static_cast<std::uint64_t>(id.dst) << 32) |
                          (static_cast<std::uint64_t>(id.src) << 18) |
                          (static_cast<std::uint64_t>(id.dport) << 12) |
                          (static_cast<std::uint64_t>(id.sport) << 6) | id.flags;
  return w;
}

CspId unpack_v1(std::uint32_t w) {
  CspId id;
  id.prio = static_cast<std::uint8_t>((w >> 30) & 0x3u);
  id.src = static_cast<std::uint16_t>((w >> 25) & 0x1Fu);
  id.dst = static_cast<std::uint16_t>((w >> 20) & 0x1Fu);
  id.dport = static_cast<std::uint8_t>((w >> 14) & 0x3Fu);
  id.sport = static_cast<std::uint8_t>((w >> 8) & 0x3Fu);
  id.flags = static_cast<std::uint8_t>(w & 0xFFu);
  return id;
}

CspId unpack_v2(std::uint64_t w) {
  CspId id;
  id.prio = static_cast<std::uint8_t>((w >> 46) & 0x3u);
  id.dst = static_cast<std::uint16_t>((w >> 32) & 0x3FFFu);
  id.src = static_cast<std::uint16_t>((w >> 18) & 0x3FFFu);
  id.dport = static_cast<std::uint8_t>((w >> 12) & 0x3Fu);
  id.sport = static_cast<std::uint8_t>((w >> 6) & 0x3Fu);
  id.flags = static_cast<std::uint8_t>(w & 0x3Fu);
  return id;
}

Status write_header(const CspId& id, Version v, std::uint8_t* out) {
  if (v == Version::V1) {
    const Result<std::uint32_t> w = pack_v1(id);
    if (!w.ok()) {
      return w.status();
    }
    store_be32(out, w.value());
    return Status::Ok;
  }
  const Result<std::uint64_t> w = pack_v2(id);
  if (!w.ok()) {
    return w.status();
  }
  // libcsp: htobe64(id2 << 16), first 6 bytes: most significant byte first.
  store_be16(out, static_cast<std::uint16_t>(w.value() >> 32));
  store_be32(out + 2, static_cast<std::uint32_t>(w.value()));
  return Status::Ok;
}

CspId read_header(const std::uint8_t* in, Version v) {
  if (v == Version::V1) {
    return unpack_v1(load_be32(in));
  }
  const std::uint64_t w = (static_cast<std::uint64_t>(load_be16(in)) << 32) | load_be32(in + 2);
  return unpack_v2(w);
}

}  // namespace adcs::csp

#include "can_protocol/security.hpp"

#include "can_protocol/crc32c.hpp"

namespace adcs::csp {
namespace {

bool unsupported(const Packet& p, Version v) {
  return (p.id.flags & flags::kRdp) != 0u ||
         (v == Version::V1 && (p.id.flags & flags::kXtea) != 0u);
}

}  // namespace

Status apply_trailers(Packet& p, Version v, const SecurityConfig& sec) {
  if (unsupported(p, v)) {
    return Status::Unsupported;
  }
  if ((p.id.flags & flags::kHmac) != 0u) {
    if (sec.key == nullptr) {
      return Status::Unsupported;
    }
    const Status s = hmac_append(p, *sec.key, sec.hmac_include_header, v);
    if (!ok(s)) {
      return s;
    }
  }
  if ((p.id.flags & flags::kCrc32) != 0u) {
    return crc32_append(p);
  }
  return Status::Ok;
}

Status check_trailers(Packet& p, Version v, const SecurityConfig& sec, IfCounters& c) {
  if (unsupported(p, v)) {
    return Status::Unsupported;
  }
  if ((p.id.flags & flags::kCrc32) != 0u) {
    const Status s = crc32_verify(p, v);
    if (!ok(s)) {
      ++c.crc_errors;
      return Status::Crc;
    }
  }
  if ((p.id.flags & flags::kHmac) != 0u) {
    const Status s = sec.key == nullptr ? Status::Unsupported
                                        : hmac_verify(p, *sec.key, sec.hmac_include_header, v);
    if (!ok(s)) {
      ++c.hmac_errors;
      return Status::Crc;
    }
  }
  return Status::Ok;
}

}  // namespace adcs::csp

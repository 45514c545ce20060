#include "can_protocol/services.hpp"

#include <cstring>

#include "can_protocol/byte_order.hpp"

namespace adcs::csp {
namespace {

// strncpy into a fixed field, always NUL-terminated (libcsp forces the last byte to 0).
std::uint8_t* put_field(std::uint8_t* dst, const char* src, std::size_t len) {
  std::memset(dst, 0, len);
  for (std::size_t i = 0; i + 1 < len && src != nullptr && src[i] != '\0'; ++i) {
    dst[i] = static_cast<std::uint8_t>(src[i]);
  }
  return dst + len;
}

void put_u32(Packet& reply, std::uint32_t v) {
  store_be32(reply.data, v);
  reply.length = 4;
}

}  // namespace

// libcsp do_cmp_if_stats: counters of the named interface, big-endian. Mapping of ours:
// rx_error = overflows + pool_exhausted + crc_errors (libcsp counts those as rx_error),
// autherr = hmac_errors, irq = rx_frames (nearest equivalent of driver interrupts).
Status Services::if_stats(const Packet& req, Packet& reply) const {
  if (if_counters_ == nullptr || req.length < 2u + kIfNameLen) {
    return Status::NotReady;
  }
  char name[kIfNameLen]{};
  std::memcpy(name, req.data + 2, kIfNameLen);
  name[kIfNameLen - 1] = '\0';
  if (std::strncmp(name, if_name_, kIfNameLen) != 0) {
    return Status::NotReady;
  }
  const IfCounters& c = *if_counters_;
  const std::uint32_t v[10] = {c.tx_packets, c.rx_packets, c.tx_errors,
                               c.overflows + c.pool_exhausted + c.crc_errors,
                               c.drops, c.hmac_errors, c.frame_errors, c.tx_bytes,
                               c.rx_bytes, c.rx_frames};
  reply.data[0] = kCmpReply;
  reply.data[1] = kCmpIfStats;
  std::uint8_t* w = put_field(reply.data + 2, if_name_, kIfNameLen);
  for (std::size_t i = 0; i < 10; ++i) {
    store_be32(w + 4u * i, v[i]);
  }
  reply.length = static_cast<std::uint16_t>(kCmpIfStatsSize);
  return Status::Ok;
}

Status Services::cmp(const Packet& req, Packet& reply) const {
  if (req.length < 2u || req.data[0] != kCmpRequest) {
    return Status::NotReady;
  }
  const std::uint8_t code = req.data[1];
  if (code == kCmpIfStats) {
    return if_stats(req, reply);
  }
  if (code != kCmpIdent && code != kCmpIdentExt) {
    return Status::NotReady;  // route_set, peek, poke, clock: not offered
  }
  std::uint8_t* w = reply.data;
  *w++ = kCmpReply;
  *w++ = code;
  w = put_field(w, ident_.hostname, kHostnameLen);
  w = put_field(w, ident_.model, kModelLen);
  w = put_field(w, ident_.revision, kRevisionLen);
  w = put_field(w, ident_.date, kDateLen);
  w = put_field(w, ident_.time, kTimeLen);
  reply.length = static_cast<std::uint16_t>(kCmpIdentSize);
  if (code == kCmpIdentExt) {
    store_be32(w, ident_.firmware_version);
    store_be32(w + 4, ident_.dictionary_hash);
    reply.length = static_cast<std::uint16_t>(kCmpIdentExtSize);
  }
  return Status::Ok;
}

Status Services::handle(const Packet& req, std::uint64_t now_us, Packet& reply) {
  reply.length = 0;
  switch (req.id.dport) {
    case port::kCmp:
      return cmp(req, reply);
    case port::kPing:
      std::memcpy(reply.data, req.data, req.length);
      reply.length = req.length;
      return Status::Ok;
    case port::kPs: {
      if (req.length != 1u || req.data[0] != kPsRequestByte) {
        return Status::NotReady;
      }
      const std::size_t n = sys_.task_list(reinterpret_cast<char*>(reply.data), kPsMaxReply);
      reply.length = static_cast<std::uint16_t>(n < kPsMaxReply ? n : kPsMaxReply);
      return Status::Ok;
    }
    case port::kMemfree:
      put_u32(reply, sys_.memfree_bytes());
      return Status::Ok;
    case port::kReboot: {
      if (req.length >= 4u) {
        const std::uint32_t magic = load_be32(req.data);
        if (magic == kRebootMagic) {
          sys_.request_reboot();
        } else if (magic == kShutdownMagic) {
          sys_.request_shutdown();
        }
      }
      return Status::NotReady;
    }
    case port::kBufFree:
      put_u32(reply, sys_.buffers_free());
      return Status::Ok;
    case port::kUptime:
      put_u32(reply, static_cast<std::uint32_t>(now_us / 1000000u));
      return Status::Ok;
    default:
      return Status::NotReady;
  }
}

}  // namespace adcs::csp

// Shared helpers for the can_protocol tests.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_types.hpp"

namespace adcs::csp::test {

inline Packet make_packet(std::uint16_t len, std::uint8_t seed = 0) {
  Packet p;
  p.length = len;
  for (std::size_t i = 0; i < len; ++i) {
    p.data[i] = static_cast<std::uint8_t>(seed + 7u * i + (i >> 3));
  }
  return p;
}

inline bool same_payload(const Packet& a, const Packet& b) {
  if (a.length != b.length) {
    return false;
  }
  for (std::size_t i = 0; i < a.length; ++i) {
    if (a.data[i] != b.data[i]) {
      return false;
    }
  }
  return true;
}

inline bool same_id(const CspId& a, const CspId& b) {
  return a.prio == b.prio && a.src == b.src && a.dst == b.dst && a.dport == b.dport &&
         a.sport == b.sport && a.flags == b.flags;
}

}  // namespace adcs::csp::test

// Per-interface counters: a plain struct that telemetry copies as is. All counters wrap
// at 2^32 (no saturation logic on the hot path).
#pragma once
#include <cstdint>

namespace adcs::csp {

struct IfCounters {
  std::uint32_t tx_packets = 0;    //!< packets fully handed to the controller
  std::uint32_t tx_frames = 0;     //!< CAN frames accepted by the controller
  std::uint32_t tx_errors = 0;     //!< packets whose transmission failed part-way
  std::uint32_t tx_bytes = 0;      //!< [bytes] payload of tx_packets
  std::uint32_t rx_bytes = 0;      //!< [bytes] payload of rx_packets
  std::uint32_t rx_frames = 0;     //!< CAN frames offered to the reassembler
  std::uint32_t rx_packets = 0;    //!< packets reassembled and delivered
  std::uint32_t drops = 0;         //!< partial packets discarded (any reason)
  std::uint32_t frame_errors = 0;  //!< malformed, orphan or out-of-order frames
  std::uint32_t overflows = 0;     //!< length > MTU, more data than announced, DLC > 8
  std::uint32_t timeouts = 0;      //!< partial packets expired
  std::uint32_t pool_exhausted = 0;  //!< BEGIN frames refused: no free reassembly slot
  std::uint32_t crc_errors = 0;    //!< CRC32 trailer mismatch
  std::uint32_t hmac_errors = 0;   //!< HMAC trailer mismatch / missing key
  std::uint32_t busoff_events = 0;   //!< transitions into bus-off
  std::uint32_t recoveries = 0;      //!< recovery requests issued
  std::uint32_t error_passive_events = 0;  //!< transitions into error-passive
};

}  // namespace adcs::csp

// Log records of the node (ring log in external flash and the SAMPLE capture) and their
// download over the dictionary dump port (docs/MODES.md "Logging"). Shared by the node
// (flight code) and the ground tool.
//   Record payload (modes::kLogPayload = 22 bytes, big-endian):
//     [0..3] uptime_ms u32 [ms]   [4..7] unix_s u32 [s] (0 before TIME_SYNC)
//     [8] mode u8 (dictionary state index)   [9] flags u8 (bit0 rate valid, bit1 time valid)
//     [10..13] omega_mdps i32 [mdeg/s] (|ω| the mode machine sees)
//     [14..17] control_cycles u32   [18..19] commands_accepted u16   [20..21] boot_count u16
//   Download request on dict::kDumpPort (5 bytes): [source][cursor u32], source kDumpLog or
//   kDumpSample; cursor counts slots from the oldest record (start with 0).
//   Reply: [source][reason u8][next cursor u32][span u32][n u8][n x (seq u32, payload 22)];
//   done when next >= span. The dictionary buffer ids (1..) are unaffected.
#pragma once
#include <cstddef>
#include <cstdint>

#include "modes/ring_log.hpp"

namespace adcs::node {

inline constexpr std::uint8_t kDumpLog = 0x80;     //!< the ring log in external flash
inline constexpr std::uint8_t kDumpSample = 0x81;  //!< the SAMPLE capture in RAM
inline constexpr std::size_t kLogReplyHeader = 11;
inline constexpr std::size_t kLogWireRecord = 4 + modes::kLogPayload;
inline constexpr std::size_t kLogPerReply = 9;     //!< 11 + 9 x 26 = 245 <= CSP MTU 256

struct LogFields {
  std::uint32_t uptime_ms = 0;         //!< [ms]
  std::uint32_t unix_s = 0;            //!< [s]
  std::uint8_t mode = 0;
  bool rate_valid = false;
  bool time_valid = false;
  std::int32_t omega_mdps = 0;         //!< [mdeg/s]
  std::uint32_t control_cycles = 0;
  std::uint16_t commands_accepted = 0;
  std::uint16_t boot_count = 0;
};

/// What the application measured, estimated and commanded in the latest period (the node
/// logs it; NodeCore::set_log_inputs). Raw values in the sensors' own units.
struct LogInputs {
  std::int16_t mag_counts[2][3] = {};   //!< [LSB] raw HMC6343 counts, unit 0 and 1 (B axes)
  bool mag_valid[2] = {false, false};
  std::int16_t gyro_mdps[3] = {};       //!< [mdeg/s] gyro rates (ADCS2; 0 on ADCS1)
  bool gyro_valid = false;
  std::int16_t q_BN_q15[4] = {32767, 0, 0, 0};  //!< estimate q_BN (Hamilton, scalar first) Q15
  std::int16_t omega_BN_B_mdps[3] = {};  //!< [mdeg/s] estimated omega_BN_B
  bool est_valid = false;
  std::int16_t residual_mag_mrad = 0;   //!< [mrad] field-direction residual of the last update
  std::int16_t dipole_e4Am2[3] = {};    //!< [1e-4 A m^2] commanded coil dipole
  std::uint8_t faults = 0;              //!< modes::FaultBits of the supervisor
};

inline void put_be(std::uint8_t* p, std::uint32_t v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = static_cast<std::uint8_t>(v >> (8u * (n - 1u - k)));
  }
}

inline std::uint32_t get_be(const std::uint8_t* p, std::size_t n) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    v = (v << 8) | p[k];
  }
  return v;
}

inline void encode_log(const LogFields& f, std::uint8_t (&p)[modes::kLogPayload]) {
  put_be(p + 0, f.uptime_ms, 4);
  put_be(p + 4, f.unix_s, 4);
  p[8] = f.mode;
  p[9] = static_cast<std::uint8_t>((f.rate_valid ? 1u : 0u) | (f.time_valid ? 2u : 0u));
  put_be(p + 10, static_cast<std::uint32_t>(f.omega_mdps), 4);
  put_be(p + 14, f.control_cycles, 4);
  put_be(p + 18, f.commands_accepted, 2);
  put_be(p + 20, f.boot_count, 2);
}

inline LogFields decode_log(const std::uint8_t* p) {
  LogFields f;
  f.uptime_ms = get_be(p + 0, 4);
  f.unix_s = get_be(p + 4, 4);
  f.mode = p[8];
  f.rate_valid = (p[9] & 1u) != 0u;
  f.time_valid = (p[9] & 2u) != 0u;
  f.omega_mdps = static_cast<std::int32_t>(get_be(p + 10, 4));
  f.control_cycles = get_be(p + 14, 4);
  f.commands_accepted = static_cast<std::uint16_t>(get_be(p + 18, 2));
  f.boot_count = static_cast<std::uint16_t>(get_be(p + 20, 2));
  return f;
}

}  // namespace adcs::node

// Log records of the node (ring log in external flash and the SAMPLE capture) and their
// download over the dictionary dump port (docs/MODES.md "Logging"). Shared by the node
// (flight code) and the ground tool.
//   Record payload = one block of up to kLogBlockMax samples taken period_ms apart, sharing
//   the ring-log slot's magic/seq/CRC and one time stamp (modes::kLogPayload = 151 bytes,
//   big-endian, int16 two's complement):
//     [0..3] uptime_ms u32 [ms] of sample 0   [4..7] unix_s u32 [s] of sample 0 (0 before TIME_SYNC)
//     [8] period [10 ms] u8   [9] n u8 (samples in the block, 1..10)
//     [10] mode u8 (dictionary state index)   [11] faults u8 (modes::FaultBits)
//     [12] flags u8: bit0 rate valid (mode machine), bit1 time valid, bit2 estimate valid
//     [13..18] q_BN vector part x,y,z Q15 (sign chosen so that w >= 0; w = sqrt(1 - |v|^2))
//     [19..24] omega_BN_B [mdeg/s] x,y,z   [25..30] dipole command [1e-4 A m^2] x,y,z
//       (bytes 10..30: values of the block's last sample)
//     [31..150] per sample k < 10: raw HMC6343 counts unit 0 x,y,z then unit 1 x,y,z [LSB];
//       kMagInvalid (-32768) on all three axes = that unit had no valid reading.
//   ADCS1 logs at 10 Hz (10 samples = 1 s per slot), ADCS2 at 1 Hz (1 sample per slot); the
//   SAMPLE capture stores 1-sample blocks. Capacities: static_asserts below (H.2.4).
//   Download request on dict::kDumpPort (5 bytes): [source][cursor u32], source kDumpLog or
//   kDumpSample; cursor counts slots from the oldest record (start with 0).
//   Reply: [source][reason u8][next cursor u32][span u32][n u8][n x (seq u32, payload 151)];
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
inline constexpr std::size_t kLogPerReply = 1;     //!< 11 + 155 = 166 <= CSP MTU 256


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

inline constexpr std::size_t kLogBlockMax = 10;          //!< samples per record (1 s at 10 Hz)
inline constexpr std::size_t kLogBlockHeader = 31;       //!< [byte] shared part of a record
inline constexpr std::int16_t kMagInvalid = -32768;      //!< counts marking "no reading"
static_assert(kLogBlockHeader + kLogBlockMax * 12u == modes::kLogPayload, "block layout");
static_assert(kLogReplyHeader + kLogPerReply * kLogWireRecord <= 256u, "CSP MTU");

/// Records the ring log keeps after wrap-around (one sector is always being re-opened).
constexpr std::size_t log_capacity_records(std::size_t bytes, std::size_t sector, std::size_t per_slot) {
  return (modes::log_sectors_for(bytes, sector) - 1u) * (sector / modes::kSlotSize) * per_slot;
}
// H.2.4: one orbit (>= 5900 s) at 10 Hz in 1.3 MB (ADCS1) and at 1 Hz in 1 MB (ADCS2), 4 KiB sectors.
static_assert(log_capacity_records(1300000u, 4096u, kLogBlockMax) >= 59000u, "ADCS1 orbit at 10 Hz");
static_assert(log_capacity_records(1000000u, 4096u, 1u) >= 5900u, "ADCS2 orbit at 1 Hz");

/// One decoded record: a block of n samples, sample k at uptime_ms + k * period_ms.
struct LogBlock {
  std::uint32_t uptime_ms = 0;          //!< [ms] sample 0
  std::uint32_t unix_s = 0;             //!< [s] sample 0 (0 before TIME_SYNC)
  std::uint32_t period_ms = 1000;       //!< [ms] multiple of 10, <= 2550
  std::uint8_t n = 0;                   //!< samples held
  std::uint8_t mode = 0;
  std::uint8_t faults = 0;
  bool rate_valid = false;
  bool time_valid = false;
  bool est_valid = false;
  std::int16_t q_BN_q15[4] = {32767, 0, 0, 0};  //!< Hamilton, scalar first, w >= 0 after decode
  std::int16_t omega_BN_B_mdps[3] = {};  //!< [mdeg/s]
  std::int16_t dipole_e4Am2[3] = {};     //!< [1e-4 A m^2]
  std::int16_t mag_counts[kLogBlockMax][2][3] = {};  //!< [LSB] kMagInvalid = no reading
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

inline void put_i16(std::uint8_t* p, std::int16_t v) { put_be(p, static_cast<std::uint16_t>(v), 2); }
inline std::int16_t get_i16(const std::uint8_t* p) { return static_cast<std::int16_t>(get_be(p, 2)); }

/// Start an empty block at sample 0's time.
inline void begin_block(LogBlock& b, std::uint32_t uptime_ms, std::uint32_t unix_s, std::uint32_t period_ms) {
  b = LogBlock{};
  b.uptime_ms = uptime_ms;
  b.unix_s = unix_s;
  b.period_ms = period_ms > 2550u ? 2550u : period_ms;
}

/// Append one sample (ignored when full): raw counts go to slot n, the rest overwrite the
/// block's latest-sample fields.
inline void add_sample(LogBlock& b, const LogInputs& in, std::uint8_t mode, bool rate_valid, bool time_valid) {
  if (b.n >= kLogBlockMax) {
    return;
  }
  for (std::size_t u = 0; u < 2u; ++u) {
    for (std::size_t k = 0; k < 3u; ++k) {
      b.mag_counts[b.n][u][k] = in.mag_valid[u] ? in.mag_counts[u][k] : kMagInvalid;
    }
  }
  ++b.n;
  b.mode = mode;
  b.faults = in.faults;
  b.rate_valid = rate_valid;
  b.time_valid = time_valid;
  b.est_valid = in.est_valid;
  for (std::size_t k = 0; k < 4u; ++k) {
    b.q_BN_q15[k] = in.q_BN_q15[k];
  }
  for (std::size_t k = 0; k < 3u; ++k) {
    b.omega_BN_B_mdps[k] = in.omega_BN_B_mdps[k];
    b.dipole_e4Am2[k] = in.dipole_e4Am2[k];
  }
}

inline void encode_block(const LogBlock& b, std::uint8_t (&p)[modes::kLogPayload]) {
  put_be(p + 0, b.uptime_ms, 4);
  put_be(p + 4, b.unix_s, 4);
  p[8] = static_cast<std::uint8_t>(b.period_ms / 10u);
  p[9] = b.n;
  p[10] = b.mode;
  p[11] = b.faults;
  p[12] = static_cast<std::uint8_t>((b.rate_valid ? 1u : 0u) | (b.time_valid ? 2u : 0u) | (b.est_valid ? 4u : 0u));
  const bool flip = b.q_BN_q15[0] < 0;  // q and -q are one attitude: keep w >= 0
  for (std::size_t k = 0; k < 3u; ++k) {
    const std::int16_t v = b.q_BN_q15[k + 1u];
    put_i16(p + 13 + 2u * k, flip ? static_cast<std::int16_t>(v == -32768 ? 32767 : -v) : v);
    put_i16(p + 19 + 2u * k, b.omega_BN_B_mdps[k]);
    put_i16(p + 25 + 2u * k, b.dipole_e4Am2[k]);
  }
  for (std::size_t s = 0; s < kLogBlockMax; ++s) {
    for (std::size_t u = 0; u < 2u; ++u) {
      for (std::size_t k = 0; k < 3u; ++k) {
        put_i16(p + kLogBlockHeader + 12u * s + 6u * u + 2u * k, s < b.n ? b.mag_counts[s][u][k] : kMagInvalid);
      }
    }
  }
}

/// Integer square root (bounded: 16 steps), for the quaternion scalar part.
inline std::uint32_t isqrt32(std::uint32_t v) {
  std::uint32_t r = 0;
  for (std::uint32_t bit = 1u << 15; bit != 0u; bit >>= 1) {
    const std::uint32_t t = r | bit;
    if (t * t <= v) {
      r = t;
    }
  }
  return r;
}

inline LogBlock decode_block(const std::uint8_t* p) {
  LogBlock b;
  b.uptime_ms = get_be(p + 0, 4);
  b.unix_s = get_be(p + 4, 4);
  b.period_ms = 10u * p[8];
  b.n = p[9] > kLogBlockMax ? static_cast<std::uint8_t>(kLogBlockMax) : p[9];
  b.mode = p[10];
  b.faults = p[11];
  b.rate_valid = (p[12] & 1u) != 0u;
  b.time_valid = (p[12] & 2u) != 0u;
  b.est_valid = (p[12] & 4u) != 0u;
  std::uint32_t v2 = 0;
  for (std::size_t k = 0; k < 3u; ++k) {
    const std::int32_t v = get_i16(p + 13 + 2u * k);
    b.q_BN_q15[k + 1u] = static_cast<std::int16_t>(v);
    v2 += static_cast<std::uint32_t>(v * v);
    b.omega_BN_B_mdps[k] = get_i16(p + 19 + 2u * k);
    b.dipole_e4Am2[k] = get_i16(p + 25 + 2u * k);
  }
  const std::uint32_t one = 32767u * 32767u;
  b.q_BN_q15[0] = static_cast<std::int16_t>(v2 >= one ? 0u : isqrt32(one - v2));
  for (std::size_t s = 0; s < kLogBlockMax; ++s) {
    for (std::size_t u = 0; u < 2u; ++u) {
      for (std::size_t k = 0; k < 3u; ++k) {
        b.mag_counts[s][u][k] = get_i16(p + kLogBlockHeader + 12u * s + 6u * u + 2u * k);
      }
    }
  }
  return b;
}

}  // namespace adcs::node

// HMC6343 magnetometer driver (seed 001 §3.1.3, Table 3.3; Honeywell HMC6343 datasheet,
// "Command Protocol", Table 2): I2C 7-bit address 0x19 (factory 0x32 write / 0x33 read).
//
//   request(t):  write {0x45}            "post mag data": the device latches a sample
//   fetch(t):    read 6 bytes            MxMSB MxLSB MyMSB MyLSB MzMSB MzLSB (int16, MSB first)
//                (>= response_delay_us after the request: 1 ms per the datasheet)
//
// Units: the datasheet does not state the LSB of the mag output. This project uses 1 count =
// 1 mG = 0.1 uT = 100 nT (host_sim's MagnetometerParams::lsb_T = 1e-7 T, docs/DEVICES.md) and
// ±2 G full scale (Table 3.3) = ±2000 counts; both are configuration values here.
//
// The sample is mapped from sensor axes (S) to body axes (B) by a signed axis permutation
// and an integer hard-iron offset (counts, sensor axes), all integer: ADCS1 has no float.
// Faults: a NACK or a transfer timeout (Status::Io / Status::Timeout from the HAL) is counted
// and gives an invalid sample; so do a reading at or beyond full scale (saturated) and a
// stuck sensor (stuck_samples identical readings in a row). Nothing is retried.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "hal/i2c.hpp"

namespace adcs::drivers {

namespace hmc6343 {
inline constexpr std::uint8_t kAddr7 = 0x19;    //!< 0x32 >> 1 (factory default)
inline constexpr std::uint8_t kPostMag = 0x45;  //!< post mag data -> 6 bytes
inline constexpr std::uint32_t kResponseDelayUs = 1000;  //!< [us] datasheet: 1 ms
/// Big-endian int16 (two's complement) of the response at p.
constexpr std::int16_t be16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((p[0] << 8) | p[1]));
}
}  // namespace hmc6343

/// Signed axis permutation b_B[i] = sign[i] · b_S[axis[i]] (sensor mounting, right-handed).
struct AxisMap {
  std::uint8_t axis[3] = {0, 1, 2};
  std::int8_t sign[3] = {1, 1, 1};
};

struct Hmc6343Config {
  std::uint8_t addr7 = hmc6343::kAddr7;
  std::int32_t lsb_nT = 100;                //!< [nT] one count (1 mG)
  std::int16_t full_scale_counts = 2000;    //!< [counts] ±2 G: |count| >= this is saturated
  AxisMap map_BS{};                         //!< body from sensor axes
  std::int16_t offset_S[3] = {0, 0, 0};     //!< [counts] hard-iron offset, subtracted (sensor axes)
  std::uint16_t stuck_samples = 10;         //!< identical readings in a row => stuck (0: off)
  std::uint32_t response_delay_us = hmc6343::kResponseDelayUs;  //!< [us] request -> read
};

enum class MagError : std::uint8_t {
  kNone = 0,
  kNoRequest,  //!< fetch() without a successful request (first period, or request failed)
  kTooEarly,   //!< fetch() sooner than response_delay_us after the request
  kIo,         //!< NACK / bus error / timeout on the request or the read
  kRange,      //!< an axis at or beyond full scale (saturated) or an absurd value
  kStuck,      //!< stuck_samples identical readings in a row
  kAbsent,     //!< no bus configured for this unit
};

/// One magnetometer sample in body axes, integer counts (scale: lsb_nT per count).
struct MagCounts {
  std::int32_t b_B[3] = {0, 0, 0};  //!< [counts] field in body axes
  TimeUs t_us = 0;                  //!< [us] time the device latched the sample (request time)
  bool valid = false;
  MagError error = MagError::kNoRequest;
};

struct MagFaults {
  std::uint32_t samples = 0;     //!< valid samples delivered
  std::uint32_t io = 0;          //!< Status::Io on request or read (NACK, bus error)
  std::uint32_t timeouts = 0;    //!< Status::Timeout on request or read
  std::uint32_t range = 0;       //!< saturated / out-of-range readings
  std::uint32_t stuck = 0;       //!< readings rejected as stuck
  std::uint32_t too_early = 0;   //!< fetch before the response delay
  std::uint32_t no_request = 0;  //!< fetch without a pending request
};

class Hmc6343 {
 public:
  /// bus may be nullptr (unit not fitted): every fetch is invalid with kAbsent.
  Hmc6343(hal::I2cMaster* bus, const Hmc6343Config& cfg) : bus_(bus), cfg_(cfg) {}

  /// Sends "post mag data" at board time now_us; the device samples at that instant.
  [[nodiscard]] Status request(TimeUs now_us);
  /// Reads the response of the last request and checks it. Always clears the request.
  MagCounts fetch(TimeUs now_us);
  bool pending() const { return pending_; }
  TimeUs request_time_us() const { return t_req_us_; }

  const MagFaults& faults() const { return faults_; }
  const Hmc6343Config& config() const { return cfg_; }
  /// Sensor-axes counts of the last successful read (before offset/map), for telemetry.
  const std::int16_t* last_raw_S() const { return raw_S_; }

  /// Decodes a 6-byte response into sensor-axes counts.
  static void decode(const std::uint8_t bytes[6], std::int16_t raw_S[3]);
  /// Offset, full-scale check and axis map; false if saturated.
  static bool to_body(const Hmc6343Config& cfg, const std::int16_t raw_S[3], std::int32_t b_B[3]);

 private:
  void count_status(Status s);
  bool stuck(const std::int16_t raw_S[3]);

  hal::I2cMaster* bus_;
  Hmc6343Config cfg_;
  MagFaults faults_{};
  TimeUs t_req_us_ = 0;
  bool pending_ = false;
  std::int16_t raw_S_[3] = {0, 0, 0};
  std::int16_t prev_S_[3] = {0, 0, 0};
  std::uint16_t same_run_ = 0;
  bool have_prev_ = false;
};

}  // namespace adcs::drivers

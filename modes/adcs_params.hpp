// The ADCS records of the parameter store: seed 001 Table H.2 variables plus what the mode
// machine and telecommand authentication need (boot timer, boot counter, key, replay counter).
// Fixed little-endian encodings (no struct memcpy: the layout must not depend on the compiler).
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "modes/mode_machine.hpp"
#include "modes/param_store.hpp"

namespace adcs::modes {

enum ParamRecord : std::uint8_t {
  kRecConfig = 0,   //!< Table H.2 scalars
  kRecTestSeq = 1,  //!< Table H.2 test_sequence
  kRecBoot = 2,     //!< ModePersist (§6.8 timer, boot counter, reset storm)
  kRecKey = 3,      //!< TC authentication key (security, secret)
  kRecReplay = 4,   //!< TC replay counter (security)
  kRecTle = 5,      //!< ADCS_TLE: the two lines of the orbit in use (ADCS2; App. H.1.1 "TLE updates for the ADCS2")
  kRecCount = 6,    //!< ADCS2's table; ADCS1 stores the first kRecTle records (no estimator)
};

/// Table H.2 (seed TBDs resolved as documented in docs/MODES.md).
struct ConfigParams {
  std::uint8_t default_adcs = 1;         //!< {1, 2}
  std::uint8_t diagnostics = 1;          //!< {0, 1}
  std::int32_t omega_hys1_mdps = 300;    //!< [mdeg/s] DETUMBLE -> POINTING
  std::int32_t omega_hys2_mdps = 1000;   //!< [mdeg/s] POINTING -> DETUMBLE
  std::int32_t omega_hys3_mdps = 2000;   //!< [mdeg/s] TEST -> DETUMBLE
  std::int32_t detumble_gain = 0;        //!< controller-defined fixed point; 0 = compiled default
  std::int32_t ref_lat_e7[2] = {641836000, 570488000};  //!< [1e-7 deg] ref 1 Nuuk, ref 2 Aalborg
  std::int32_t ref_lon_e7[2] = {-517214000, 99217000};  //!< [1e-7 deg] (refs 3/4: Earth centre, Sun)
  std::int16_t ref_q15[2][4] = {{32767, 0, 0, 0}, {32767, 0, 0, 0}};  //!< refs 5, 6: q_RN Q15 (unused)
  std::uint16_t drivers_enabled = 0x0007;  //!< bit k: driver k+1 (Table H.2: 1-3 on, 4-9 off)
  std::uint8_t magnetorquer_set = 1;     //!< {1 air core, 2 iron core}
  std::uint8_t point_ref = 3;            //!< ADCS2_POINT_REF {1..6}, 7 = slew test (ours)
  std::uint16_t start_delay_s = 2100;    //!< [s] §6.8, [1800, 2700]
};
inline constexpr std::size_t kConfigSize = 56;

struct TestStep {
  std::int8_t m_B[3] = {0, 0, 0};  //!< dipole command, fraction of full scale (1/127)
  std::uint8_t duration_s = 0;     //!< [s]
};
struct TestSequence {
  TestStep steps[8];
};
inline constexpr std::size_t kTestSeqSize = 32;
inline constexpr std::size_t kBootSize = 14;  //!< ModePersist (layout version 2: commanded_reset)

inline constexpr std::size_t kKeySize = 32;
struct KeyRecord {
  std::uint8_t key[kKeySize] = {};
  std::uint8_t key_id = 0;
  std::uint8_t key_set = 0;  //!< 0: no key provisioned -> every mutating command is refused
};
inline constexpr std::size_t kKeyRecSize = 34;
struct ReplayRecord {
  std::uint64_t last_seq = 0;  //!< last accepted telecommand sequence number
};
inline constexpr std::size_t kReplaySize = 8;

/// ADCS_TLE as uploaded (dictionary type "tle"): line 1 then line 2, 69 ASCII characters each,
/// no terminators. All zeros (the blank-store default): no TLE stored. The strict parse
/// (estimation/sgp4/tle.hpp) runs before a write and again when it is loaded at boot.
inline constexpr std::size_t kTleLineChars = 69;
inline constexpr std::size_t kTleRecSize = 2 * kTleLineChars;
struct TleRecord {
  std::uint8_t lines[kTleRecSize] = {};
  /// Line numbers in column 1 of both lines (a record written by ADCS_TLE); parse to trust it.
  bool present() const { return lines[0] == '1' && lines[kTleLineChars] == '2'; }
};

/// Table H.2 intervals and the ordering omega_hys1 < omega_hys2, omega_hys3.
[[nodiscard]] Status validate(const ConfigParams& p);

void encode(const ConfigParams& p, std::uint8_t out[kConfigSize]);
ConfigParams decode_config(const std::uint8_t in[kConfigSize]);
void encode(const TestSequence& p, std::uint8_t out[kTestSeqSize]);
TestSequence decode_test_seq(const std::uint8_t in[kTestSeqSize]);
void encode(const ModePersist& p, std::uint8_t out[kBootSize]);
ModePersist decode_boot(const std::uint8_t in[kBootSize]);
void encode(const KeyRecord& p, std::uint8_t out[kKeyRecSize]);
KeyRecord decode_key(const std::uint8_t in[kKeyRecSize]);
void encode(const ReplayRecord& p, std::uint8_t out[kReplaySize]);
ReplayRecord decode_replay(const std::uint8_t in[kReplaySize]);

/// The record table for ParamStore (defaults encoded once at static init time: constexpr).
const RecordSpec* adcs_record_specs();

/// Mode-machine configuration from the stored parameters (other fields from `base`).
ModeConfig to_mode_config(const ConfigParams& p, const ModeConfig& base);

}  // namespace adcs::modes

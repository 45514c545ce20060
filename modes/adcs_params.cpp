// Encodings of the ADCS parameter records; see adcs_params.hpp.
#include "modes/adcs_params.hpp"

namespace adcs::modes {

namespace {

struct Writer {
  std::uint8_t* p;
  std::size_t i = 0;
  constexpr void u8(std::uint32_t v) { p[i++] = static_cast<std::uint8_t>(v); }
  constexpr void u16(std::uint32_t v) {
    u8(v);
    u8(v >> 8);
  }
  constexpr void u32(std::uint32_t v) {
    u16(v);
    u16(v >> 16);
  }
  constexpr void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  constexpr void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
};

struct Reader {
  const std::uint8_t* p;
  std::size_t i = 0;
  std::uint8_t u8() { return p[i++]; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (static_cast<std::uint16_t>(u8()) << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
};

constexpr void encode_config(const ConfigParams& c, std::uint8_t* out) {
  Writer w{out};
  w.u8(c.default_adcs);
  w.u8(c.diagnostics);
  w.i32(c.omega_hys1_mdps);
  w.i32(c.omega_hys2_mdps);
  w.i32(c.omega_hys3_mdps);
  w.i32(c.detumble_gain);
  for (int k = 0; k < 2; ++k) {
    w.i32(c.ref_lat_e7[k]);
    w.i32(c.ref_lon_e7[k]);
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 4; ++j) w.i16(c.ref_q15[k][j]);
  }
  w.u16(c.drivers_enabled);
  w.u8(c.magnetorquer_set);
  w.u8(c.point_ref);
  w.u16(c.start_delay_s);
}

struct ConfigDefaults {
  std::uint8_t b[kConfigSize]{};
  constexpr ConfigDefaults() { encode_config(ConfigParams{}, b); }
};
constexpr ConfigDefaults kConfigDefaults{};
constexpr std::uint8_t kZeros[kMaxRecordSize]{};

constexpr RecordSpec kSpecs[kRecCount] = {
    {0x01, 1, kConfigSize, 0, kConfigDefaults.b},
    {0x02, 1, kTestSeqSize, 0, kZeros},
    {0x03, 2, kBootSize, 0, kZeros},
    {0x10, 1, kKeyRecSize, kRecSecurity | kRecSecret, nullptr},
    {0x11, 1, kReplaySize, kRecSecurity, nullptr},
    {0x20, 1, kTleRecSize, 0, kZeros},
};
static_assert(kTleRecSize <= kMaxRecordSize, "TLE record larger than a store record");

}  // namespace

const RecordSpec* adcs_record_specs() { return kSpecs; }

Status validate(const ConfigParams& p) {
  const bool ok = (p.default_adcs == 1 || p.default_adcs == 2) && p.diagnostics <= 1 &&
                  (p.magnetorquer_set == 1 || p.magnetorquer_set == 2) && p.point_ref >= 1 &&
                  p.point_ref <= 7 && p.drivers_enabled <= 0x01FF && p.start_delay_s >= 1800 &&
                  p.start_delay_s <= 2700 && p.omega_hys1_mdps > 0 &&
                  p.omega_hys1_mdps < p.omega_hys2_mdps && p.omega_hys1_mdps < p.omega_hys3_mdps &&
                  p.omega_hys3_mdps <= 720000;  // §6.5.2: 720 deg/s
  return ok ? Status::Ok : Status::OutOfRange;
}

void encode(const ConfigParams& p, std::uint8_t out[kConfigSize]) { encode_config(p, out); }

ConfigParams decode_config(const std::uint8_t in[kConfigSize]) {
  Reader r{in};
  ConfigParams c;
  c.default_adcs = r.u8();
  c.diagnostics = r.u8();
  c.omega_hys1_mdps = r.i32();
  c.omega_hys2_mdps = r.i32();
  c.omega_hys3_mdps = r.i32();
  c.detumble_gain = r.i32();
  for (int k = 0; k < 2; ++k) {
    c.ref_lat_e7[k] = r.i32();
    c.ref_lon_e7[k] = r.i32();
  }
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 4; ++j) c.ref_q15[k][j] = r.i16();
  }
  c.drivers_enabled = r.u16();
  c.magnetorquer_set = r.u8();
  c.point_ref = r.u8();
  c.start_delay_s = r.u16();
  return c;
}

void encode(const TestSequence& p, std::uint8_t out[kTestSeqSize]) {
  Writer w{out};
  for (const TestStep& s : p.steps) {
    for (std::int8_t m : s.m_B) w.u8(static_cast<std::uint8_t>(m));
    w.u8(s.duration_s);
  }
}

TestSequence decode_test_seq(const std::uint8_t in[kTestSeqSize]) {
  Reader r{in};
  TestSequence t;
  for (TestStep& s : t.steps) {
    for (std::int8_t& m : s.m_B) m = static_cast<std::int8_t>(r.u8());
    s.duration_s = r.u8();
  }
  return t;
}

void encode(const ModePersist& p, std::uint8_t out[kBootSize]) {
  Writer w{out};
  w.u32(p.boot_elapsed_s);
  w.u8(p.detumble_started);
  w.u16(p.boot_count);
  w.u8(p.last_reset_cause);
  w.u32(p.last_uptime_s);
  w.u8(p.short_boot_streak);
  w.u8(p.commanded_reset);
}

ModePersist decode_boot(const std::uint8_t in[kBootSize]) {
  Reader r{in};
  ModePersist p;
  p.boot_elapsed_s = r.u32();
  p.detumble_started = r.u8();
  p.boot_count = r.u16();
  p.last_reset_cause = r.u8();
  p.last_uptime_s = r.u32();
  p.short_boot_streak = r.u8();
  p.commanded_reset = r.u8();
  return p;
}

void encode(const KeyRecord& p, std::uint8_t out[kKeyRecSize]) {
  Writer w{out};
  for (std::uint8_t b : p.key) w.u8(b);
  w.u8(p.key_id);
  w.u8(p.key_set);
}

KeyRecord decode_key(const std::uint8_t in[kKeyRecSize]) {
  Reader r{in};
  KeyRecord k;
  for (std::uint8_t& b : k.key) b = r.u8();
  k.key_id = r.u8();
  k.key_set = r.u8();
  return k;
}

void encode(const ReplayRecord& p, std::uint8_t out[kReplaySize]) {
  Writer w{out};
  w.u32(static_cast<std::uint32_t>(p.last_seq));
  w.u32(static_cast<std::uint32_t>(p.last_seq >> 32));
}

ReplayRecord decode_replay(const std::uint8_t in[kReplaySize]) {
  Reader r{in};
  ReplayRecord p;
  const std::uint64_t lo = r.u32();
  p.last_seq = lo | (static_cast<std::uint64_t>(r.u32()) << 32);
  return p;
}

ModeConfig to_mode_config(const ConfigParams& p, const ModeConfig& base) {
  ModeConfig c = base;
  c.diagnostics_enabled = p.diagnostics != 0;
  c.omega_hys1_mdps = p.omega_hys1_mdps;
  c.omega_hys2_mdps = p.omega_hys2_mdps;
  c.omega_hys3_mdps = p.omega_hys3_mdps;
  c.start_delay_s = p.start_delay_s;
  return c;
}

}  // namespace adcs::modes

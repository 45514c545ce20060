// Test fixture for the telecommand dispatcher: a board (mode machine, parameter store over an
// EEPROM fake, authenticator with a provisioned session key and a root key) and a recording
// TcTarget. Commands are signed like the ground tool signs them.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "modes/tc_dispatch.hpp"
#include "tests/unit/modes/fake_eeprom.hpp"

namespace adcs::modes::test {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kSessionKeyId = 1;
inline constexpr std::uint16_t kGround = 10;

inline const std::uint8_t* session_key() {
  static std::uint8_t k[kKeySize];
  for (std::size_t i = 0; i < kKeySize; ++i) k[i] = static_cast<std::uint8_t>(0x40 + i);
  return k;
}
inline const std::uint8_t* root_key() {
  static std::uint8_t k[kKeySize];
  for (std::size_t i = 0; i < kKeySize; ++i) k[i] = static_cast<std::uint8_t>(0xA0 ^ (7 * i));
  return k;
}

class FakeTarget final : public TcTarget {
 public:
  const ConfigParams& config() const override { return cfg; }
  Status write_config(const ConfigParams& c) override {
    ++config_writes;
    if (fail_writes) return Status::Io;
    cfg = c;
    return Status::Ok;
  }
  const TestSequence& test_sequence() const override { return seq; }
  Status write_test_sequence(const TestSequence& s) override {
    seq = s;
    return Status::Ok;
  }
  void driver_override(std::uint8_t driver, bool enabled) override {
    last_driver = driver;
    last_driver_on = enabled;
  }
  void start_sample(std::uint16_t d) override { sample_s = d; }
  std::uint64_t time_sync(std::uint64_t unix_ms) override {
    const std::uint64_t prev = utc_ms;
    utc_ms = unix_ms;
    return prev;
  }
  TleUpload upload_tle(const std::uint8_t* lines) override {
    tle.assign(lines, lines + 138);
    return tle_result;
  }
  RateInput rate() const override { return w; }
  bool extra_param(std::uint8_t id, dict::Value& v) const override {
    if (id != dict::param::kTestGain && id != dict::param::kFirmwareVersion) return false;
    v = id == dict::param::kTestGain ? gain : dict::Value{};
    v.i = id == dict::param::kFirmwareVersion ? 0x000100 : v.i;
    return true;
  }
  Status set_extra_param(std::uint8_t id, const dict::Value& v) override {
    if (id != dict::param::kTestGain) return Status::Unsupported;
    gain = v;
    return Status::Ok;
  }

  ConfigParams cfg{};
  TestSequence seq{};
  bool fail_writes = false;
  int config_writes = 0;
  std::uint8_t last_driver = 0;
  bool last_driver_on = false;
  std::int32_t sample_s = -1;
  std::uint64_t utc_ms = 0;
  std::vector<std::uint8_t> tle;
  TleUpload tle_result{Status::Ok, 0, 179784, "", ""};
  RateInput w{100, true};
  dict::Value gain{};
};

/// One board under test. `provision`: write the session key into the store.
struct Board {
  explicit Board(modes::Board b = modes::Board::Adcs2, bool provision = true)
      : board(b), mm(cfg_for(b)), store(eeprom, adcs_record_specs(), kRecCount), auth(store, root_key()),
        tc(mm, auth, target, b) {
    EXPECT_EQ(store.init(), Status::Ok);
    if (provision) {
      KeyRecord k;
      std::memcpy(k.key, session_key(), kKeySize);
      k.key_id = kSessionKeyId;
      k.key_set = 1;
      std::uint8_t kb[kKeyRecSize];
      encode(k, kb);
      EXPECT_EQ(store.write(kRecKey, kb, sizeof kb), Status::Ok);
    }
    auth.load();
  }
  static ModeConfig cfg_for(modes::Board b) {
    ModeConfig c;
    c.board = b;
    return c;
  }

  /// Put the mode machine into m (through its own API, not through telecommands).
  void enter(Mode m) {
    if (m == Mode::Off) return;
    mm.power_on(t, ResetCause::PowerOn, ModePersist{});
    if (m == Mode::Diagnostics) return;
    step(DiagResult::Pass);  // -> IDLE (start timer not expired)
    EXPECT_EQ(mm.mode(), Mode::Idle);
    auto req = [&](Mode x) { EXPECT_TRUE(mm.request(t, x).accepted) << to_string(x); };
    switch (m) {
      case Mode::Standby: req(Mode::Standby); break;
      case Mode::Test: req(Mode::Standby); req(Mode::Test); break;
      case Mode::Detumble: req(Mode::Detumble); break;
      case Mode::Pointing: req(Mode::Detumble); step(DiagResult::Pending); req(Mode::Pointing); break;
      default: break;
    }
    EXPECT_EQ(mm.mode(), m);
  }
  void step(DiagResult d) {
    t += 100;
    StepInput in;
    in.t_ms = t;
    in.rate = board == modes::Board::Adcs2 ? target.w : RateInput{};
    in.diag = d;
    mm.step(in);
  }

  TcFrame frame(const Bytes& payload, std::uint8_t port) {
    hdr_[0] = 0;
    auth_header(kGround, board == modes::Board::Adcs1 ? 4 : 5, 33, hdr_);
    TcFrame f;
    f.header = hdr_;
    f.header_len = kAuthHeaderSize;
    f.port = port;
    f.payload = payload.data();
    f.payload_len = payload.size();
    return f;
  }
  /// body + session (or root) trailer with the next sequence number.
  Bytes sign(const Bytes& body, std::uint8_t port, bool root = false) {
    Bytes p = body;
    p.resize(body.size() + kTrailerSize);
    const TcFrame f = frame(p, port);
    TcAuthenticator::sign(root ? root_key() : session_key(), root ? kRootKeyId : kSessionKeyId, ++seq, f,
                          body.size(), p.data() + body.size());
    return p;
  }
  TcReply send_raw(const Bytes& payload) {
    TcReply r;
    tc.command(frame(payload, dict::kTelecommandPort), t, r);
    return r;
  }
  TcReply send(const Bytes& body) { return send_raw(sign(body, dict::kTelecommandPort)); }
  TcReply param_raw(const Bytes& payload) {
    TcReply r;
    tc.parameter(frame(payload, dict::kParameterPort), t, r);
    return r;
  }
  TcReply param_set(const Bytes& body) { return param_raw(sign(body, dict::kParameterPort)); }

  modes::Board board;
  fakes::FakeEeprom eeprom{64, 64};
  ModeMachine mm;
  ParamStore store;
  TcAuthenticator auth;
  FakeTarget target;
  TcDispatcher tc;
  std::uint64_t t = 1000;
  std::uint64_t seq = 0;

 private:
  std::uint8_t hdr_[kAuthHeaderSize]{};
};

inline std::string text_of(const TcReply& r, std::size_t from = 3) {
  return r.len > from ? std::string(reinterpret_cast<const char*>(r.data + from), r.len - from) : std::string();
}

inline void be(Bytes& b, std::uint64_t v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) b.push_back(static_cast<std::uint8_t>(v >> (8 * (n - 1 - k))));
}

}  // namespace adcs::modes::test

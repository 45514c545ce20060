// Every telecommand of seed 001 Table H.1 (dictionary ids), in every state of the mode machine,
// on both boards: accepted exactly in the states of the table below, refused with the state
// named otherwise. The expected states are written here independently of the dictionary:
// Table H.1 for the five state commands ("Switch to DETUMBLE state if in IDLE, STANDBY or
// POINTING state", ...), and the project's documented choices (docs/MODES.md, "Telecommand
// dispatcher") for the commands Table H.1 gives no states for.
#include <gtest/gtest.h>

#include "tests/unit/tc_dispatch/tc_fixture.hpp"

namespace adcs::modes::test {
namespace {

enum : std::uint8_t {
  O = 1U << 0, I = 1U << 1, G = 1U << 2, S = 1U << 3, T = 1U << 4, D = 1U << 5, P = 1U << 6,
  kPowered = I | G | S | T | D | P, kRunning = I | S | T | D | P,
};

struct Expect {
  std::uint8_t id;
  std::uint8_t states;  //!< bits: 1 << Mode
  bool adcs1;           //!< also a command of ADCS1 (Table H.1: "equivalent for ADCS1" except POINTING etc.)
};

// Hand-written reference (seed 001 Table H.1 + docs/MODES.md).
constexpr Expect kExpected[] = {
    {dict::cmd::kIdle, S, true},              // "if in STANDBY state"
    {dict::cmd::kDetumble, I | S | P, true},  // "if in IDLE, STANDBY or POINTING state"
    {dict::cmd::kStandby, I | D | T | P, true},  // "if in IDLE, DETUMBLE, TEST or POINTING state"
    {dict::cmd::kTest, S, true},              // "if in STANDBY state"
    {dict::cmd::kPointing, D, false},         // "if in DETUMBLE state"; ADCS2 only (§3.6.1)
    {dict::cmd::kSetDiagnostics, I | S, true},
    {dict::cmd::kSample, kPowered, true},
    {dict::cmd::kUseMagnetorquerSet, I | S, true},
    {dict::cmd::kEnDriver, kRunning, true},
    {dict::cmd::kDisDriver, kRunning, true},
    {dict::cmd::kPointRef, kPowered, false},
    {dict::cmd::kTestSeq, I | S, true},
    {dict::cmd::kSetOmegaHys1, I | S | D, true},
    {dict::cmd::kSetOmegaHys2, I | S | D, true},
    {dict::cmd::kSetOmegaHys3, I | S | D, true},
    {dict::cmd::kSetDetumble, I | S, true},
    {dict::cmd::kSetAttitudeRef5, I | S | T | D, false},
    {dict::cmd::kSetAttitudeRef6, I | S | T | D, false},
    {dict::cmd::kRunDiagnostics, kRunning, true},
    {dict::cmd::kTimeSync, kPowered, true},
    {dict::cmd::kTleUpload, kPowered, false},
    {dict::cmd::kClearProhibition, kRunning, true},
    {dict::cmd::kRekey, kPowered, true},
    {dict::cmd::kTestEcho, kPowered, true},
};

// Vallado et al. 2006, SGP4-VER.TLE, satellite 00005 (line 2 cut to its 69 columns).
const char* kL1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
const char* kL2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";

/// A valid request body for each command (arguments inside their ranges).
Bytes valid_body(std::uint8_t id, Board& b) {
  Bytes v{id};
  switch (id) {
    case dict::cmd::kSetDiagnostics: v.push_back(0); break;
    case dict::cmd::kSample: be(v, 5, 2); break;
    case dict::cmd::kUseMagnetorquerSet: v.push_back(2); break;
    case dict::cmd::kEnDriver: v.push_back(4); break;
    case dict::cmd::kDisDriver: v.push_back(1); break;
    case dict::cmd::kPointRef: v.push_back(4); break;
    case dict::cmd::kTestSeq: v.insert(v.end(), {1, 10, 0xF6, 0, 5}); break;
    case dict::cmd::kSetOmegaHys1: be(v, 400, 4); break;
    case dict::cmd::kSetOmegaHys2: be(v, 1500, 4); break;
    case dict::cmd::kSetOmegaHys3: be(v, 3000, 4); break;
    case dict::cmd::kSetDetumble: be(v, 100663, 4); break;  // seed C_d = 0.006 in Q8.24
    case dict::cmd::kSetAttitudeRef5:
    case dict::cmd::kSetAttitudeRef6: be(v, 23170, 2); be(v, 23170, 2); be(v, 0, 2); be(v, 0, 2); break;
    case dict::cmd::kTimeSync: be(v, 1700000000, 4); be(v, 250, 2); break;
    case dict::cmd::kTleUpload: v.insert(v.end(), kL1, kL1 + 69); v.insert(v.end(), kL2, kL2 + 69); break;
    case dict::cmd::kRekey: {
      std::uint8_t new_key[kKeySize], wrapped[kKeySize];
      for (std::size_t i = 0; i < kKeySize; ++i) new_key[i] = static_cast<std::uint8_t>(i * 3);
      TcAuthenticator::wrap_key(root_key(), b.seq + 1, 2, new_key, wrapped);
      v.push_back(2);
      be(v, 0, 8);
      v.insert(v.end(), wrapped, wrapped + kKeySize);
      break;
    }
    case dict::cmd::kTestEcho: be(v, static_cast<std::uint16_t>(-7), 2); be(v, 0x3F000000, 4); break;
    default: break;
  }
  return v;
}

TcReply send_valid(Board& b, std::uint8_t id) {
  const Bytes body = valid_body(id, b);
  if (id == dict::cmd::kRekey) return b.send_raw(b.sign(body, dict::kTelecommandPort, true));
  if (id == dict::cmd::kTestEcho) return b.send_raw(body);  // read-only: no trailer
  return b.send(body);
}

class EveryCommand : public ::testing::TestWithParam<Expect> {};

TEST_P(EveryCommand, AcceptedExactlyInItsStatesOnBothBoards) {
  const Expect e = GetParam();
  const dict::CommandSpec* spec = dict::find_command(e.id);
  ASSERT_NE(spec, nullptr);
  int accepted = 0, refused = 0;
  for (const modes::Board bd : {modes::Board::Adcs1, modes::Board::Adcs2}) {
    for (int m = 0; m < kModeCount; ++m) {
      const Mode mode = static_cast<Mode>(m);
      if (bd == modes::Board::Adcs1 && mode == Mode::Pointing) continue;  // not reachable (§3.6.1)
      Board b(bd);
      b.enter(mode);
      const TcReply r = send_valid(b, e.id);
      SCOPED_TRACE(std::string(spec->name) + " in " + to_string(mode) + (bd == modes::Board::Adcs1 ? " on ADCS1" : " on ADCS2"));
      ASSERT_GE(r.len, 3U);
      EXPECT_EQ(r.data[0], e.id);
      if (bd == modes::Board::Adcs1 && !e.adcs1) {
        EXPECT_EQ(r.reason, dict::Reason::WrongNode);
        continue;
      }
      const bool ok_state = (e.states & (1U << m)) != 0U;
      if (!ok_state) {
        ++refused;
        EXPECT_EQ(r.reason, dict::Reason::WrongState) << text_of(r);
        // The reason names the present state.
        EXPECT_EQ(text_of(r).rfind(std::string("state ") + to_string(mode) + "; accepted in: ", 0), 0U) << text_of(r);
        EXPECT_EQ(r.detail, m);
        continue;
      }
      ++accepted;
      if (e.id == dict::cmd::kClearProhibition) {  // nothing prohibited: refused by its guard
        EXPECT_EQ(r.reason, dict::Reason::Refused) << text_of(r);
        EXPECT_EQ(r.detail, static_cast<std::uint8_t>(Reject::SameState));
        continue;
      }
      EXPECT_EQ(r.reason, dict::Reason::Ok) << text_of(r);
      if (spec->goto_state >= 0) {
        EXPECT_EQ(static_cast<int>(b.mm.mode()), spec->goto_state);
      }
    }
  }
  EXPECT_GT(accepted, 0);
  if (e.states != kPowered) {
    EXPECT_GT(refused, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(TableH1, EveryCommand, ::testing::ValuesIn(kExpected),
                         [](const ::testing::TestParamInfo<Expect>& p) {
                           const dict::CommandSpec* c = dict::find_command(p.param.id);
                           return std::string(c != nullptr ? c->name : "unknown");
                         });

TEST(TableH1, ReferenceCoversTheWholeDictionary) {
  // Every dictionary command that goes to an ADCS board is in the reference table above.
  for (const dict::CommandSpec& c : dict::kCommands) {
    if ((c.nodes & (dict::node::kAdcs1Mask | dict::node::kAdcs2Mask)) == 0U) continue;
    bool found = false;
    for (const Expect& e : kExpected) found = found || e.id == c.id;
    EXPECT_TRUE(found) << c.name;
  }
}

TEST(TableH1, DictionaryStatesEqualTheModeMachineForStateCommands) {
  // The mode machine has its own Table H.1 source-state check: both must agree.
  for (const std::uint8_t id : {dict::cmd::kIdle, dict::cmd::kDetumble, dict::cmd::kStandby, dict::cmd::kTest,
                                dict::cmd::kPointing}) {
    const dict::CommandSpec* c = dict::find_command(id);
    for (int m = 1; m < kModeCount; ++m) {
      Board b(modes::Board::Adcs2);
      b.enter(static_cast<Mode>(m));
      const bool mm_ok = b.mm.request(b.t, static_cast<Mode>(c->goto_state)).accepted;
      EXPECT_EQ(mm_ok, (c->states & (1U << m)) != 0U) << c->name << " from " << to_string(static_cast<Mode>(m));
    }
  }
}

// Commands accepted in every state get an invalid argument instead; every command with
// arguments is checked at both ends of its range, and the reason names the range.
struct Invalid {
  Bytes body;
  dict::Reason reason;
  const char* text;  //!< expected reason text (prefix)
};

TEST(TableH1, InvalidArgumentsAreRefusedWithTheRange) {
  Bytes tle_bad{dict::cmd::kTleUpload};
  tle_bad.insert(tle_bad.end(), kL1, kL1 + 69);
  tle_bad.insert(tle_bad.end(), kL2, kL2 + 69);
  tle_bad[69] = '4';  // line 1 checksum digit 3 -> 4
  auto b32 = [](std::uint8_t id, std::int64_t v) { Bytes x{id}; be(x, static_cast<std::uint64_t>(v), 4); return x; };
  const Invalid cases[] = {
      {{dict::cmd::kSample, 0x17, 0x71}, dict::Reason::OutOfRange, "duration outside [0, 6000] s"},  // Table H.1: 0000-6000
      {{dict::cmd::kSetDiagnostics, 2}, dict::Reason::OutOfRange, "on outside [0, 1]"},
      {{dict::cmd::kUseMagnetorquerSet, 3}, dict::Reason::OutOfRange, "set outside [1, 2]"},  // Table H.2 {1, 2}
      {{dict::cmd::kUseMagnetorquerSet, 0}, dict::Reason::OutOfRange, "set outside [1, 2]"},
      {{dict::cmd::kEnDriver, 10}, dict::Reason::OutOfRange, "driver outside [1, 9]"},  // "Valid values are 1 to 9"
      {{dict::cmd::kDisDriver, 0}, dict::Reason::OutOfRange, "driver outside [1, 9]"},
      {{dict::cmd::kPointRef, 8}, dict::Reason::OutOfRange, "ref outside [1, 7]"},  // Table H.2: six, and the slew (7)
      {{dict::cmd::kPointRef, 0}, dict::Reason::OutOfRange, "ref outside [1, 7]"},
      {{dict::cmd::kTestSeq, 8, 0, 0, 0, 1}, dict::Reason::OutOfRange, "step outside [0, 7]"},
      {{dict::cmd::kTestSeq, 0, 0x80, 0, 0, 1}, dict::Reason::OutOfRange, "m_x outside [-127, 127]"},
      {b32(dict::cmd::kSetOmegaHys1, 49), dict::Reason::OutOfRange, "omega outside [50, 5000] mdeg/s"},
      {b32(dict::cmd::kSetOmegaHys2, 20001), dict::Reason::OutOfRange, "omega outside [100, 20000] mdeg/s"},
      {b32(dict::cmd::kSetOmegaHys3, 720001), dict::Reason::OutOfRange, "omega outside [100, 720000] mdeg/s"},
      {b32(dict::cmd::kSetDetumble, -1), dict::Reason::OutOfRange, "gain outside [0, 16777216]"},
      {{dict::cmd::kSetAttitudeRef5, 0x80, 0x00, 0, 0, 0, 0, 0, 0}, dict::Reason::OutOfRange, "q0 outside [-32767, 32767] Q15"},
      {{dict::cmd::kTimeSync, 0x65, 0x53, 0xF1, 0x00, 0x03, 0xE8}, dict::Reason::OutOfRange, "ms outside [0, 999] ms"},
      {{dict::cmd::kTimeSync, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00}, dict::Reason::OutOfRange, "unix_s outside [946684800, 4102444800] s"},
      {tle_bad, dict::Reason::BadFormat, "tle: TLE line number, characters or mod-10 checksum wrong"},
      {{dict::cmd::kTestEcho, 0x03, 0xE9, 0, 0, 0, 0}, dict::Reason::OutOfRange, "a outside [-1000, 1000]"},
      {{dict::cmd::kTestEcho, 0, 0, 0x7F, 0xC0, 0, 0}, dict::Reason::OutOfRange, "x outside its f32 range"},  // NaN
      {{dict::cmd::kSample, 0x00}, dict::Reason::BadLength, "length 2, expected 3"},
  };
  for (const Invalid& c : cases) {
    Board b(modes::Board::Adcs2);
    b.enter(Mode::Standby);
    const TcReply r = c.body[0] == dict::cmd::kTestEcho ? b.send_raw(c.body) : b.send(c.body);
    EXPECT_EQ(r.reason, c.reason) << c.text << " / " << text_of(r);
    EXPECT_EQ(text_of(r).rfind(c.text, 0), 0U) << "got: " << text_of(r);
    EXPECT_EQ(b.tc.counters().rejected, 1U);
    EXPECT_EQ(b.tc.counters().accepted, 0U);
    EXPECT_EQ(b.target.config_writes, 0);
  }
}

TEST(TableH1, RekeyWithAnInvalidKeyIdIsRefused) {
  for (const std::uint8_t id : {std::uint8_t{0}, std::uint8_t{255}}) {
    Board b(modes::Board::Adcs2);
    b.enter(Mode::Idle);
    Bytes body{dict::cmd::kRekey, id};
    be(body, 0, 8);
    body.resize(body.size() + kKeySize, 0x11);
    const TcReply r = b.send_raw(b.sign(body, dict::kTelecommandPort, true));
    EXPECT_EQ(r.reason, dict::Reason::OutOfRange);
    EXPECT_EQ(text_of(r), "key_id outside [1, 254]");
    EXPECT_EQ(b.auth.key_id(), kSessionKeyId);  // unchanged
  }
}

}  // namespace
}  // namespace adcs::modes::test

// Telecommand dispatcher: guards (POINTING only below omega_hys1, hysteresis ordering, unit
// quaternions, actuator prohibition), authentication at the dispatcher (no key, forged,
// bit-flipped, replayed, other board, re-key), the parameter port, the reboot port, effects.
#include <gtest/gtest.h>

#include <random>

#include "tests/support/verify.hpp"
#include "tests/unit/tc_dispatch/tc_fixture.hpp"

namespace adcs::modes::test {
namespace {

Bytes cmd(std::uint8_t id) { return Bytes{id}; }
Bytes cmd32(std::uint8_t id, std::int64_t v) {
  Bytes b{id};
  be(b, static_cast<std::uint64_t>(v), 4);
  return b;
}

TEST(Pointing, RefusedAtAndAboveOmegaHys1WithTheRateInTheReason) {
  // Table H.1 ADCS2_POINTING: "A state switch will only occur if the angular velocity is below
  // a threshold" (omega_hys1, default 300 mdeg/s, docs/MODES.md).
  for (const std::int32_t w : {300, 350, 5000}) {
    Board b;
    b.enter(Mode::Detumble);
    b.target.w = {w, true};
    b.step(DiagResult::Pending);
    const TcReply r = b.send(cmd(dict::cmd::kPointing));
    EXPECT_EQ(r.reason, dict::Reason::Refused);
    EXPECT_EQ(r.detail, static_cast<std::uint8_t>(Reject::RateAboveThreshold));
    EXPECT_EQ(text_of(r), "angular rate above omega_hys1: rate " + std::to_string(w) +
                              " mdeg/s >= omega_hys1 300 mdeg/s");
    EXPECT_EQ(b.mm.mode(), Mode::Detumble);
    EXPECT_EQ(b.tc.counters().rejected, 1U);
  }
  Board b;
  b.enter(Mode::Detumble);
  b.target.w = {299, true};
  b.step(DiagResult::Pending);
  EXPECT_EQ(b.send(cmd(dict::cmd::kPointing)).reason, dict::Reason::Ok);
  EXPECT_EQ(b.mm.mode(), Mode::Pointing);
}

TEST(Pointing, RefusedWithoutARateEstimate) {
  Board b;
  b.enter(Mode::Detumble);
  b.target.w = {0, false};
  b.step(DiagResult::Pending);
  const TcReply r = b.send(cmd(dict::cmd::kPointing));
  EXPECT_EQ(r.reason, dict::Reason::Refused);
  EXPECT_EQ(r.detail, static_cast<std::uint8_t>(Reject::RateUnknown));
}

TEST(Pointing, NotACommandOfAdcs1) {
  Board b(modes::Board::Adcs1);
  b.enter(Mode::Detumble);
  const TcReply r = b.send(cmd(dict::cmd::kPointing));
  EXPECT_EQ(r.reason, dict::Reason::WrongNode);
  EXPECT_EQ(text_of(r), "POINTING is not a command of this board");
}

TEST(Hysteresis, OrderingNarrowsTheRangeAndTheReasonSaysSo) {
  Board b;
  b.enter(Mode::Standby);
  // Defaults hys1 300 < hys2 1000 < hys3 2000 mdeg/s.
  TcReply r = b.send(cmd32(dict::cmd::kSetOmegaHys1, 1000));
  EXPECT_EQ(r.reason, dict::Reason::OutOfRange);
  EXPECT_EQ(text_of(r), "omega_hys1 = 1000 outside [50, 999] mdeg/s (omega_hys1 < omega_hys2, omega_hys3)");
  r = b.send(cmd32(dict::cmd::kSetOmegaHys2, 300));
  EXPECT_EQ(text_of(r), "omega_hys2 = 300 outside [301, 20000] mdeg/s (omega_hys1 < omega_hys2, omega_hys3)");
  r = b.send(cmd32(dict::cmd::kSetOmegaHys3, 250));
  EXPECT_EQ(r.reason, dict::Reason::OutOfRange);
  EXPECT_EQ(b.target.config_writes, 0);
  EXPECT_EQ(b.send(cmd32(dict::cmd::kSetOmegaHys1, 999)).reason, dict::Reason::Ok);
  EXPECT_EQ(b.target.cfg.omega_hys1_mdps, 999);
  EXPECT_EQ(b.send(cmd32(dict::cmd::kSetOmegaHys2, 1000)).reason, dict::Reason::Ok);
}

TEST(AttitudeRef, MustBeAUnitQuaternion) {
  Board b;
  b.enter(Mode::Idle);
  Bytes half{dict::cmd::kSetAttitudeRef6};
  for (const int q : {16384, 0, 0, 0}) be(half, static_cast<std::uint16_t>(q), 2);  // |q| = 0.5
  const TcReply r = b.send(half);
  EXPECT_EQ(r.reason, dict::Reason::OutOfRange);
  EXPECT_EQ(text_of(r), "|q|^2 (Q30) = 268435456 outside [1052202764, 1095149814] (unit quaternion)");
  Bytes unit{dict::cmd::kSetAttitudeRef6};
  for (const int q : {0, 0, -32767, 0}) be(unit, static_cast<std::uint16_t>(q), 2);
  EXPECT_EQ(b.send(unit).reason, dict::Reason::Ok);
  EXPECT_EQ(b.target.cfg.ref_q15[1][2], -32767);
  EXPECT_EQ(b.target.cfg.ref_q15[0][0], 32767);  // slot 5 untouched
}

TEST(Prohibition, FailedDiagnosticsBlockDetumbleUntilCleared) {
  Board b;
  b.mm.power_on(b.t, ResetCause::PowerOn, ModePersist{});
  b.step(DiagResult::FailNoWorkingSet);
  ASSERT_EQ(b.mm.mode(), Mode::Idle);
  TcReply r = b.send(cmd(dict::cmd::kDetumble));
  EXPECT_EQ(r.reason, dict::Reason::Refused);
  EXPECT_EQ(text_of(r), "actuators prohibited by diagnostics");
  EXPECT_EQ(b.send(cmd(dict::cmd::kClearProhibition)).reason, dict::Reason::Ok);
  EXPECT_EQ(b.send(cmd(dict::cmd::kDetumble)).reason, dict::Reason::Ok);
  EXPECT_EQ(b.mm.mode(), Mode::Detumble);
}

TEST(Auth, NoKeyRefusesEveryMutatingCommandButNotReadOnlyOnes) {
  Board b(modes::Board::Adcs2, /*provision=*/false);
  b.enter(Mode::Standby);
  int n = 0;
  for (const dict::CommandSpec& c : dict::kCommands) {
    if (c.auth != dict::Auth::Session) continue;
    Bytes body{c.id};
    body.resize(body.size() + 4, 0);  // any body: authentication comes first
    const TcReply r = b.send(body);
    EXPECT_EQ(r.reason, dict::Reason::NotAuthenticated) << c.name;
    EXPECT_EQ(r.detail, static_cast<std::uint8_t>(AuthResult::NoKey));
    EXPECT_EQ(text_of(r), "authentication: no key");
    ++n;
  }
  EXPECT_GE(n, 20);
  EXPECT_EQ(b.tc.counters().auth_refused, static_cast<std::uint32_t>(n));
  EXPECT_EQ(b.mm.mode(), Mode::Standby);
  EXPECT_EQ(b.target.config_writes, 0);
  // Read-only: TEST_ECHO and parameter get.
  Bytes echo{dict::cmd::kTestEcho, 0, 1, 0x3F, 0x80, 0, 0};
  EXPECT_EQ(b.send_raw(echo).reason, dict::Reason::Ok);
  EXPECT_EQ(b.param_raw({dict::kParamGet, dict::param::kDiagnostics}).reason, dict::Reason::Ok);
  EXPECT_EQ(b.param_set({dict::kParamSet, dict::param::kDiagnostics, 0}).reason, dict::Reason::NotAuthenticated);
}

TEST(Auth, ForgedBitFlippedReplayedAndOtherBoardCommandsAreNeverExecuted) {
  const std::size_t n = adcs::test::scaled<std::size_t>(3000, 100000);
  std::mt19937_64 rng(20261214);
  Board b;
  b.enter(Mode::Standby);
  const Bytes genuine = b.sign(cmd(dict::cmd::kDetumble), dict::kTelecommandPort);
  std::size_t accepted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Bytes p = genuine;
    switch (i % 3) {
      case 0: p[rng() % p.size()] ^= static_cast<std::uint8_t>(1U << (rng() % 8)); break;  // one bit flipped
      case 1:  // forged trailer: right key id, random sequence number and tag
        for (std::size_t k = 2; k < p.size(); ++k) p[k] = static_cast<std::uint8_t>(rng());
        break;
      default: p = b.sign(cmd(dict::cmd::kDetumble), dict::kTelecommandPort);  // genuine, signed ...
        p[1 + 1 + 7] ^= 0x01U;  // ... but the sequence number altered (its low bit)
        break;
    }
    accepted += b.send_raw(p).reason == dict::Reason::Ok ? 1U : 0U;
  }
  EXPECT_EQ(accepted, 0U);
  // Every one counted: by authentication, or (command id byte flipped to an unknown id) as a
  // rejected request.
  EXPECT_EQ(b.tc.counters().auth_refused + b.tc.counters().rejected, n);
  EXPECT_GT(b.tc.counters().auth_refused, n - n / 50);
  EXPECT_EQ(b.tc.counters().accepted, 0U);
  EXPECT_EQ(b.mm.mode(), Mode::Standby);
  adcs::test::report("F.tcdispatch.forged_accepted", static_cast<double>(accepted), "commands", "0", accepted == 0);
  // The genuine one (never executed: the altered copies were all refused) is accepted once,
  // then it is a replay.
  EXPECT_EQ(b.send_raw(genuine).reason, dict::Reason::Ok);
  EXPECT_EQ(b.mm.mode(), Mode::Detumble);
  const TcReply again = b.send_raw(genuine);
  EXPECT_EQ(again.detail, static_cast<std::uint8_t>(AuthResult::Replay));
  // Signed for ADCS2 (destination 5), presented to ADCS1 (destination 4): bad tag.
  Board a1(modes::Board::Adcs1);
  a1.enter(Mode::Standby);
  const TcReply other = a1.send_raw(b.sign(cmd(dict::cmd::kDetumble), dict::kTelecommandPort));
  EXPECT_EQ(other.detail, static_cast<std::uint8_t>(AuthResult::BadTag));
  EXPECT_EQ(a1.mm.mode(), Mode::Standby);
}

TEST(Auth, RekeyInstallsANewSessionKey) {
  Board b;
  b.enter(Mode::Idle);
  std::uint8_t k2[kKeySize], wrapped[kKeySize];
  for (std::size_t i = 0; i < kKeySize; ++i) k2[i] = static_cast<std::uint8_t>(0x5A + i);
  TcAuthenticator::wrap_key(root_key(), b.seq + 1, 7, k2, wrapped);
  Bytes body{dict::cmd::kRekey, 7};
  be(body, 1000, 8);
  body.insert(body.end(), wrapped, wrapped + kKeySize);
  // Signed with the session key instead of the root key: refused.
  EXPECT_EQ(b.send(body).detail, static_cast<std::uint8_t>(AuthResult::WrongKeyId));
  TcAuthenticator::wrap_key(root_key(), b.seq + 1, 7, k2, wrapped);
  std::copy(wrapped, wrapped + kKeySize, body.end() - kKeySize);
  EXPECT_EQ(b.send_raw(b.sign(body, dict::kTelecommandPort, true)).reason, dict::Reason::Ok);
  EXPECT_EQ(b.auth.key_id(), 7);
  EXPECT_EQ(b.auth.last_seq(), 1000U);  // the floor
  // The old key no longer works; the new one does, above the floor.
  EXPECT_EQ(b.send(cmd(dict::cmd::kStandby)).detail, static_cast<std::uint8_t>(AuthResult::WrongKeyId));
  Bytes p{dict::cmd::kStandby};
  p.resize(1 + kTrailerSize);
  TcAuthenticator::sign(k2, 7, 1001, b.frame(p, dict::kTelecommandPort), 1, p.data() + 1);
  EXPECT_EQ(b.send_raw(p).reason, dict::Reason::Ok);
  EXPECT_EQ(b.mm.mode(), Mode::Standby);
}

TEST(Effects, ParametersDriversSequenceTimeTleAndSample) {
  Board b;
  b.enter(Mode::Standby);
  EXPECT_EQ(b.send({dict::cmd::kSetDiagnostics, 0}).reason, dict::Reason::Ok);
  EXPECT_EQ(b.target.cfg.diagnostics, 0);
  EXPECT_EQ(b.send({dict::cmd::kDisDriver, 2}).reason, dict::Reason::Ok);  // Table H.2 default 0x007
  EXPECT_EQ(b.target.cfg.drivers_enabled, 0x005);
  EXPECT_EQ(b.target.last_driver, 2);
  EXPECT_FALSE(b.target.last_driver_on);
  EXPECT_EQ(b.send({dict::cmd::kEnDriver, 9}).reason, dict::Reason::Ok);
  EXPECT_EQ(b.target.cfg.drivers_enabled, 0x105);
  EXPECT_EQ(b.send({dict::cmd::kTestSeq, 3, 127, 0x81, 0, 20}).reason, dict::Reason::Ok);
  EXPECT_EQ(b.target.seq.steps[3].m_B[0], 127);
  EXPECT_EQ(b.target.seq.steps[3].m_B[1], -127);
  EXPECT_EQ(b.target.seq.steps[3].duration_s, 20);
  EXPECT_EQ(b.send({dict::cmd::kSample, 0x17, 0x70}).reason, dict::Reason::Ok);  // 6000 s, the maximum
  EXPECT_EQ(b.target.sample_s, 6000);
  Bytes ts{dict::cmd::kTimeSync};
  be(ts, 1700000000, 4);
  be(ts, 250, 2);
  b.target.utc_ms = 1699999999123ULL;
  const TcReply t = b.send(ts);
  ASSERT_EQ(t.reason, dict::Reason::Ok);
  ASSERT_EQ(t.len, 3U + 6U);
  EXPECT_EQ(dict::load_be(t.data + 3, 4), 1699999999U);  // previous time in the reply
  EXPECT_EQ(dict::load_be(t.data + 7, 2), 123U);
  EXPECT_EQ(b.target.utc_ms, 1700000000250ULL);
  b.target.fail_writes = true;
  const TcReply f = b.send({dict::cmd::kUseMagnetorquerSet, 2});
  EXPECT_EQ(f.reason, dict::Reason::Failed);
  EXPECT_EQ(text_of(f), "parameter store write failed");
}

TEST(Effects, TleUploadRepliesTheEpochOrTheParserReason) {
  Board b;
  b.enter(Mode::Detumble);
  const char* l1 = "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753";
  const char* l2 = "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667";
  Bytes body{dict::cmd::kTleUpload};
  body.insert(body.end(), l1, l1 + 69);
  body.insert(body.end(), l2, l2 + 69);
  const TcReply r = b.send(body);
  ASSERT_EQ(r.reason, dict::Reason::Ok);
  ASSERT_EQ(r.len, 3U + 5U);
  EXPECT_EQ(dict::load_be(r.data + 4, 4), 179784U);
  EXPECT_EQ(std::string(b.target.tle.begin(), b.target.tle.begin() + 69), l1);
  b.target.tle_result = {Status::OutOfRange, 0, 0, "line2.eccentricity", "out of range"};
  const TcReply bad = b.send(body);
  EXPECT_EQ(bad.reason, dict::Reason::Failed);
  EXPECT_EQ(text_of(bad), "TLE: line2.eccentricity: out of range");
}

TEST(ParameterPort, GetIsOpenSetIsAuthenticatedRangeAndStateChecked) {
  Board b;
  b.enter(Mode::Detumble);
  TcReply r = b.param_raw({dict::kParamGet, dict::param::kOmegaHys2});
  ASSERT_EQ(r.reason, dict::Reason::Ok);
  ASSERT_EQ(r.len, 3U + 4U);
  EXPECT_EQ(dict::load_be(r.data + 3, 4), 1000U);  // default
  // Unsigned set: refused by authentication, value unchanged.
  Bytes set{dict::kParamSet, dict::param::kOmegaHys2};
  be(set, 1500, 4);
  Bytes unsigned_set = set;
  unsigned_set.resize(set.size() + kTrailerSize, 0);
  r = b.param_raw(unsigned_set);
  EXPECT_EQ(r.data[2], static_cast<std::uint8_t>(dict::Reason::NotAuthenticated));
  EXPECT_EQ(b.target.cfg.omega_hys2_mdps, 1000);
  r = b.param_set(set);
  ASSERT_EQ(r.reason, dict::Reason::Ok) << text_of(r);
  EXPECT_EQ(dict::load_be(r.data + 3, 4), 1500U);
  EXPECT_EQ(b.target.cfg.omega_hys2_mdps, 1500);
  // magnetorquer_set inherits USE_MAGNETORQUER_SET's states (IDLE, STANDBY): not in DETUMBLE.
  r = b.param_set({dict::kParamSet, dict::param::kMagnetorquerSet, 2});
  EXPECT_EQ(r.data[2], static_cast<std::uint8_t>(dict::Reason::WrongState));
  EXPECT_EQ(text_of(r), "state DETUMBLE; accepted in: IDLE, STANDBY");
  Bytes far{dict::kParamSet, dict::param::kStartDelayS};
  be(far, 2701, 2);
  r = b.param_set(far);
  EXPECT_EQ(r.data[2], static_cast<std::uint8_t>(dict::Reason::OutOfRange));
  EXPECT_EQ(text_of(r), "value outside [1800, 2700] s");  // §6.8: 30-45 min
  // Read-only and extra parameters.
  r = b.param_set({dict::kParamSet, dict::param::kFirmwareVersion, 0, 0, 0, 1});
  EXPECT_EQ(r.data[2], static_cast<std::uint8_t>(dict::Reason::ReadOnly));
  r = b.param_set({dict::kParamSet, dict::param::kTestGain, 0x40, 0x10, 0, 0});  // 2.25f
  ASSERT_EQ(r.reason, dict::Reason::Ok) << text_of(r);
  EXPECT_EQ(b.target.gain.f, 2.25F);
  r = b.param_raw({dict::kParamGet, 0xEE});
  EXPECT_EQ(r.data[2], static_cast<std::uint8_t>(dict::Reason::UnknownParam));
}

TEST(RebootPort, NeedsTheTagOnThisNode) {
  Board b;
  b.enter(Mode::Idle);
  Bytes magic;
  be(magic, 0x80078007U, 4);  // libcsp CSP_REBOOT_MAGIC
  EXPECT_EQ(b.tc.reboot(b.frame(magic, 4)), SystemRequest::None);  // libcsp would reboot here
  EXPECT_EQ(b.tc.counters().auth_refused, 1U);
  const Bytes signed_magic = b.sign(magic, 4);
  EXPECT_EQ(b.tc.reboot(b.frame(signed_magic, 4)), SystemRequest::Reboot);
  EXPECT_EQ(b.tc.reboot(b.frame(signed_magic, 4)), SystemRequest::None);  // replay
  Bytes down;
  be(down, 0xD1E5529AU, 4);
  const Bytes s2 = b.sign(down, 4);
  EXPECT_EQ(b.tc.reboot(b.frame(s2, 4)), SystemRequest::Shutdown);
  Bytes junk;
  be(junk, 0x12345678U, 4);
  const Bytes s3 = b.sign(junk, 4);
  EXPECT_EQ(b.tc.reboot(b.frame(s3, 4)), SystemRequest::None);
}

}  // namespace
}  // namespace adcs::modes::test

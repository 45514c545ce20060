// Simulated EPS: seed 001 §3.6.1 OFF ("Per default the EPS turns on the ADCS1 ... A settable
// variable in the EPS EEPROM determines if the EPS should start ADCS1 or ADCS2 per default")
// and Table H.1 ADCS_ON / ADCS_OFF / ADCS_SET_DEFAULT_1 ("1 means ADCS1 and 2 means ADCS2.
// Value saved in EEPROM"), authenticated like the ADCS boards' commands.
#include "host_sim/eps/eps_core.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "modes/adcs_params.hpp"
#include "modes/tc_dispatch.hpp"
#include "tests/unit/modes/fake_eeprom.hpp"

namespace adcs::sim {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct FakeSwitch final : PowerSwitch {
  void set(int board, bool on) override { log.push_back(on ? board : -board); }
  std::vector<int> log;
};

struct Eps {
  explicit Eps(modes::fakes::FakeEeprom& e) : core(e, sw) {
    EXPECT_EQ(core.init(), Status::Ok);
    for (std::size_t i = 0; i < modes::kKeySize; ++i) key[i] = static_cast<std::uint8_t>(i + 1);
    EXPECT_EQ(core.provision_key(1, key), Status::Ok);
  }
  Bytes send(Bytes body, bool sign = true, std::uint64_t seq = 0) {
    std::uint8_t hdr[modes::kAuthHeaderSize];
    modes::auth_header(10, dict::node::kEpsAddress, 20, hdr);
    const std::size_t n = body.size();
    if (sign) {
      body.resize(n + modes::kTrailerSize);
      const modes::TcFrame f{hdr, sizeof hdr, dict::kTelecommandPort, body.data(), body.size()};
      modes::TcAuthenticator::sign(key, 1, seq != 0 ? seq : ++next, f, n, body.data() + n);
    }
    Bytes reply;
    core.command({hdr, sizeof hdr, dict::kTelecommandPort, body.data(), body.size()}, reply);
    return reply;
  }
  FakeSwitch sw;
  EpsCore core;
  std::uint8_t key[modes::kKeySize];
  std::uint64_t next = 0;
};

TEST(Eps, PowersAdcs1ByDefaultAndObeysSignedCommands) {
  modes::fakes::FakeEeprom e(64, 64);
  Eps eps(e);
  EXPECT_EQ(eps.sw.log, (std::vector<int>{1}));  // seed: ADCS1 per default
  EXPECT_EQ(eps.core.powered(), 0x1);
  Bytes r = eps.send({dict::cmd::kAdcsOn, 2});
  ASSERT_EQ(r.size(), 5U);
  EXPECT_EQ(r[1], 0);
  EXPECT_EQ(r[3], 0x3);  // both powered
  r = eps.send({dict::cmd::kAdcsOff, 0});  // 0 = both
  EXPECT_EQ(r[3], 0x0);
  EXPECT_EQ(eps.sw.log, (std::vector<int>{1, 2, -1, -2}));
  r = eps.send({dict::cmd::kAdcsOn, 0});  // 0 = the default board
  EXPECT_EQ(r[3], 0x1);
  r = eps.send({dict::cmd::kAdcsSetDefault, 3});  // "1 means ADCS1 and 2 means ADCS2"
  EXPECT_EQ(r[1], static_cast<std::uint8_t>(dict::Reason::OutOfRange));
  EXPECT_EQ(eps.core.counters().accepted, 3U);
}

TEST(Eps, UnsignedOrReplayedCommandsDoNotSwitchAnything) {
  modes::fakes::FakeEeprom e(64, 64);
  Eps eps(e);
  Bytes r = eps.send({dict::cmd::kAdcsOff, 1}, /*sign=*/false);
  EXPECT_EQ(r[1], static_cast<std::uint8_t>(dict::Reason::NotAuthenticated));
  r = eps.send({dict::cmd::kAdcsOff, 1}, true, 5);
  EXPECT_EQ(r[1], 0);
  r = eps.send({dict::cmd::kAdcsOn, 1}, true, 5);  // same sequence number again
  EXPECT_EQ(r[1], static_cast<std::uint8_t>(dict::Reason::NotAuthenticated));
  EXPECT_EQ(r[2], static_cast<std::uint8_t>(modes::AuthResult::Replay));
  EXPECT_EQ(eps.core.powered(), 0x0);
  EXPECT_EQ(eps.core.counters().auth_refused, 2U);
  // EPS_STATUS is read-only: no trailer needed.
  r = eps.send({dict::cmd::kEpsStatus}, false);
  ASSERT_EQ(r.size(), 7U);
  EXPECT_EQ(r[1], 0);
  EXPECT_EQ(r[4], 1);                   // default ADCS1
  EXPECT_EQ((r[5] << 8) | r[6], 2);     // on at start, off
}

TEST(Eps, DefaultBoardIsKeptInTheEpsEepromAcrossPowerCycles) {
  modes::fakes::FakeEeprom e(64, 64);
  {
    Eps eps(e);
    EXPECT_EQ(eps.send({dict::cmd::kAdcsSetDefault, 2})[1], 0);
    EXPECT_EQ(eps.core.default_adcs(), 2);
  }
  Eps again(e);  // EPS power cycle: same EEPROM
  EXPECT_EQ(again.core.default_adcs(), 2);
  EXPECT_EQ(again.sw.log, (std::vector<int>{2}));
  EXPECT_EQ(again.core.powered(), 0x2);
}

}  // namespace
}  // namespace adcs::sim

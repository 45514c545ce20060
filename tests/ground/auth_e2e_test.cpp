// End to end over the udp loopback bus (issue F acceptance): a real adcs_node process with a
// provisioned session key, and an in-process ground client (ground/client.hpp) that sends
// forged mutating telecommands: random trailers, genuine commands with one bit flipped
// (header-bound fields included: a command signed for another node), and replays of a
// command the node accepted. 0 may be accepted, and every refusal must be counted in the
// node's housekeeping telemetry (auth_refused + commands_rejected). Size scaled(1000, 10000).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tests/ground/test_bus.hpp"
#include "ground/client.hpp"
#include "ground/key_file.hpp"
#include "modes/tc_auth.hpp"
#include "modes/tc_dispatch.hpp"
#include "tests/support/verify.hpp"

namespace {

using adcs::csp::Packet;
using Bytes = std::vector<std::uint8_t>;


class AuthE2e : public ::testing::Test {
 protected:
  void SetUp() override {
    port_ = adcs::test::ground::claim_port(lock_fd_);
    ASSERT_GT(port_, 0);
    key_path_ = "/tmp/adcs-auth-e2e-" + std::to_string(port_) + ".key";
    std::remove(key_path_.c_str());
    for (std::size_t i = 0; i < key_.key.size(); ++i) key_.key[i] = static_cast<std::uint8_t>(0x11 * i + 3);
    key_.id = 1;
    adcs::ground::write_key_file(key_path_, key_);
    const std::string got = adcs::test::ground::spawn(
        {ADCS_NODE_BIN, "--board", "adcs2", "--bus", "udp:" + std::to_string(port_), "--provision-key", key_path_},
        pid_);
    ASSERT_GT(pid_, 0);
    ASSERT_NE(got.find("key_id=1"), std::string::npos) << got;
    client_ = std::make_unique<adcs::ground::Client>("udp:" + std::to_string(port_), adcs::csp::Version::V2, 10);
  }
  void TearDown() override {
    client_.reset();
    if (pid_ > 0) {
      int st = 0;
      ::kill(pid_, SIGTERM);
      EXPECT_EQ(::waitpid(pid_, &st, 0), pid_);
      EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << st;
    }
    std::remove(key_path_.c_str());
    if (lock_fd_ >= 0) ::close(lock_fd_);
  }

  /// Send body to adcs2 port 10; `mutate` may change the signed packet (nullptr: unsigned).
  bool send(const Bytes& body, std::uint64_t seq, std::uint16_t sign_dst, const std::function<void(Packet&)>& mutate,
            Packet& reply) {
    const adcs::ground::Client::Signer s = [&](std::uint16_t src, std::uint16_t dst, std::uint8_t sport,
                                               std::uint8_t dport, Packet& p) {
      (void)dst;
      std::uint8_t hdr[adcs::modes::kAuthHeaderSize];
      adcs::modes::auth_header(src, sign_dst, sport, hdr);
      adcs::modes::TcFrame f{hdr, sizeof hdr, dport, p.data, p.length};
      adcs::modes::TcAuthenticator::sign(key_.key.data(), key_.id, seq, f, p.length, p.data + p.length);
      p.length = static_cast<std::uint16_t>(p.length + adcs::modes::kTrailerSize);
      if (mutate) mutate(p);
    };
    return client_->transact(5, 10, body.data(), body.size(), 2.0, reply, s);
  }
  std::uint32_t telemetry(std::uint8_t id) {
    Packet r;
    const std::uint8_t req = 1;
    EXPECT_TRUE(client_->transact(5, 12, &req, 1, 2.0, r));
    std::size_t off = 1;
    for (const adcs::dict::FieldSpec& f : adcs::dict::kTelemetry) {
      if (f.id == id) return adcs::dict::load_be(r.data + off, adcs::dict::wire_size(f.type));
      off += adcs::dict::wire_size(f.type);
    }
    ADD_FAILURE() << "no telemetry field " << int(id);
    return 0;
  }

  int port_ = 0, lock_fd_ = -1;
  pid_t pid_ = -1;
  std::string key_path_;
  adcs::ground::KeyFile key_;
  std::unique_ptr<adcs::ground::Client> client_;
};

TEST_F(AuthE2e, ForgedCommandsAreNeverAcceptedAndEachRefusalIsCounted) {
  const std::size_t n = adcs::test::scaled<std::size_t>(1000, 10000);
  std::mt19937_64 rng(7);
  // One genuine command first (accepted), later replayed.
  const Bytes detumble{adcs::dict::cmd::kDetumble};
  Packet r;
  ASSERT_TRUE(send(detumble, 1, 5, nullptr, r));
  ASSERT_EQ(r.data[1], 0) << "genuine DETUMBLE refused";
  const Bytes bodies[] = {{adcs::dict::cmd::kStandby}, {adcs::dict::cmd::kSetDiagnostics, 0},
                          {adcs::dict::cmd::kDisDriver, 1}, {adcs::dict::cmd::kSample, 0, 9}};
  std::size_t accepted = 0, answered = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Bytes& body = bodies[i % 4];
    std::function<void(Packet&)> mutate;
    std::uint16_t dst = 5;
    std::uint64_t seq = 2 + i;
    switch (i % 4) {
      case 0:  // forged trailer: right key id, random sequence number and tag
        mutate = [&](Packet& p) {
          for (std::size_t k = p.length - adcs::modes::kTrailerSize + 1; k < p.length; ++k) p.data[k] = static_cast<std::uint8_t>(rng());
        };
        break;
      case 1:  // genuine, then one bit flipped anywhere in body or trailer
        mutate = [&](Packet& p) { p.data[rng() % p.length] ^= static_cast<std::uint8_t>(1U << (rng() % 8)); };
        break;
      case 2: dst = 4; break;  // signed for ADCS1, sent to ADCS2 (the header is authenticated)
      default: seq = 1; break;  // replay of the accepted sequence number 1
    }
    ASSERT_TRUE(send(body, seq, dst, mutate, r)) << "no reply to forged command " << i;
    ++answered;
    accepted += r.data[1] == 0 ? 1U : 0U;
  }
  const std::uint32_t refused = telemetry(adcs::dict::tlm::kAuthRefused);
  const std::uint32_t rejected = telemetry(adcs::dict::tlm::kCommandsRejected);
  const std::uint32_t ok = telemetry(adcs::dict::tlm::kCommandsAccepted);
  EXPECT_EQ(accepted, 0U);
  EXPECT_EQ(answered, n);
  EXPECT_EQ(ok, 1U);                        // only the genuine DETUMBLE
  EXPECT_EQ(refused + rejected, n);         // every forged one counted
  EXPECT_GE(refused, n - n / 40);           // rejected only where a flip hit the command id byte
  EXPECT_EQ(telemetry(adcs::dict::tlm::kState), static_cast<std::uint32_t>(adcs::modes::Mode::Detumble));
  adcs::test::report("F.tcauth.e2e_forged_accepted", static_cast<double>(accepted), "commands", "0", accepted == 0);
  adcs::test::report("F.tcauth.e2e_refusals_counted", static_cast<double>(refused + rejected), "of sent",
                     std::to_string(n).c_str(), refused + rejected == n);
}

TEST_F(AuthE2e, TheKeyIsNeverReadableThroughTelemetryParametersOrDumps) {
  // Issue F: "the key is never readable through telemetry". Collect everything the read-only
  // ports give (telemetry, every parameter id, the buffer) and look for any 4-byte piece of it.
  Bytes seen;
  Packet r;
  const std::uint8_t tlm = 1;
  ASSERT_TRUE(client_->transact(5, 12, &tlm, 1, 2.0, r));
  seen.insert(seen.end(), r.data, r.data + r.length);
  for (int id = 0; id < 256; ++id) {
    const std::uint8_t get[2] = {1, static_cast<std::uint8_t>(id)};
    ASSERT_TRUE(client_->transact(5, 11, get, 2, 2.0, r));
    seen.insert(seen.end(), r.data, r.data + r.length);
  }
  const std::uint8_t dump[3] = {1, 0, 0};
  ASSERT_TRUE(client_->transact(5, 13, dump, 3, 2.0, r));
  seen.insert(seen.end(), r.data, r.data + r.length);
  ASSERT_GT(seen.size(), 256U * 3U);
  std::size_t hits = 0;
  for (std::size_t k = 0; k + 4 <= key_.key.size(); ++k) {
    for (std::size_t i = 0; i + 4 <= seen.size(); ++i) {
      hits += std::equal(key_.key.begin() + static_cast<std::ptrdiff_t>(k), key_.key.begin() + static_cast<std::ptrdiff_t>(k + 4),
                         seen.begin() + static_cast<std::ptrdiff_t>(i)) ? 1U : 0U;
    }
  }
  EXPECT_EQ(hits, 0U);
  EXPECT_EQ(telemetry(adcs::dict::tlm::kKeyId), 1U);  // only the id is telemetered
}

}  // namespace

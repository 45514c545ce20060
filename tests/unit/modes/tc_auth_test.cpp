// Telecommand authentication: forged / bit-flipped commands, replays across resets with the
// counter in the parameter store over an EEPROM fake, re-keying, security-lost behaviour.
#include "modes/tc_auth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "tests/support/verify.hpp"
#include "tests/unit/modes/fake_eeprom.hpp"

namespace adcs::modes {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Tc {
  Bytes header;
  std::uint8_t port = 0;
  Bytes payload;  // body + trailer
  TcFrame frame() const {
    TcFrame f;
    f.header = header.data();
    f.header_len = header.size();
    f.port = port;
    f.payload = payload.data();
    f.payload_len = payload.size();
    return f;
  }
};

Tc make_tc(const std::uint8_t* key, std::uint8_t key_id, std::uint64_t seq, const Bytes& body,
           std::mt19937_64& rng) {
  Tc t;
  t.header = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), 0x0A, 0x25};
  t.port = static_cast<std::uint8_t>(8 + rng() % 20);
  t.payload = body;
  t.payload.resize(body.size() + kTrailerSize);
  TcAuthenticator::sign(key, key_id, seq, t.frame(), body.size(), t.payload.data() + body.size());
  return t;
}

Bytes random_bytes(std::mt19937_64& rng, std::size_t n) {
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

struct Node {
  explicit Node(fakes::FakeEeprom& e, const std::uint8_t* root) : store(e, adcs_record_specs(), kRecCount), auth(store, root) {
    init_status = store.init();
    auth.load();
  }
  ParamStore store;
  TcAuthenticator auth;
  Status init_status;
};

struct Keys {
  std::array<std::uint8_t, kKeySize> root{}, session{}, session2{};
  Keys() {
    for (std::size_t i = 0; i < kKeySize; ++i) {
      root[i] = static_cast<std::uint8_t>(0xA0 + i);
      session[i] = static_cast<std::uint8_t>(3 * i + 1);
      session2[i] = static_cast<std::uint8_t>(7 * i + 5);
    }
  }
};

Tc make_rekey(const Keys& k, std::uint64_t seq, std::uint8_t new_id, const std::uint8_t* new_key,
              std::uint64_t floor, std::mt19937_64& rng) {
  Bytes body(kRekeyBodySize);
  body[0] = new_id;
  for (unsigned i = 0; i < 8; ++i) body[1 + i] = static_cast<std::uint8_t>(floor >> (56U - 8U * i));
  TcAuthenticator::wrap_key(k.root.data(), seq, new_id, new_key, body.data() + 9);
  return make_tc(k.root.data(), kRootKeyId, seq, body, rng);
}

void provision(Node& n, const Keys& k, std::uint64_t seq, std::mt19937_64& rng) {
  const Tc r = make_rekey(k, seq, 1, k.session.data(), 0, rng);
  ASSERT_EQ(n.auth.rekey(r.frame()), AuthResult::Accepted);
}

TEST(TcAuth, NoKeyRefusesEverything) {
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(1);
  Node n(e, k.root.data());
  EXPECT_FALSE(n.auth.has_key());
  const Tc t = make_tc(k.session.data(), 1, 1, random_bytes(rng, 10), rng);
  std::size_t body = 99;
  EXPECT_EQ(n.auth.verify(t.frame(), body), AuthResult::NoKey);
  EXPECT_EQ(body, 0U);
  const Tc z = make_tc(std::array<std::uint8_t, kKeySize>{}.data(), 0, 1, random_bytes(rng, 10), rng);
  EXPECT_EQ(n.auth.verify(z.frame(), body), AuthResult::NoKey) << "the all-zero default key is no key";
}

TEST(TcAuth, ProvisionAcceptReplayWindow) {
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(2);
  Node n(e, k.root.data());
  provision(n, k, 1, rng);
  EXPECT_TRUE(n.auth.has_key());
  EXPECT_EQ(n.auth.key_id(), 1);
  std::uint8_t kb[kKeyRecSize];
  EXPECT_EQ(n.store.read_public(kRecKey, kb, sizeof kb), Status::Unsupported) << "key never in telemetry";
  const Bytes body = random_bytes(rng, 17);
  const Tc t = make_tc(k.session.data(), 1, 2, body, rng);
  std::size_t len = 0;
  EXPECT_EQ(n.auth.verify(t.frame(), len), AuthResult::Accepted);
  EXPECT_EQ(len, 17U);
  EXPECT_EQ(n.auth.verify(t.frame(), len), AuthResult::Replay);
  const std::uint64_t w = AuthConfig{}.window;
  const Tc far = make_tc(k.session.data(), 1, 2 + w + 1, body, rng);
  EXPECT_EQ(n.auth.verify(far.frame(), len), AuthResult::OutsideWindow);
  const Tc edge = make_tc(k.session.data(), 1, 2 + w, body, rng);
  EXPECT_EQ(n.auth.verify(edge.frame(), len), AuthResult::Accepted);
  const Tc older = make_tc(k.session.data(), 1, 3, body, rng);
  EXPECT_EQ(n.auth.verify(older.frame(), len), AuthResult::Replay);
  const Tc wrong_id = make_tc(k.session.data(), 2, 3 + w, body, rng);
  EXPECT_EQ(n.auth.verify(wrong_id.frame(), len), AuthResult::WrongKeyId);
  Tc shortf = t;
  shortf.payload.resize(kTrailerSize - 1);
  EXPECT_EQ(n.auth.verify(shortf.frame(), len), AuthResult::TooShort);
  // Survives a reset.
  Node m(e, k.root.data());
  EXPECT_EQ(m.auth.last_seq(), 2 + w);
  EXPECT_EQ(m.auth.verify(edge.frame(), len), AuthResult::Replay);
}

// Acceptance: forged or bit-flipped mutating telecommands are never accepted.
TEST(TcAuth, ForgedAndBitFlippedNeverAccepted) {
  const long n_total = adcs::test::scaled(10000L, 1000000L);
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(3);
  Node n(e, k.root.data());
  provision(n, k, 1, rng);
  std::uint64_t seq = 10;
  long accepted = 0, originals_ok = 0, originals = 0;
  Tc good = make_tc(k.session.data(), 1, seq, random_bytes(rng, 1 + rng() % 40), rng);
  for (long it = 0; it < n_total; ++it) {
    Tc bad = good;
    const int kind = static_cast<int>(it % 4);
    if (kind == 0 || kind == 1) {  // 1..3 bit flips anywhere in header, port, body, trailer
      const int flips = 1 + static_cast<int>(rng() % 3);
      for (int f = 0; f < flips; ++f) {
        const std::size_t total = bad.header.size() + 1 + bad.payload.size();
        const std::size_t pos = rng() % total;
        const auto bit = static_cast<std::uint8_t>(1U << (rng() % 8));
        if (pos < bad.header.size()) {
          bad.header[pos] ^= bit;
        } else if (pos == bad.header.size()) {
          bad.port ^= bit;
        } else {
          bad.payload[pos - bad.header.size() - 1] ^= bit;
        }
      }
      if (bad.header == good.header && bad.port == good.port && bad.payload == good.payload) continue;
    } else if (kind == 2) {  // random tag
      for (std::size_t i = 0; i < kTagSize; ++i) bad.payload[bad.payload.size() - kTagSize + i] = static_cast<std::uint8_t>(rng());
    } else {  // signed with a wrong key, fresh sequence number
      std::array<std::uint8_t, kKeySize> wrong = k.session;
      wrong[rng() % kKeySize] ^= static_cast<std::uint8_t>(1U << (rng() % 8));
      bad = make_tc(wrong.data(), 1, seq + 1 + rng() % 100, random_bytes(rng, 1 + rng() % 40), rng);
    }
    std::size_t len = 0;
    if (n.auth.verify(bad.frame(), len) == AuthResult::Accepted) ++accepted;
    if (it % 1000 == 999) {  // the test can fail: the genuine one still passes
      ++originals;
      if (n.auth.verify(good.frame(), len) == AuthResult::Accepted) ++originals_ok;
      seq += 1 + rng() % 5;
      good = make_tc(k.session.data(), 1, seq, random_bytes(rng, 1 + rng() % 40), rng);
    }
  }
  EXPECT_EQ(accepted, 0);
  EXPECT_EQ(originals_ok, originals);
  std::printf("forged/bit-flipped: %ld tried, %ld accepted; genuine %ld/%ld accepted\n", n_total, accepted,
              originals_ok, originals);
  adcs::test::report("F.tcauth.forged_accepted", static_cast<double>(accepted), "", "0", accepted == 0);
}

// Acceptance: replays of accepted commands, including across random resets (with power cuts
// during the counter write), are never accepted.
TEST(TcAuth, ReplaysRejectedAcrossResets) {
  const int commands = adcs::test::scaled(1000, 10000);
  const int resets = adcs::test::scaled(20, 100);
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(4);
  auto node = std::make_unique<Node>(e, k.root.data());
  provision(*node, k, 1, rng);
  std::vector<Tc> accepted_tcs;
  std::vector<int> reset_at;
  for (int r = 0; r < resets; ++r) reset_at.push_back(static_cast<int>(rng() % static_cast<unsigned>(commands)));
  std::sort(reset_at.begin(), reset_at.end());
  std::size_t next_reset = 0;
  std::uint64_t seq = 1;
  long replays = 0, replay_accepted = 0, cut_refused = 0;
  std::size_t len = 0;
  for (int c = 0; c < commands; ++c) {
    while (next_reset < reset_at.size() && reset_at[next_reset] == c) {
      ++next_reset;
      node.reset();
      e.revive();
      node = std::make_unique<Node>(e, k.root.data());
      ASSERT_TRUE(node->auth.has_key());
      for (int j = 0; j < 10 && !accepted_tcs.empty(); ++j) {  // replay burst after the reset
        ++replays;
        if (node->auth.verify(accepted_tcs[rng() % accepted_tcs.size()].frame(), len) == AuthResult::Accepted) {
          ++replay_accepted;
        }
      }
      if (rng() % 2 == 0) e.arm_cut(rng() % 3, rng() % 64);  // power fails during the next write
    }
    seq += 1 + rng() % 1000;
    Tc t = make_tc(k.session.data(), 1, seq, random_bytes(rng, 1 + rng() % 30), rng);
    const AuthResult r = node->auth.verify(t.frame(), len);
    if (r == AuthResult::PersistFailed) {  // refused, not executed; power is gone: reboot, resend
      ++cut_refused;
      node.reset();
      e.revive();
      node = std::make_unique<Node>(e, k.root.data());
      // The torn counter reads back old (resend accepted) or new (the same frame is now a
      // replay: the ground re-signs with the next sequence number). Never executed twice.
      const AuthResult again = node->auth.verify(t.frame(), len);
      if (again == AuthResult::Replay) {
        seq += 1;
        t = make_tc(k.session.data(), 1, seq, random_bytes(rng, 1 + rng() % 30), rng);
        ASSERT_EQ(node->auth.verify(t.frame(), len), AuthResult::Accepted);
      } else {
        ASSERT_EQ(again, AuthResult::Accepted);
      }
    } else {
      ASSERT_EQ(r, AuthResult::Accepted) << c;
    }
    accepted_tcs.push_back(t);
    ++replays;
    if (node->auth.verify(t.frame(), len) == AuthResult::Accepted) ++replay_accepted;
    ++replays;
    if (node->auth.verify(accepted_tcs[rng() % accepted_tcs.size()].frame(), len) == AuthResult::Accepted) {
      ++replay_accepted;
    }
  }
  EXPECT_EQ(replay_accepted, 0);
  std::printf("replays: %d commands, %d resets, %ld cut during the counter write, %ld replays, %ld accepted\n",
              commands, resets, cut_refused, replays, replay_accepted);
  adcs::test::report("F.tcauth.replays_accepted", static_cast<double>(replay_accepted), "", "0", replay_accepted == 0);
}

TEST(TcAuth, RekeyRules) {
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(5);
  Node n(e, k.root.data());
  provision(n, k, 5, rng);
  std::size_t len = 0;
  const Tc old_key_cmd = make_tc(k.session.data(), 1, 6, random_bytes(rng, 4), rng);
  // Re-key signed with the session key instead of the root key: refused.
  Bytes body(kRekeyBodySize, 0);
  body[0] = 2;
  const Tc by_session = make_tc(k.session.data(), 1, 7, body, rng);
  EXPECT_EQ(n.auth.rekey(by_session.frame()), AuthResult::WrongKeyId);
  const Tc r = make_rekey(k, 8, 2, k.session2.data(), 0, rng);
  EXPECT_EQ(n.auth.rekey(r.frame()), AuthResult::Accepted);
  EXPECT_EQ(n.auth.rekey(r.frame()), AuthResult::Replay);
  EXPECT_EQ(n.auth.key_id(), 2);
  EXPECT_EQ(n.auth.verify(old_key_cmd.frame(), len), AuthResult::WrongKeyId);
  const Tc forged_old = make_tc(k.session.data(), 2, 9, random_bytes(rng, 4), rng);
  EXPECT_EQ(n.auth.verify(forged_old.frame(), len), AuthResult::BadTag);
  const Tc new_cmd = make_tc(k.session2.data(), 2, 9, random_bytes(rng, 4), rng);
  EXPECT_EQ(n.auth.verify(new_cmd.frame(), len), AuthResult::Accepted);
  const Tc bad_id = make_rekey(k, 10, kRootKeyId, k.session.data(), 0, rng);
  EXPECT_EQ(n.auth.rekey(bad_id.frame()), AuthResult::BadRekey);
  // No root key provisioned: re-keying impossible.
  fakes::FakeEeprom e2;
  Node m(e2, std::array<std::uint8_t, kKeySize>{}.data());
  EXPECT_EQ(m.auth.rekey(r.frame()), AuthResult::BadRekey);
}

TEST(TcAuth, SecurityLostRefusesUntilRekeyed) {
  fakes::FakeEeprom e;
  Keys k;
  std::mt19937_64 rng(6);
  std::vector<Tc> old;
  std::size_t len = 0;
  {
    Node n(e, k.root.data());
    provision(n, k, 1, rng);
    for (std::uint64_t s = 2; s < 12; ++s) {
      old.push_back(make_tc(k.session.data(), 1, s, random_bytes(rng, 5), rng));
      ASSERT_EQ(n.auth.verify(old.back().frame(), len), AuthResult::Accepted);
    }
    for (std::size_t c = 0; c < kCopies; ++c) e.flip(n.store.copy_offset(kRecReplay, c) + 11, 5);
  }
  Node n(e, k.root.data());
  EXPECT_TRUE(n.store.security_lost());
  const Tc next = make_tc(k.session.data(), 1, 100, random_bytes(rng, 5), rng);
  EXPECT_EQ(n.auth.verify(next.frame(), len), AuthResult::SecurityLost);
  for (const Tc& t : old) EXPECT_EQ(n.auth.verify(t.frame(), len), AuthResult::SecurityLost);
  // Re-key with a floor above every sequence number the ground ever used.
  const Tc r = make_rekey(k, 50, 3, k.session2.data(), 1000, rng);
  ASSERT_EQ(n.auth.rekey(r.frame()), AuthResult::Accepted);
  EXPECT_FALSE(n.store.security_lost());
  EXPECT_EQ(n.auth.last_seq(), 1000U);
  const Tc fresh = make_tc(k.session2.data(), 3, 1001, random_bytes(rng, 5), rng);
  EXPECT_EQ(n.auth.verify(fresh.frame(), len), AuthResult::Accepted);
  const Tc below = make_tc(k.session2.data(), 3, 999, random_bytes(rng, 5), rng);
  EXPECT_EQ(n.auth.verify(below.frame(), len), AuthResult::Replay);
}

}  // namespace
}  // namespace adcs::modes

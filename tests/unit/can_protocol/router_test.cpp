// Router, sockets and the standard services end to end: a "ground" node and an "adcs" node,
// each a Router on a CanInterface, joined by FakeCan queues, in both CSP versions.
#include <gtest/gtest.h>

#include <cstring>

#include "can_protocol/byte_order.hpp"
#include "can_protocol/can_interface.hpp"
#include "can_protocol/crc32c.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "fake_can.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

class FakeSystem final : public SystemControl {
 public:
  void request_reboot() override { ++reboots; }
  void request_shutdown() override { ++shutdowns; }
  std::uint32_t memfree_bytes() const override { return 12345u; }
  std::uint32_t buffers_free() const override { return 7u; }
  std::size_t task_list(char* out, std::size_t cap) const override {
    const char* s = "ctrl 1\nest 2\n";
    const std::size_t n = std::strlen(s) < cap ? std::strlen(s) : cap;
    std::memcpy(out, s, n);
    return n;
  }
  int reboots = 0;
  int shutdowns = 0;
};

constexpr std::uint16_t kAdcs = 4;
constexpr std::uint16_t kGround = 10;

struct Node {
  Node(Version v, std::uint16_t addr, Services* svc, const SecurityConfig& sec)
      : iface(can, CanInterfaceConfig{v, addr, false, kDefaultReassemblyTimeout_us, {}}),
        router(RouterConfig{v, addr, sec, true, 10000000u}, iface.sink(), svc) {}
  test::FakeCan can;
  CanInterface iface;
  Router router;
};

class Link : public ::testing::TestWithParam<Version> {
 protected:
  Link()
      : services(IdentInfo{"adcs2", "ADCS-M4F", "v0.1.0", "Dec 13 2026", "23:59:59",
                           0x000100u, 0xC0FFEE01u},
                 sys),
        adcs(GetParam(), kAdcs, &services, SecurityConfig{&key, false}),
        ground(GetParam(), kGround, nullptr, SecurityConfig{&key, false}) {}

  // Deliver everything ground sent to adcs and route it; then the reverse direction.
  void exchange(std::uint64_t now_us) {
    test::pump(ground.can, adcs.can);
    Packet p;
    while (adcs.iface.poll(now_us, p) == Status::Ok) {
      (void)adcs.router.input(p, now_us, adcs.iface.counters());
    }
    test::pump(adcs.can, ground.can);
  }
  // Next packet arriving at ground, after trailer checks; false if none.
  bool ground_receive(Packet& p, std::uint64_t now_us) {
    while (ground.iface.poll(now_us, p) == Status::Ok) {
      if (ok(check_trailers(p, GetParam(), SecurityConfig{&key, false},
                            ground.iface.counters()))) {
        return true;
      }
    }
    return false;
  }
  Packet request(std::uint8_t dport, std::uint8_t flg = 0) {
    Packet p;
    p.id = CspId{2, kGround, kAdcs, dport, 33, flg};
    return p;
  }

  HmacKey key = hmac_key_from_passphrase(reinterpret_cast<const std::uint8_t*>("k"), 1);
  FakeSystem sys;
  Services services;
  Node adcs;
  Node ground;
};

TEST_P(Link, PingEchoesPayloadWithSwappedHeader) {
  Packet p = request(port::kPing);
  std::memcpy(p.data, "hello adcs, ping!", 17);
  p.length = 17;
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  exchange(1000);
  Packet r;
  ASSERT_TRUE(ground_receive(r, 1000));
  EXPECT_EQ(r.length, 17u);
  EXPECT_EQ(std::memcmp(r.data, "hello adcs, ping!", 17), 0);
  EXPECT_EQ(r.id.src, kAdcs);
  EXPECT_EQ(r.id.dst, kGround);
  EXPECT_EQ(r.id.sport, port::kPing);
  EXPECT_EQ(r.id.dport, 33u);
  EXPECT_EQ(adcs.router.counters().served, 1u);
}

TEST_P(Link, UptimeBufFreeMemfreeAreBigEndian32) {
  struct Case {
    std::uint8_t port;
    std::uint32_t expect;
  };
  const Case cases[] = {{port::kUptime, 3723u}, {port::kBufFree, 7u}, {port::kMemfree, 12345u}};
  for (const Case& c : cases) {
    Packet p = request(c.port);
    ASSERT_EQ(ground.router.sendto(p), Status::Ok);
    exchange(3723000000ull + 999999u);  // 3723.999999 s since boot -> 3723
    Packet r;
    ASSERT_TRUE(ground_receive(r, 0));
    ASSERT_EQ(r.length, 4u);
    EXPECT_EQ(load_be32(r.data), c.expect) << int(c.port);
  }
}

TEST_P(Link, CrcAndHmacRequestsGetProtectedReplies) {
  Packet p = request(port::kPing, flags::kCrc32 | flags::kHmac);
  std::memcpy(p.data, "abc", 3);
  p.length = 3;
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  EXPECT_EQ(p.length, 3u + 4u + 4u);  // HMAC tag then CRC32 on the wire
  exchange(0);
  Packet r;
  ASSERT_TRUE(ground_receive(r, 0));
  EXPECT_EQ(r.length, 3u);
  EXPECT_EQ(r.id.flags, flags::kCrc32 | flags::kHmac);
  EXPECT_EQ(adcs.iface.counters().crc_errors + adcs.iface.counters().hmac_errors, 0u);
}

TEST_P(Link, WrongHmacKeyIsRejectedAndCounted) {
  HmacKey other{};
  other.bytes[0] = 1;
  Packet p = request(port::kPing, flags::kHmac);
  p.length = 5;
  p.id.src = kGround;
  ASSERT_EQ(apply_trailers(p, GetParam(), SecurityConfig{&other, false}), Status::Ok);
  ASSERT_EQ(ground.iface.transmit(p, kNoVia), Status::Ok);
  exchange(0);
  EXPECT_EQ(adcs.iface.counters().hmac_errors, 1u);
  EXPECT_EQ(adcs.router.counters().rejected, 1u);
  EXPECT_EQ(adcs.router.counters().served, 0u);
}

TEST_P(Link, CorruptCrcIsRejectedAndCounted) {
  Packet p = request(port::kPing, flags::kCrc32);
  p.length = 9;
  p.id.src = kGround;
  ASSERT_EQ(crc32_append(p), Status::Ok);
  p.data[2] ^= 0x40;
  ASSERT_EQ(ground.iface.transmit(p, kNoVia), Status::Ok);
  exchange(0);
  EXPECT_EQ(adcs.iface.counters().crc_errors, 1u);
  EXPECT_EQ(adcs.router.counters().served, 0u);
}

TEST_P(Link, RebootAndShutdownNeedTheExactMagicWords) {
  const std::uint32_t words[] = {0x80078006u, kRebootMagic, kShutdownMagic, 0u};
  for (std::uint32_t w : words) {
    Packet p = request(port::kReboot);
    store_be32(p.data, w);
    p.length = 4;
    ASSERT_EQ(ground.router.sendto(p), Status::Ok);
    exchange(0);
  }
  Packet shortp = request(port::kReboot);
  shortp.data[0] = 0x80;
  shortp.length = 1;
  ASSERT_EQ(ground.router.sendto(shortp), Status::Ok);
  exchange(0);
  EXPECT_EQ(sys.reboots, 1);
  EXPECT_EQ(sys.shutdowns, 1);
  Packet r;
  EXPECT_FALSE(ground_receive(r, 0));  // reboot never replies
}

TEST_P(Link, CmpIdentMatchesLibcspLayoutAndExtensionAddsVersionAndHash) {
  Packet p = request(port::kCmp);
  p.data[0] = kCmpRequest;
  p.data[1] = kCmpIdent;
  p.length = static_cast<std::uint16_t>(kCmpIdentSize);  // libcsp sends the full struct
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  exchange(0);
  Packet r;
  ASSERT_TRUE(ground_receive(r, 0));
  ASSERT_EQ(r.length, 93u);
  EXPECT_EQ(r.data[0], 0xFF);
  EXPECT_EQ(r.data[1], 1);
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 2), "adcs2");
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 22), "ADCS-M4F");
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 52), "v0.1.0");
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 72), "Dec 13 2026");
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 84), "23:59:59");

  Packet q = request(port::kCmp);
  q.data[0] = kCmpRequest;
  q.data[1] = kCmpIdentExt;
  q.length = 2;
  ASSERT_EQ(ground.router.sendto(q), Status::Ok);
  exchange(0);
  ASSERT_TRUE(ground_receive(r, 0));
  ASSERT_EQ(r.length, 101u);
  EXPECT_EQ(load_be32(r.data + 93), 0x000100u);
  EXPECT_EQ(load_be32(r.data + 97), 0xC0FFEE01u);

  Packet bad = request(port::kCmp);
  bad.data[0] = kCmpReply;  // not a request
  bad.data[1] = kCmpIdent;
  bad.length = 2;
  ASSERT_EQ(ground.router.sendto(bad), Status::Ok);
  exchange(0);
  EXPECT_FALSE(ground_receive(r, 0));
}

TEST_P(Link, CmpIfStatsReportsInterfaceCountersBigEndian) {
  services.set_interface("CAN", &adcs.iface.counters());
  Packet ping = request(port::kPing);
  ping.length = 20;
  ASSERT_EQ(ground.router.sendto(ping), Status::Ok);
  exchange(0);
  Packet r;
  ASSERT_TRUE(ground_receive(r, 0));
  Packet p = request(port::kCmp);
  p.data[0] = kCmpRequest;
  p.data[1] = kCmpIfStats;
  std::memcpy(p.data + 2, "CAN", 4);
  p.length = static_cast<std::uint16_t>(kCmpIfStatsSize);
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  exchange(0);
  ASSERT_TRUE(ground_receive(r, 0));
  ASSERT_EQ(r.length, 53u);
  EXPECT_EQ(r.data[1], kCmpIfStats);
  EXPECT_STREQ(reinterpret_cast<const char*>(r.data + 2), "CAN");
  EXPECT_EQ(load_be32(r.data + 13), 1u);       // tx: the ping reply
  EXPECT_EQ(load_be32(r.data + 17), 2u);       // rx: ping + if_stats request
  EXPECT_EQ(load_be32(r.data + 13 + 28), 20u);  // txbytes
  EXPECT_EQ(load_be32(r.data + 13 + 32), 20u + 53u);  // rxbytes
  std::memcpy(p.data + 2, "I2C", 4);  // unknown interface: no reply
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  exchange(0);
  EXPECT_FALSE(ground_receive(r, 0));
}

TEST_P(Link, EveryLengthWithHmacAndCrcEndToEnd) {
  Socket s;
  ASSERT_EQ(adcs.router.bind(30, s), Status::Ok);
  const std::uint16_t max_len = static_cast<std::uint16_t>(kMtu - 8u);  // tag + CRC
  for (std::uint16_t len = 0; len <= max_len; ++len) {
    Packet p = test::make_packet(len, static_cast<std::uint8_t>(len));
    p.id = request(30, flags::kCrc32 | flags::kHmac).id;
    const Packet sent = p;
    ASSERT_EQ(ground.router.sendto(p), Status::Ok) << len;
    exchange(0);
    Packet got;
    ASSERT_TRUE(s.recv(got)) << len;
    ASSERT_TRUE(test::same_payload(got, sent)) << len;
  }
  Packet too_long = test::make_packet(static_cast<std::uint16_t>(max_len + 1));
  too_long.id = request(30, flags::kCrc32 | flags::kHmac).id;
  EXPECT_EQ(ground.router.sendto(too_long), Status::NoResource);
  EXPECT_EQ(adcs.iface.counters().crc_errors + adcs.iface.counters().hmac_errors, 0u);
  EXPECT_EQ(adcs.router.counters().delivered, max_len + 1u);
}

TEST_P(Link, PsNeedsTheSanityByte) {
  Packet p = request(port::kPs);
  p.data[0] = kPsRequestByte;
  p.length = 1;
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  exchange(0);
  Packet r;
  ASSERT_TRUE(ground_receive(r, 0));
  EXPECT_EQ(r.length, 13u);
  Packet q = request(port::kPs);
  q.data[0] = 0x54;
  q.length = 1;
  ASSERT_EQ(ground.router.sendto(q), Status::Ok);
  exchange(0);
  EXPECT_FALSE(ground_receive(r, 0));
}

TEST_P(Link, ConnectionLessSocketReceivesOnItsPort) {
  Socket s(sockopt::kConnLess);
  ASSERT_EQ(adcs.router.bind(20, s), Status::Ok);
  EXPECT_EQ(adcs.router.bind(20, s), Status::Busy);
  Packet p = request(20);
  p.length = 200;
  for (int i = 0; i < 200; ++i) p.data[i] = static_cast<std::uint8_t>(i);
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  Packet p2 = request(21);  // nothing bound, no service: counted
  ASSERT_EQ(ground.router.sendto(p2), Status::Ok);
  exchange(0);
  Packet got;
  ASSERT_TRUE(s.recv(got));
  EXPECT_EQ(got.length, 200u);
  EXPECT_EQ(got.data[199], 199);
  EXPECT_FALSE(s.recv(got));
  EXPECT_EQ(adcs.router.counters().no_port, 1u);
  // A bound socket takes precedence over the built-in service on the same port.
  Socket ping_sock;
  ASSERT_EQ(adcs.router.bind(port::kPing, ping_sock), Status::Ok);
  Packet p3 = request(port::kPing);
  ASSERT_EQ(ground.router.sendto(p3), Status::Ok);
  exchange(0);
  EXPECT_TRUE(ping_sock.recv(got));
  EXPECT_FALSE(ground_receive(got, 0));
}

TEST_P(Link, QueueOverflowIsCountedNotFatal) {
  Socket s;
  ASSERT_EQ(adcs.router.bind(20, s), Status::Ok);
  for (std::size_t i = 0; i < kSocketDepth + 2; ++i) {
    Packet p = request(20);
    ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  }
  exchange(0);
  EXPECT_EQ(s.queue().size(), kSocketDepth);
  EXPECT_EQ(adcs.router.counters().queue_full, 2u);
}

TEST_P(Link, ConnectionOrientedSessionBothWays) {
  Socket listener(sockopt::kNone);
  ASSERT_EQ(adcs.router.bind(15, listener), Status::Ok);
  Connection* out = ground.router.connect(kAdcs, 15, 1, 0, 0);
  ASSERT_NE(out, nullptr);
  EXPECT_GE(out->local_port, kFirstEphemeralPort);
  Packet p;
  p.length = 30;
  p.data[0] = 0x42;
  ASSERT_EQ(ground.router.send(*out, p, 0), Status::Ok);
  exchange(0);
  Connection* in = adcs.router.accept(listener);
  ASSERT_NE(in, nullptr);
  EXPECT_EQ(adcs.router.accept(listener), nullptr);
  EXPECT_EQ(in->peer, kGround);
  EXPECT_EQ(in->peer_port, out->local_port);
  Packet got;
  ASSERT_TRUE(in->recv(got));
  EXPECT_EQ(got.data[0], 0x42);
  // Second packet of the same session goes to the same connection, not a new one.
  ASSERT_EQ(ground.router.send(*out, p, 0), Status::Ok);
  exchange(0);
  EXPECT_TRUE(in->recv(got));
  EXPECT_EQ(adcs.router.accept(listener), nullptr);
  // Reply travels back to the ground connection.
  Packet reply;
  reply.length = 2;
  reply.data[0] = 0x99;
  ASSERT_EQ(adcs.router.send(*in, reply, 0), Status::Ok);
  test::pump(adcs.can, ground.can);
  Packet r;
  ASSERT_EQ(ground.iface.poll(0, r), Status::Ok);
  ASSERT_EQ(ground.router.input(r, 0, ground.iface.counters()), Status::Ok);
  ASSERT_TRUE(out->recv(got));
  EXPECT_EQ(got.data[0], 0x99);
  // Idle timeout closes both ends.
  adcs.router.tick(20000001u);
  ground.router.tick(20000001u);
  EXPECT_FALSE(in->open);
  EXPECT_EQ(adcs.router.free_connections(), kMaxConns);
  EXPECT_EQ(adcs.router.counters().conn_timeouts, 1u);
}

TEST_P(Link, ConnectionTableExhaustionIsBoundedAndCounted) {
  Socket listener(sockopt::kNone);
  ASSERT_EQ(adcs.router.bind(15, listener), Status::Ok);
  for (std::size_t i = 0; i < kMaxConns + 2; ++i) {
    Packet p = request(15);
    p.id.sport = static_cast<std::uint8_t>(40 + i);
    ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  }
  exchange(0);
  EXPECT_EQ(adcs.router.free_connections(), 0u);
  EXPECT_EQ(adcs.router.counters().conn_table_full, 2u);
}

TEST_P(Link, RequiredCrcSocketOptionRejectsPlainPackets) {
  Socket s(sockopt::kConnLess | sockopt::kCrc32Required);
  ASSERT_EQ(adcs.router.bind(22, s), Status::Ok);
  Packet a = request(22);
  ASSERT_EQ(ground.router.sendto(a), Status::Ok);
  Packet b = request(22, flags::kCrc32);
  ASSERT_EQ(ground.router.sendto(b), Status::Ok);
  exchange(0);
  Packet got;
  EXPECT_TRUE(s.recv(got));
  EXPECT_FALSE(s.recv(got));
  EXPECT_EQ(adcs.router.counters().rejected, 1u);
}

TEST_P(Link, PacketsForOtherNodesAreFilteredOrCounted) {
  Packet p = request(port::kPing);
  p.id.dst = 7;  // neither us nor broadcast: the CAN filter drops it
  ASSERT_EQ(ground.router.sendto(p), Status::Ok);
  Packet b = request(port::kPing);
  b.id.dst = max_address(GetParam());  // broadcast ping is answered
  ASSERT_EQ(ground.router.sendto(b), Status::Ok);
  exchange(0);
  Packet r;
  EXPECT_TRUE(ground_receive(r, 0));
  EXPECT_EQ(adcs.router.counters().served, 1u);
}

INSTANTIATE_TEST_SUITE_P(Csp, Link, ::testing::Values(Version::V1, Version::V2));

}  // namespace
}  // namespace adcs::csp

// libFuzzer harness "decoders": everything that decodes bytes a ground station or another
// node can send us. Today that is the Router's input path (trailer checks CRC32/HMAC,
// connection table, sockets, the standard services CMP/ping/ps/memfree/reboot/buf_free/
// uptime). The dictionary decoders (telecommand/telemetry, dictionary/) plug in at
// decode_dictionary() in fuzz_dictionary_slot.cpp.
//
// Input: byte 0: bit 0 version, bit 1 HMAC key configured, bit 2 payloads also go through
// the dictionary slot, bit 3 HMAC covers the header, bit 4 port 10 requires CRC32; then records: header (4 / 6 bytes, BE), length byte (0..255,
// plus bit from the next byte for 256), payload, time step byte (x 65536 us, so connection
// idle timeouts happen). Properties: no sanitizer report; every reply the router sends has
// length <= kMtu and a header that fits; counters never run backwards.
#include <cstring>

#include "can_protocol/csp_header.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "tests/fuzz/fuzz_dictionary_slot.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;

class System final : public SystemControl {
 public:
  void request_reboot() override {}
  void request_shutdown() override {}
  std::uint32_t memfree_bytes() const override { return 4096u; }
  std::uint32_t buffers_free() const override { return 3u; }
  std::size_t task_list(char* out, std::size_t cap) const override {
    const char text[] = "ctrl 1\nest 2\ncsp 3\n";
    const std::size_t n = sizeof text - 1 < cap ? sizeof text - 1 : cap;
    std::memcpy(out, text, n);
    return n;
  }
};

struct Sent {
  std::uint32_t count = 0;
  Version v = Version::V2;
};

Status record(void* ctx, const Packet& p, std::uint16_t /*via*/) {
  auto& s = *static_cast<Sent*>(ctx);
  FUZZ_CHECK(p.length <= kMtu);
  FUZZ_CHECK(header_fits(p.id, s.v));
  ++s.count;
  return Status::Ok;
}

constexpr std::uint16_t kOwnAddr = 4;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const std::uint8_t mode = in.u8();
  const Version v = (mode & 1u) != 0u ? Version::V2 : Version::V1;
  static const HmacKey key = [] {
    const std::uint8_t pass[] = {'f', 'u', 'z', 'z'};
    return hmac_key_from_passphrase(pass, sizeof pass);
  }();
  System sys;
  Services services(IdentInfo{"adcs2", "ADCS-M4F", "v0.1.0", "Dec 13 2026", "23:59:59", 1u, 2u},
                    sys);
  IfCounters ifc;
  services.set_interface("CAN", &ifc);
  Sent sent;
  sent.v = v;
  const SecurityConfig sec{(mode & 2u) != 0u ? &key : nullptr, (mode & 8u) != 0u};
  Router router(RouterConfig{v, kOwnAddr, sec, true, 1000000u}, PacketSink{&record, &sent},
                &services);
  Socket connless((mode & 16u) != 0u ? (sockopt::kConnLess | sockopt::kCrc32Required)
                                      : sockopt::kConnLess);  // port 10
  Socket conn_oriented(sockopt::kNone);
  FUZZ_CHECK(router.bind(10, connless) == Status::Ok);
  FUZZ_CHECK(router.bind(11, conn_oriented) == Status::Ok);
  std::uint64_t now_us = 0;
  for (std::size_t rec = 0; rec < 64 && !in.empty(); ++rec) {
    std::uint8_t hdr[6]{};
    in.bytes(hdr, header_size(v));
    Packet p;
    p.id = read_header(hdr, v);
    const std::uint8_t len8 = in.u8();
    p.length = static_cast<std::uint16_t>(len8 == 255u && (in.u8() & 1u) ? kMtu : len8);
    in.bytes(p.data, p.length);
    now_us += static_cast<std::uint64_t>(in.u8()) * 65536u;
    if ((mode & 4u) != 0u) {
      fuzz::decode_dictionary(p.data, p.length);
    }
    const RouterCounters before = router.counters();
    (void)router.input(p, now_us, ifc);
    const RouterCounters& after = router.counters();
    FUZZ_CHECK(after.delivered >= before.delivered && after.served >= before.served);
    Packet got;
    while (connless.recv(got)) {
      FUZZ_CHECK(got.length <= kMtu);
    }
    for (Connection* c = router.accept(conn_oriented); c != nullptr;
         c = router.accept(conn_oriented)) {
      while (c->recv(got)) {
        FUZZ_CHECK(got.length <= kMtu);
      }
      if ((rec & 1u) != 0u) {
        Packet echo = got;
        (void)router.send(*c, echo, now_us);
      }
    }
    router.tick(now_us);
  }
  return 0;
}

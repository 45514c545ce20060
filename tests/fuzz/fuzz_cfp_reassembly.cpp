// libFuzzer harness: CFP v1 / CFP2 reassembly from an arbitrary frame sequence.
// Input: byte 0 selects the version (bit 0) ; then records of 14 bytes:
//   id (BE32, masked to 29 bits) | dlc byte (low nibble used: 0..15, > 8 must be refused)
//   | data[8] | time step (now += step * 8192 us, so the 1 s reassembly timeout is reached).
// Properties checked on every frame:
//   * DLC > 8 is refused with OutOfRange and never delivers;
//   * a delivered packet has length <= kMtu and a header that fits its version;
//   * a delivered packet re-encodes (cfp1/cfp2::encode) and a fresh reassembler delivers
//     exactly the same packet from those frames (round trip);
//   * the pool never reports more free slots than it has; rx_frames counts every push;
//   * after tick past the timeout, the pool is empty again.
#include <cstring>

#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_config.hpp"
#include "can_protocol/csp_header.hpp"
#include "can_protocol/reassembler.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;

constexpr std::uint64_t kTimeout_us = 1000000u;
constexpr std::size_t kRecordSize = 14;

bool same_packet(const Packet& a, const Packet& b) {
  return a.length == b.length && a.id.prio == b.id.prio && a.id.src == b.id.src &&
         a.id.dst == b.id.dst && a.id.dport == b.id.dport && a.id.sport == b.id.sport &&
         a.id.flags == b.id.flags && std::memcmp(a.data, b.data, a.length) == 0;
}

void check_round_trip(Version v, const Packet& p, std::uint32_t can_id) {
  hal::CanFrame frames[kMaxFramesPerPacket];
  std::size_t n = 0;
  const Status s = v == Version::V1
                       ? cfp1::encode(p, static_cast<std::uint8_t>(cfp1::dst(can_id)),
                                      static_cast<std::uint16_t>(cfp1::ident(can_id)), frames,
                                      kMaxFramesPerPacket, n)
                       : cfp2::encode(p, static_cast<std::uint16_t>(cfp2::sender(can_id)),
                                      static_cast<std::uint8_t>(cfp2::sc(can_id)), frames,
                                      kMaxFramesPerPacket, n);
  FUZZ_CHECK(s == Status::Ok);
  IfCounters c;
  Reassembler<1> r(v, c, kTimeout_us);
  Packet out;
  for (std::size_t k = 0; k < n; ++k) {
    const Status ps = r.push(frames[k], 0, out);
    FUZZ_CHECK(ps == (k + 1 == n ? Status::Ok : Status::NotReady));
  }
  FUZZ_CHECK(same_packet(p, out));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const Version v = (in.u8() & 1u) != 0u ? Version::V2 : Version::V1;
  IfCounters c;
  Reassembler<kRxSlots> r(v, c, kTimeout_us);
  std::uint64_t now_us = 0;
  std::uint32_t pushed = 0;
  for (std::size_t rec = 0; rec < 4096 && !in.empty(); ++rec) {
    hal::CanFrame f;
    f.id = in.u32() & 0x1FFFFFFFu;
    f.dlc = static_cast<std::uint8_t>(in.u8() & 0x0Fu);
    in.bytes(f.data, sizeof f.data);
    now_us += static_cast<std::uint64_t>(in.u8()) * 8192u;
    Packet out;
    const Status s = r.push(f, now_us, out);
    ++pushed;
    FUZZ_CHECK(c.rx_frames == pushed);
    FUZZ_CHECK(r.free_slots() <= kRxSlots);
    if (f.dlc > 8u) {
      FUZZ_CHECK(s == Status::OutOfRange);
    }
    if (s == Status::Ok) {
      FUZZ_CHECK(out.length <= kMtu);
      FUZZ_CHECK(header_fits(out.id, v));
      check_round_trip(v, out, f.id);
    }
  }
  (void)r.expire(now_us + kTimeout_us + 1u);
  FUZZ_CHECK(r.free_slots() == kRxSlots);
  static_assert(kRecordSize == 4 + 1 + 8 + 1, "record layout");
  return 0;
}

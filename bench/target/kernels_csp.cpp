// CSP-over-CAN kernels for the target benchmark (both boards, integer only): fragment a
// 256-byte packet into 33 frames and reassemble it, CFP v1 and CFP2 (host twin:
// bench/host/bench_csp.cpp).
#include "bench/target/kernels.hpp"
#include "can_protocol/cfp.hpp"
#include "can_protocol/reassembler.hpp"

namespace adcs::bench {
namespace {

using namespace adcs::csp;

struct CspCtx {
  explicit CspCtx(Version v) : version(v), rx(v, counters) {
    p.id = CspId{2, 10, 4, 10, 20, 0};
    p.length = kMtu;
    std::uint32_t x = 0x12345678u;
    for (auto& b : p.data) {
      x = x * 1664525u + 1013904223u;  // Numerical Recipes LCG, as on the host
      b = static_cast<std::uint8_t>(x >> 24);
    }
  }
  Version version;
  IfCounters counters{};
  Reassembler<4> rx;
  Packet p{};
  Packet out{};
  hal::CanFrame frames[kMaxFramesPerPacket]{};
  std::uint16_t counter = 0;
  std::uint32_t failures = 0;
};
CspCtx g_v1(Version::V1);
CspCtx g_v2(Version::V2);

void encode_reassemble_256(void* c) {
  auto& x = *static_cast<CspCtx*>(c);
  std::size_t n = 0;
  const Status s = x.version == Version::V1
                       ? cfp1::encode(x.p, 4, x.counter, x.frames, kMaxFramesPerPacket, n)
                       : cfp2::encode(x.p, 10, static_cast<std::uint8_t>(x.counter), x.frames,
                                      kMaxFramesPerPacket, n);
  ++x.counter;
  Status last = s;
  for (std::size_t k = 0; k < n; ++k) {
    last = x.rx.push(x.frames[k], 0, x.out);
  }
  x.failures += last == Status::Ok ? 0u : 1u;
  do_not_optimize(x.out);
}

}  // namespace

void run_csp_kernels(TargetBench& b) {
  b.run({"csp_v1_encode_reassemble_256", &encode_reassemble_256, &g_v1, 20});
  b.run({"csp_v2_encode_reassemble_256", &encode_reassemble_256, &g_v2, 20});
}

}  // namespace adcs::bench

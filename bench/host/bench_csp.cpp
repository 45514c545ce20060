// Host benchmarks of the CSP-over-CAN core: fragment a 256-byte packet (33 frames) and
// reassemble it, CFP v1 and CFP2; the same kernel is counted in instructions on both boards
// by bench/target/kernels_csp.cpp. Payload: fixed pseudo-random bytes.
#include <benchmark/benchmark.h>

#include "can_protocol/cfp.hpp"
#include "can_protocol/reassembler.hpp"

namespace {

using namespace adcs;
using namespace adcs::csp;

Packet packet_256() {
  Packet p;
  p.id = CspId{2, 10, 4, 10, 20, 0};
  p.length = kMtu;
  std::uint32_t x = 0x12345678u;
  for (auto& b : p.data) {
    x = x * 1664525u + 1013904223u;  // Numerical Recipes LCG
    b = static_cast<std::uint8_t>(x >> 24);
  }
  return p;
}

template <Version V>
void BM_CspEncodeReassemble256(benchmark::State& state) {
  const Packet p = packet_256();
  IfCounters c;
  Reassembler<4> r(V, c);
  hal::CanFrame frames[kMaxFramesPerPacket];
  Packet out;
  std::uint16_t counter = 0;
  for (auto _ : state) {
    std::size_t n = 0;
    const Status s = V == Version::V1
                         ? cfp1::encode(p, 4, counter, frames, kMaxFramesPerPacket, n)
                         : cfp2::encode(p, 10, static_cast<std::uint8_t>(counter), frames,
                                        kMaxFramesPerPacket, n);
    ++counter;
    Status last = s;
    for (std::size_t k = 0; k < n; ++k) {
      last = r.push(frames[k], 0, out);
    }
    if (last != Status::Ok) {
      state.SkipWithError("packet not reassembled");
      return;
    }
    benchmark::DoNotOptimize(out.data[255]);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 256);
}
BENCHMARK_TEMPLATE(BM_CspEncodeReassemble256, Version::V1);
BENCHMARK_TEMPLATE(BM_CspEncodeReassemble256, Version::V2);

template <Version V>
void BM_CspEncode256(benchmark::State& state) {
  const Packet p = packet_256();
  hal::CanFrame frames[kMaxFramesPerPacket];
  for (auto _ : state) {
    std::size_t n = 0;
    const Status s = V == Version::V1 ? cfp1::encode(p, 4, 1, frames, kMaxFramesPerPacket, n)
                                      : cfp2::encode(p, 10, 1, frames, kMaxFramesPerPacket, n);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(frames[32].data[0]);
  }
}
BENCHMARK_TEMPLATE(BM_CspEncode256, Version::V1);
BENCHMARK_TEMPLATE(BM_CspEncode256, Version::V2);

}  // namespace

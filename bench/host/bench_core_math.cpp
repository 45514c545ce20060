// Host benchmarks (Google Benchmark) of the core math kernels; the same kernels are counted
// in instructions on the boards by bench/target/.
#include <benchmark/benchmark.h>

#include "common/fixed/q_format.hpp"
#include "common/math/quaternion.hpp"

namespace {

using namespace adcs::math;

void BM_QuatCompose(benchmark::State& state) {
  Quatf a = normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F));
  const Quatf b = normalized(Quatf(0.5F, -0.5F, 0.4F, 0.1F));
  for (auto _ : state) {
    a = compose(b, a);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_QuatCompose);

void BM_QuatRotate(benchmark::State& state) {
  const Quatf a = normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F));
  Vec3f v(0.3F, -1.2F, 2.5F);
  for (auto _ : state) {
    benchmark::DoNotOptimize(v = rotate(a, v));
  }
}
BENCHMARK(BM_QuatRotate);

void BM_QuatToDcm(benchmark::State& state) {
  const Quatf a = normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F));
  for (auto _ : state) {
    benchmark::DoNotOptimize(to_dcm(a));
  }
}
BENCHMARK(BM_QuatToDcm);

void BM_QuatFromDcm(benchmark::State& state) {
  const Mat3f m = to_dcm(normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(from_dcm(m));
  }
}
BENCHMARK(BM_QuatFromDcm);

void BM_QuatToEuler123(benchmark::State& state) {
  const Quatf a = normalized(Quatf(0.9F, 0.1F, -0.3F, 0.2F));
  for (auto _ : state) {
    benchmark::DoNotOptimize(to_euler123(a));
  }
}
BENCHMARK(BM_QuatToEuler123);

void BM_Q16Mul(benchmark::State& state) {
  auto a = adcs::fixed::Q<16>::from_raw(123456);
  const auto b = adcs::fixed::Q<16>::from_raw(-98765);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a * b);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Q16Mul);

void BM_Q16Div(benchmark::State& state) {
  auto a = adcs::fixed::Q<16>::from_raw(123456);
  const auto b = adcs::fixed::Q<16>::from_raw(-98765);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a / b);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Q16Div);

}  // namespace

BENCHMARK_MAIN();

// Host benchmarks of one B-dot period (control/bdot): Bdot<S>::step() (checks, outlier window,
// SVF, gain, law) + scale<S>() to PWM, in float (ADCS2) and Q16 (ADCS1), normal path and the
// fast-tumble branch. Target instruction counts: bench/target/kernels_bdot.cpp.
#include <benchmark/benchmark.h>

#include <cmath>

#include "control/bdot/bdot.hpp"
#include "control/bdot/scaling.hpp"

namespace {

using namespace adcs::control::bdot;

template <class S>
S to_s(double v) {
  if constexpr (std::is_same_v<S, float>) {
    return static_cast<float>(v);
  } else {
    return S::from_double(v);
  }
}

/// Field turning about z at rate_rad_s (0.1 s samples) on a 40 uT vector.
template <class S>
void bdot_period(benchmark::State& state, double rate_rad_s) {
  static constexpr BdotConfig<S> kCfg = BdotConfig<S>::designed();
  static constexpr ScalingConfig<S> kScale = ScalingConfig<S>::seed();
  Bdot<S> b;
  if (b.configure(kCfg) != adcs::Status::Ok) {
    state.SkipWithError("configure failed");
    return;
  }
  std::uint32_t k = 0;
  for (auto _ : state) {
    const double a = rate_rad_s * 0.1 * k;
    MagSample<S> s;
    s.b_B_uT = {to_s<typename Num<S>::Field>(30.0 * std::cos(a)), to_s<typename Num<S>::Field>(30.0 * std::sin(a)),
                to_s<typename Num<S>::Field>(26.0)};
    s.valid = true;
    const BdotOutput<S> out = b.step(s, static_cast<adcs::TimeUs>(k) * 100000);
    benchmark::DoNotOptimize(scale<S>(out.m_B.value, kScale));
    ++k;
  }
}
void BM_BdotPeriodFloat(benchmark::State& state, double rate_rad_s) { bdot_period<float>(state, rate_rad_s); }
void BM_BdotPeriodQ16(benchmark::State& state, double rate_rad_s) { bdot_period<QB>(state, rate_rad_s); }
BENCHMARK_CAPTURE(BM_BdotPeriodFloat, 10deg_s, 0.1745);
BENCHMARK_CAPTURE(BM_BdotPeriodQ16, 10deg_s, 0.1745);
BENCHMARK_CAPTURE(BM_BdotPeriodFloat, fast_500deg_s, 8.73);
BENCHMARK_CAPTURE(BM_BdotPeriodQ16, fast_500deg_s, 8.73);

}  // namespace

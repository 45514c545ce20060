// Host benchmarks (Google Benchmark) of the environment models; the same calls are counted in
// instructions on ADCS2 by bench/target/kernels_models.cpp. AAUSAT-II TLE of seed 001.
#include <benchmark/benchmark.h>

#include "estimation/igrf/igrf_model.hpp"
#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;

constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

void BM_TleParse(benchmark::State& state) {
  est::Tle tle;
  for (auto _ : state) {
    benchmark::DoNotOptimize(est::parse_tle(kL1, kL2, tle));
  }
}
BENCHMARK(BM_TleParse);

void BM_Sgp4Propagate(benchmark::State& state) {
  est::Tle tle;
  est::Sgp4 sgp4;
  if (!est::parse_tle(kL1, kL2, tle).ok() || sgp4.init(tle) != est::Sgp4Error::None) {
    state.SkipWithError("AAUSAT-II TLE refused");
    return;
  }
  double t = 0.0;
  Vec3d r, v;
  for (auto _ : state) {
    t = t >= 100.0 ? 1.0 : t + 1.0;  // t = 1..100 min, as on the target
    benchmark::DoNotOptimize(sgp4.propagate(t, r, v));
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Sgp4Propagate);

// ECEF points on a 630 km sphere, cycled (same set as the target kernel).
template <class T>
const Vec3<T>& igrf_point(int i) {
  static const Vec3<T> pts[8] = {
      {T(7008137.0), T(0.0), T(0.0)},          {T(4955000.0), T(4955000.0), T(0.0)},
      {T(0.0), T(6000000.0), T(3600000.0)},    {T(-3000000.0), T(2000000.0), T(6000000.0)},
      {T(-7000000.0), T(300000.0), T(-200000.0)}, {T(-2000000.0), T(-4000000.0), T(-5400000.0)},
      {T(100.0), T(200.0), T(7000000.0)},      {T(3500000.0), T(-3500000.0), T(-4600000.0)}};
  return pts[i & 7];
}

template <class T, int N>
void BM_IgrfEcef(benchmark::State& state) {
  est::IgrfModel<T, N> m;
  if (m.set_date(T(2026.5)) != Status::Ok) {
    state.SkipWithError("set_date");
    return;
  }
  int i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.field_ecef_nT(igrf_point<T>(++i)));
  }
}
BENCHMARK_TEMPLATE(BM_IgrfEcef, float, 10);  // onboard configuration
BENCHMARK_TEMPLATE(BM_IgrfEcef, float, 13);
BENCHMARK_TEMPLATE(BM_IgrfEcef, double, 13);

void BM_IgrfSetDate_f32_deg10(benchmark::State& state) {
  est::IgrfOnboard m;
  float y = 2026.5F;
  for (auto _ : state) {
    y = y >= 2029.0F ? 2026.5F : y + 0.01F;
    benchmark::DoNotOptimize(m.set_date(y));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_IgrfSetDate_f32_deg10);

void BM_SunN(benchmark::State& state) {
  est::JulianDate jd{2461119.5, 0.5};
  for (auto _ : state) {
    jd.frac = jd.frac >= 0.99 ? 0.0 : jd.frac + 0.007;
    benchmark::DoNotOptimize(est::sun_N(jd));
  }
}
BENCHMARK(BM_SunN);

// Penumbra geometry (lens-area branch): 3000 km behind the Earth, 6378 km off the axis.
template <class T>
void BM_EclipseConicalPenumbra(benchmark::State& state) {
  const est::SunVector s = est::sun_N(est::JulianDate{2461119.5, 0.5});
  const Vec3d perp = s.sHat.cross(Vec3d::UnitZ()).normalized();
  const Vec3<T> r = (-3000.0 * s.sHat + 6378.0 * perp).cast<T>();
  const Vec3<T> r_sun = (s.sHat * s.dist_km).cast<T>();
  for (auto _ : state) {
    benchmark::DoNotOptimize(est::illumination_conical(r, r_sun));
  }
}
BENCHMARK_TEMPLATE(BM_EclipseConicalPenumbra, double);
BENCHMARK_TEMPLATE(BM_EclipseConicalPenumbra, float);

void BM_EclipseCylindrical_f32(benchmark::State& state) {
  const Vec3f r(-6800.0F, 1200.0F, 300.0F);
  const Vec3f s(1.0F, 0.0F, 0.0F);
  for (auto _ : state) {
    benchmark::DoNotOptimize(est::in_shadow_cylindrical(r, s));
  }
}
BENCHMARK(BM_EclipseCylindrical_f32);

}  // namespace

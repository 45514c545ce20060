// Host benchmarks of the sun-vector algorithms and the rate EKF step (estimation/sunsensor,
// estimation/rate_ekf); the same calls are counted on ADCS2 by bench/target/kernels_sun_rate.cpp.
#include <benchmark/benchmark.h>

#include "estimation/rate_ekf/rate_ekf.hpp"
#include "estimation/rate_ekf/rate_tracking_ekf.hpp"
#include "estimation/sunsensor/albedo_pipeline.hpp"
#include "estimation/sunsensor/panel_angle.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::sun;
using math::Vec3f;

const float kC6[kFaces] = {0.61f, 0.02f, 0.55f, 0.0f, 0.56f, 0.12f};

void BM_SunThreeLargest(benchmark::State& state) {
  const SixFaceConfig cfg;
  for (auto _ : state) benchmark::DoNotOptimize(sun_three_largest(cfg, kC6));
}
BENCHMARK(BM_SunThreeLargest);

void BM_SunMaxCurrent(benchmark::State& state) {
  const SixFaceConfig cfg;
  for (auto _ : state) benchmark::DoNotOptimize(sun_max_current(cfg, kC6));
}
BENCHMARK(BM_SunMaxCurrent);

void BM_SunTiltedGrubinRefined(benchmark::State& state) {
  const TiltedConfig cfg;
  Vec3f n[kTiltedCells];
  tilted_normals(cfg.tilt_rad, n);
  const Vec3f s = Vec3f(0.5f, 0.6f, 0.62f).normalized();
  float c[kTiltedCells];
  for (int k = 0; k < kTiltedCells; ++k) c[k] = n[k].dot(s) > 0.0872f ? n[k].dot(s) : 0.0f;
  for (auto _ : state) benchmark::DoNotOptimize(sun_tilted(cfg, n, c));
}
BENCHMARK(BM_SunTiltedGrubinRefined);

void BM_PanelAngle(benchmark::State& state) {
  const PanelModel p;
  for (auto _ : state) benchmark::DoNotOptimize(panel_cos_sigma(p, 4.6f, 0.25f, 35.0f));
}
BENCHMARK(BM_PanelAngle);

void BM_SunAlbedoCompensated(benchmark::State& state) {
  const SixFaceConfig cfg;
  const AlbedoConfig alb;
  AlbedoInputs in;
  in.r_N_km = Vec3f(4000.0f, 3000.0f, 4800.0f);
  in.sHat_N = Vec3f(1.0f, 0.2f, 0.1f).normalized();
  for (auto _ : state) benchmark::DoNotOptimize(sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, alb, kC6, in, 1));
}
BENCHMARK(BM_SunAlbedoCompensated);

template <class Filter>
void rate_step(benchmark::State& state) {
  Filter f;
  math::Quatf q;
  const Vec3f w(0.3f, -0.2f, 0.4f), v(0.2f, 0.5f, -0.8f);
  TimeUs t = 0;
  for (auto _ : state) {
    q = math::propagate(q, w, 0.1f);
    t += 100000;
    benchmark::DoNotOptimize(f.step(math::rotate(q, v), true, t));
  }
}
void BM_RateEkfSeedStep(benchmark::State& state) { rate_step<est::rate::RateEkf>(state); }
void BM_RateEkfTrackingStep(benchmark::State& state) { rate_step<est::rate::RateTrackingEkf>(state); }
BENCHMARK(BM_RateEkfSeedStep);
BENCHMARK(BM_RateEkfTrackingStep);

}  // namespace

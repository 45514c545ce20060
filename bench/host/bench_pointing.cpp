// Host benchmarks of one pointing control step (control/pointing, issue H): the nadir
// reference from r, v and the projected PD with magnet compensation and saturation; and the
// ground-station reference (three frame evaluations for ω and ω̇).
#include <benchmark/benchmark.h>

#include <cmath>

#include "control/pointing/controller.hpp"
#include "control/pointing/ground_station.hpp"
#include "control/pointing/lqr.hpp"
#include "control/pointing/nadir.hpp"

namespace {

using namespace adcs::control::pointing;

NavInput nav() {
  NavInput n;
  n.r_N_km = Vec3f(3400.3F, 1740.7F, 5857.6F);
  n.v_N_km_s = Vec3f(-5.1F, -2.6F, 3.7F);
  n.gmst_rad = 0.3F;
  n.valid = true;
  return n;
}

void BM_PointingNadirStep(benchmark::State& state) {
  const PointingConfig cfg = PointingConfig::designed();
  PointingInput in;
  in.q_BN = adcs::math::from_axis_angle(Vec3f(0.6F, 0.0F, 0.8F), 0.4F);
  in.omega_BN_B = Vec3f(1e-4F, -1.1e-3F, 2e-4F);
  in.b_B_uT = Vec3f(12.0F, -25.0F, 30.0F);
  in.r_N_km = nav().r_N_km;
  in.r_valid = true;
  in.valid = true;
  NavInput n = nav();
  for (auto _ : state) {
    benchmark::DoNotOptimize(n);
    const StampedReference ref = nadir_reference(n);
    const PointingOutput out = pointing_step(cfg, in, ref);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_PointingNadirStep);

void BM_GroundStationReference(benchmark::State& state) {
  GroundStationReference g;
  if (g.configure(GroundSite::aalborg(0.0F)) != adcs::Status::Ok) {
    state.SkipWithError("configure");
    return;
  }
  NavInput n = nav();
  for (auto _ : state) {
    benchmark::DoNotOptimize(n);
    const StampedReference ref = g.evaluate(n);
    benchmark::DoNotOptimize(ref);
  }
}
BENCHMARK(BM_GroundStationReference);

// One receding-horizon gain recompute (lqr.hpp: 300 backward Riccati steps at 10 s, the
// preset) with a cheap synthetic field (the onboard SGP4 + IGRF prediction is not included).
void BM_LqrSweep(benchmark::State& state) {
  const LqrConfig lc = LqrConfig::designed();
  const Vec3f J(0.0022F, 0.0022F, 0.0017F);
  LqrGainTable table;
  for (auto _ : state) {
    const auto field = [](int k) {
      const float u = 0.0108F * float(k);
      return Vec3f(20e-6F * std::cos(u), 3e-6F, 40e-6F * std::sin(u));
    };
    benchmark::DoNotOptimize(lqr_sweep(lc, J, 0, field, table));
    benchmark::DoNotOptimize(table);
  }
}
BENCHMARK(BM_LqrSweep);

// One LQR control step (nadir reference + lqr_pointing_step inside the handover).
void BM_LqrPointingStep(benchmark::State& state) {
  const PointingConfig cfg = PointingConfig::designed();
  const LqrConfig lc = LqrConfig::designed();
  LqrGainTable table;
  if (lqr_sweep(lc, cfg.inertia_B, 0, [](int) { return Vec3f(20e-6F, 3e-6F, 40e-6F); }, table) != adcs::Status::Ok) {
    state.SkipWithError("sweep");
    return;
  }
  NavInput n = nav();
  PointingInput in;
  in.q_BN = nadir_reference(n).value.q_RN;
  in.q_BN = adcs::math::compose(adcs::math::from_axis_angle(Vec3f(0.6F, 0.0F, 0.8F), 0.1F), in.q_BN);
  in.omega_BN_B = Vec3f(1e-4F, -1.1e-3F, 2e-4F);
  in.b_B_uT = Vec3f(12.0F, -25.0F, 30.0F);
  in.t_us = 15'000'000;
  in.valid = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(n);
    const StampedReference ref = nadir_reference(n);
    const PointingOutput out = lqr_pointing_step(cfg, lc, table, in, ref);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_LqrPointingStep);

}  // namespace

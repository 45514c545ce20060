// Host benchmarks of one pointing control step (control/pointing, issue H): the nadir
// reference from r, v and the projected PD with magnet compensation and saturation; and the
// ground-station reference (three frame evaluations for ω and ω̇).
#include <benchmark/benchmark.h>

#include "control/pointing/controller.hpp"
#include "control/pointing/ground_station.hpp"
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

}  // namespace

// Host benchmarks of the attitude estimators (issue G deliverable 8); the same calls are counted
// in instructions on ADCS2 by bench/target/kernels_attitude.cpp. One step = predict + update
// with sun, magnetometer and gyro (9 measurements), one RK4 sub-step, 1 Hz.
#include <benchmark/benchmark.h>

#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/triad.hpp"
#include "estimation/attitude/wahba.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;

template <class T>
est::UkfInput<T> ukf_input(const Quat<T>& q, int k) {
  est::UkfInput<T> in;
  in.dt_s = T(1);
  in.t_us = TimeUs(k) * 1000000u;
  in.sun_N = Vec3<T>(T(0.9), T(0.3), T(0.1)).normalized();
  in.mag_N_nT = Vec3<T>(T(12000), T(-20000), T(30000));
  in.sun_B = rotate(q, in.sun_N);
  in.mag_B_nT = rotate(q, in.mag_N_nT) + Vec3<T>(T(5000), T(1000), T(-3000));
  in.omega_meas_B = Vec3<T>(T(0.02), T(0.02), T(0.02));
  in.torque_B = Vec3<T>(T(1e-8), T(-2e-8), T(0));
  in.sun_fresh = in.mag_fresh = in.gyro_fresh = true;
  return in;
}

template <class T, bool kBias>
void BM_UkfStep(benchmark::State& state) {
  est::AttitudeUkf<T, kBias> f;
  const Quat<T> q = from_euler123(Vec3<T>(T(0.3), T(-0.2), T(1.0)));
  if (f.configure(est::UkfConfig<T>{}) != Status::Ok ||
      f.init(q, Vec3<T>(T(0.02), T(0.02), T(0.02)), 0) != Status::Ok) {
    state.SkipWithError("configure/init");
    return;
  }
  const est::UkfInput<T> in = ukf_input(q, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.step(in));
    benchmark::DoNotOptimize(f.output());
  }
}
BENCHMARK_TEMPLATE(BM_UkfStep, float, false);
BENCHMARK_TEMPLATE(BM_UkfStep, float, true);
BENCHMARK_TEMPLATE(BM_UkfStep, double, false);
BENCHMARK_TEMPLATE(BM_UkfStep, double, true);

template <class T>
void BM_Wahba(benchmark::State& state) {
  const Quat<T> q = from_euler123(Vec3<T>(T(0.3), T(-0.2), T(1.0)));
  est::VectorObservation<T> o[2];
  o[0].r_N = Vec3<T>(T(0.9), T(0.3), T(0.1));
  o[1].r_N = Vec3<T>(T(12000), T(-20000), T(30000));
  for (auto& x : o) {
    x.b_B = rotate(q, x.r_N);
    x.valid = true;
  }
  o[0].weight = T(1 / 0.0034);
  o[1].weight = T(1 / 0.0027);
  for (auto _ : state) {
    benchmark::DoNotOptimize(est::wahba_svd(o, 2));
  }
}
BENCHMARK(BM_Wahba<float>);
BENCHMARK(BM_Wahba<double>);

void BM_TriadFloat(benchmark::State& state) {
  est::VectorObservation<float> a, b;
  a.r_N = Vec3f(0.9f, 0.3f, 0.1f); a.b_B = Vec3f(0.1f, 0.9f, 0.3f); a.valid = true;
  b.r_N = Vec3f(0.2f, -0.5f, 0.8f); b.b_B = Vec3f(-0.5f, 0.2f, 0.8f); b.valid = true;
  for (auto _ : state) {
    benchmark::DoNotOptimize(est::triad(a, b));
  }
}
BENCHMARK(BM_TriadFloat);

}  // namespace

// Attitude-estimator kernels (ADCS2, float on the FPU): UKF step without / with bias states
// (13 / 25 sigma points, one RK4 sub-step, 9 measurements), Wahba SVD, TRIAD.
// Same inputs as bench/host/bench_attitude.cpp.
#include "bench/target/kernels.hpp"
#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/triad.hpp"
#include "estimation/attitude/wahba.hpp"

namespace adcs::bench {
namespace {

using namespace adcs::math;

est::UkfInput<float> ukf_input(const Quatf& q) {
  est::UkfInput<float> in;
  in.dt_s = 1.0f;
  in.t_us = 1000000u;
  in.sun_N = Vec3f(0.9f, 0.3f, 0.1f).normalized();
  in.mag_N_nT = Vec3f(12000.0f, -20000.0f, 30000.0f);
  in.sun_B = rotate(q, in.sun_N);
  in.mag_B_nT = rotate(q, in.mag_N_nT) + Vec3f(5000.0f, 1000.0f, -3000.0f);
  in.omega_meas_B = Vec3f(0.02f, 0.02f, 0.02f);
  in.torque_B = Vec3f(1e-8f, -2e-8f, 0.0f);
  in.sun_new = in.mag_new = in.gyro_new = true;
  return in;
}

template <bool kBias>
struct UkfCtx {
  est::AttitudeUkf<float, kBias> f;
  est::UkfInput<float> in;
  bool ok = false;
  void setup() {
    const Quatf q = from_euler123(Vec3f(0.3f, -0.2f, 1.0f));
    in = ukf_input(q);
    ok = f.configure(est::UkfConfig<float>{}) == Status::Ok &&
         f.init(q, Vec3f(0.02f, 0.02f, 0.02f), 0) == Status::Ok;
  }
};
UkfCtx<false> g_ukf6;
UkfCtx<true> g_ukf12;

template <bool kBias>
void ukf_step(void* c) {
  auto& x = *static_cast<UkfCtx<kBias>*>(c);
  const Status s = x.f.step(x.in);
  do_not_optimize(s);
  do_not_optimize(x.f.output());
}

struct PointCtx {
  est::VectorObservation<float> o[2];
};
PointCtx g_point;

void wahba(void* c) {
  auto& x = *static_cast<PointCtx*>(c);
  const est::WahbaSolution<float> s = est::wahba_svd(x.o, 2);
  do_not_optimize(s);
}

void triad_k(void* c) {
  auto& x = *static_cast<PointCtx*>(c);
  const est::TriadSolution<float> s = est::triad(x.o[0], x.o[1]);
  do_not_optimize(s);
}

}  // namespace

void run_attitude_kernels(TargetBench& b, hal::Console& out) {
  g_ukf6.setup();
  g_ukf12.setup();
  const Quatf q = from_euler123(Vec3f(0.3f, -0.2f, 1.0f));
  g_point.o[0].r_N = Vec3f(0.9f, 0.3f, 0.1f);
  g_point.o[1].r_N = Vec3f(12000.0f, -20000.0f, 30000.0f);
  for (auto& o : g_point.o) {
    o.b_B = rotate(q, o.r_N);
    o.valid = true;
  }
  g_point.o[0].weight = 1.0f / 0.0034f;
  g_point.o[1].weight = 1.0f / 0.0027f;
  if (!g_ukf6.ok || !g_ukf12.ok) {
    out.print("BENCH_ERROR ukf configure/init\n");
    return;
  }
  b.run({"ukf6_step_f32", &ukf_step<false>, &g_ukf6, 20});
  b.run({"ukf12_step_f32", &ukf_step<true>, &g_ukf12, 20});
  b.run({"wahba_svd_f32", &wahba, &g_point, 100});
  b.run({"triad_f32", &triad_k, &g_point, 200});
}

}  // namespace adcs::bench

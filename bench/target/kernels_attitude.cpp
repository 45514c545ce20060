// Attitude-estimator kernels (ADCS2, float on the FPU): UKF step without / with bias states
// (13 / 25 sigma points, one RK4 sub-step, 9 measurements), Wahba SVD, TRIAD; the nadir LQR
// work of firmware/adcs2/lqr_schedule (one field prediction, one 300-step Riccati sweep).
// Same inputs as bench/host/bench_attitude.cpp.
#include "bench/target/kernels.hpp"

#include <cmath>

#include "control/pointing/lqr.hpp"
#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/triad.hpp"
#include "estimation/attitude/ukf_tuning.hpp"
#include "estimation/attitude/wahba.hpp"
#include "estimation/time/calendar.hpp"
#include "firmware/adcs2/estimation_task.hpp"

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
  in.sun_fresh = in.mag_fresh = in.gyro_fresh = true;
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

/// Tuned ADCS2 configuration (ukf_tuning.hpp): magnet torque per sigma point, 10 Hz gyro mean.
struct UkfTunedCtx {
  est::AttitudeUkf12f f;
  est::UkfInput<float> in;
  bool ok = false;
  void setup() {
    const Quatf q = from_euler123(Vec3f(0.3f, -0.2f, 1.0f));
    in = ukf_input(q);
    in.torque_B.setZero();
    ok = f.configure(est::ukf_config_tuned<float>(10, Vec3f(0.0f, 0.0f, -0.003f))) == Status::Ok &&
         f.init(q, Vec3f(0.02f, 0.02f, 0.02f), 0) == Status::Ok;
  }
};
UkfTunedCtx g_ukf12t;

/// Board ADC stand-in: gyros at the null voltage, photodiodes lit for s_B = (0.6, 0.5, 0.62),
/// face temperatures 28 °C; 16 bit, 3.3 V (host_sim sim_board.hpp channel map).
class BenchAdc final : public hal::Adc {
 public:
  Status read(std::uint8_t ch, std::uint16_t& counts) override {
    float v = 0.0f;
    if (ch <= 2) v = 1.35f;
    if (ch >= 3 && ch <= 8) {
      const float s[3] = {0.6f, 0.5f, 0.62f};
      const int f = ch - 3;
      const float c = (f % 2 == 0 ? 1.0f : -1.0f) * s[f / 2];
      v = ((c > 0.0f ? c : 0.0f) * 170e-6f + 1.7e-6f) * 15e3f;
    }
    if (ch >= 21 && ch <= 26) v = 0.5f + 0.01f * 28.0f;
    counts = static_cast<std::uint16_t>(v / 3.3f * 65535.0f);
    return Status::Ok;
  }
  std::uint8_t resolution_bits() const override { return 16; }
  std::uint32_t reference_uV() const override { return 3300000u; }
};

/// The whole 1 Hz estimation cycle of ADCS2 (firmware/adcs2/estimation_task): SGP4, GMST,
/// IGRF-10 float, Sun + conical eclipse, six photodiodes + temperatures through the ADC,
/// albedo-compensated sun vector, UKF12 tuned step. The gyro (10 Hz) is sampled separately.
struct CycleCtx {
  BenchAdc adc;
  fw::EstimationTask task;
  fw::DetumbleTelemetry mag;
  TimeUs t_us = 0;
  bool ok = false;
  void setup() {
    fw::EstimationConfig c;
    c.tle_line1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
    c.tle_line2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";
    est::CalendarDate d;
    d.year = 2009; d.month = 10; d.day = 6; d.hour = 20; d.minute = 11; d.second = 15.0;
    const Result<est::JulianDate> jd = est::jd_from_calendar(d);
    if (!jd.ok()) return;
    c.utc_at_t0 = jd.value();
    c.trust_sigma_rad = 10.0f;  // valid at once: the cycle measured with the albedo-compensated sun path
    if (!ok_(task.configure(c, &adc))) return;
    mag.b_B_nT[0] = 12000; mag.b_B_nT[1] = -20000; mag.b_B_nT[2] = 30000;
    mag.b_valid = true;
    for (int k = 0; k < 3 && !task.output().valid; ++k) step();  // Wahba init, first UKF step
    ok = task.output().valid;
  }
  static bool ok_(Status s) { return s == Status::Ok; }
  void step() {
    for (int i = 0; i < 10; ++i) task.sample_gyro(t_us + TimeUs(i) * 100000u);
    t_us += 1000000u;
    mag.b_t_us = t_us;
    task.step(t_us, mag);
  }
};
CycleCtx g_cycle;

void ukf12_tuned(void* c) {
  auto& x = *static_cast<UkfTunedCtx*>(c);
  const Status s = x.f.step(x.in);
  do_not_optimize(s);
  do_not_optimize(x.f.output());
}

void est_cycle(void* c) {
  auto& x = *static_cast<CycleCtx*>(c);
  x.t_us += 1000000u;
  x.mag.b_t_us = x.t_us;
  x.task.step(x.t_us, x.mag);
  do_not_optimize(x.task.output());
}

void est_gyro(void* c) {
  auto& x = *static_cast<CycleCtx*>(c);
  x.task.sample_gyro(x.t_us);
  do_not_optimize(x.task.telemetry());
}

/// One onboard field prediction in O (LqrSchedule does kLqrSamplesPerStep per 1 Hz step).
void lqr_predict(void* c) {
  auto& x = *static_cast<CycleCtx*>(c);
  Vec3f b_O;
  const Status s = x.task.predict_field_O_T(x.t_us + 600000000u, b_O);
  do_not_optimize(s);
  do_not_optimize(b_O);
}

/// One full Riccati sweep of the preset (300 steps → 32 gains), once per table (160 s).
struct SweepCtx {
  control::pointing::LqrGainTable table;
};
SweepCtx g_sweep;

void lqr_sweep_k(void* c) {
  auto& x = *static_cast<SweepCtx*>(c);
  const auto field = [](int k) {
    const float a = 0.002f * float(k);
    return Vec3f(2.0e-5f * std::cos(a), 5.0e-6f, 3.0e-5f * std::sin(a));
  };
  const Status s = control::pointing::lqr_sweep(control::pointing::LqrConfig::designed(),
                                                Vec3f(0.0022f, 0.0022f, 0.0017f), 0, field, x.table);
  do_not_optimize(s);
  do_not_optimize(x.table.K[0]);
}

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
  g_ukf12t.setup();
  g_cycle.setup();
  if (g_ukf12t.ok) b.run({"ukf12_tuned_step_f32", &ukf12_tuned, &g_ukf12t, 20});
  if (g_cycle.ok) {
    b.run({"estimation_cycle_1hz_f32", &est_cycle, &g_cycle, 10});
    b.run({"estimation_gyro_sample", &est_gyro, &g_cycle, 50});
    b.run({"lqr_field_prediction_f32", &lqr_predict, &g_cycle, 10});
  } else {
    out.print("BENCH_ERROR estimation cycle setup\n");
  }
  b.run({"lqr_sweep_300_f32", &lqr_sweep_k, &g_sweep, 2});
  b.run({"wahba_svd_f32", &wahba, &g_point, 100});
  b.run({"triad_f32", &triad_k, &g_point, 200});
}

}  // namespace adcs::bench

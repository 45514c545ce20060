// Sun-vector algorithms and rate-EKF steps on ADCS2 (float, FPU); host twin:
// bench/host/bench_sun_rate.cpp.
#include "bench/target/kernels.hpp"
#include "estimation/rate_ekf/rate_ekf.hpp"
#include "estimation/rate_ekf/rate_tracking_ekf.hpp"
#include "estimation/sunsensor/albedo_pipeline.hpp"
#include "estimation/sunsensor/panel_angle.hpp"

namespace adcs::bench {
namespace {

using namespace adcs::est::sun;
using math::Vec3f;

struct SunCtx {
  SixFaceConfig six;
  TiltedConfig tilted;
  AlbedoConfig alb;
  AlbedoInputs in;
  PanelModel panel;
  Vec3f n[kTiltedCells];
  float c6[kFaces] = {0.61f, 0.02f, 0.55f, 0.0f, 0.56f, 0.12f};
  float c12[kTiltedCells] = {};
};
SunCtx g_sun;

void three_largest(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const SunVectorMeas m = sun_three_largest(x.six, x.c6);
  do_not_optimize(m);
}
void max_current(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const SunVectorMeas m = sun_max_current(x.six, x.c6);
  do_not_optimize(m);
}
void tilted(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const SunVectorMeas m = sun_tilted(x.tilted, x.n, x.c12);
  do_not_optimize(m);
}
void panel(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const PanelAngle a = panel_cos_sigma(x.panel, 4.6f, 0.25f, 35.0f);
  do_not_optimize(a);
}
void albedo_comp(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const SunVectorMeas m = sun_six_compensated(x.six, SixFaceAlgo::ThreeLargest, x.alb, x.c6, x.in, 1);
  do_not_optimize(m);
}

template <class Filter>
struct RateCtx {
  Filter f;
  math::Quatf q;
  TimeUs t = 0;
};
RateCtx<est::rate::RateEkf> g_seed;
RateCtx<est::rate::RateTrackingEkf> g_trk;

template <class Filter>
void rate_step(void* c) {
  auto& x = *static_cast<RateCtx<Filter>*>(c);
  x.q = math::propagate(x.q, Vec3f(0.3f, -0.2f, 0.4f), 0.1f);
  x.t += 100000;
  const Status s = x.f.step(math::rotate(x.q, Vec3f(0.2f, 0.5f, -0.8f)), true, x.t);
  do_not_optimize(s);
}

}  // namespace

void run_sun_rate_kernels(TargetBench& b) {
  tilted_normals(g_sun.tilted.tilt_rad, g_sun.n);
  const Vec3f s = Vec3f(0.5f, 0.6f, 0.62f).normalized();
  for (int k = 0; k < kTiltedCells; ++k) g_sun.c12[k] = g_sun.n[k].dot(s) > 0.0872f ? g_sun.n[k].dot(s) : 0.0f;
  g_sun.in.r_N_km = Vec3f(4000.0f, 3000.0f, 4800.0f);
  g_sun.in.sHat_N = Vec3f(1.0f, 0.2f, 0.1f).normalized();
  b.run({"sun_three_largest_f32", &three_largest, &g_sun, 200});
  b.run({"sun_max_current_f32", &max_current, &g_sun, 200});
  b.run({"sun_tilted_grubin_ls_f32", &tilted, &g_sun, 100});
  b.run({"sun_panel_angle_f32", &panel, &g_sun, 100});
  b.run({"sun_albedo_comp_iter1_f32", &albedo_comp, &g_sun, 20});
  b.run({"rate_ekf_seed_step_f32", &rate_step<est::rate::RateEkf>, &g_seed, 100});
  b.run({"rate_ekf_tracking_step_f32", &rate_step<est::rate::RateTrackingEkf>, &g_trk, 100});
}

}  // namespace adcs::bench

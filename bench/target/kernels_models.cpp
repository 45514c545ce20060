// Environment-model kernels (ADCS2: float on the FPU, double in software): SGP4 propagate,
// IGRF-14 at the onboard degree (10, float) and at 13, Sun ephemeris, eclipse.
// Inputs: AAUSAT-II TLE of seed 001 (VERIFIED-RECIPES.md), positions along its orbit.
#include "bench/target/kernels.hpp"
#include "estimation/igrf/igrf_model.hpp"
#include "estimation/sgp4/sgp4.hpp"
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"

namespace adcs::bench {
namespace {

using namespace adcs::math;

constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

struct Sgp4Ctx {
  est::Sgp4 sgp4;
  double t_min = 0.0;  //!< [min] advances 1 min per call, wraps at 100 (t = 1..100 min)
};
Sgp4Ctx g_sgp4;

void sgp4_propagate(void* c) {
  auto& x = *static_cast<Sgp4Ctx*>(c);
  x.t_min = x.t_min >= 100.0 ? 1.0 : x.t_min + 1.0;
  Vec3d r_km, v_km_s;
  const est::Sgp4Error e = x.sgp4.propagate(x.t_min, r_km, v_km_s);
  do_not_optimize(e);
  do_not_optimize(r_km);
  do_not_optimize(v_km_s);
}

struct TleCtx {
  est::Tle tle;
};
TleCtx g_tle;

void tle_parse(void* c) {
  auto& x = *static_cast<TleCtx*>(c);
  const est::TleParseResult p = est::parse_tle(kL1, kL2, x.tle);
  do_not_optimize(p);
}

// IGRF: ECEF positions on a 630 km sphere, cycled so that the cost is an orbit average.
constexpr int kPoints = 8;
template <class T>
struct IgrfPoints {
  Vec3<T> r_E_m[kPoints] = {
      {T(7008137.0), T(0.0), T(0.0)},          {T(4955000.0), T(4955000.0), T(0.0)},
      {T(0.0), T(6000000.0), T(3600000.0)},    {T(-3000000.0), T(2000000.0), T(6000000.0)},
      {T(-7000000.0), T(300000.0), T(-200000.0)}, {T(-2000000.0), T(-4000000.0), T(-5400000.0)},
      {T(100.0), T(200.0), T(7000000.0)},      {T(3500000.0), T(-3500000.0), T(-4600000.0)}};
  int i = 0;
  const Vec3<T>& next() {
    i = (i + 1) % kPoints;
    return r_E_m[i];
  }
};

template <class T, int N>
struct IgrfCtx {
  est::IgrfModel<T, N> model;
  IgrfPoints<T> pts;
  T year = T(2026.5);
};
IgrfCtx<float, 10> g_igrf_f10;
IgrfCtx<float, 13> g_igrf_f13;
IgrfCtx<double, 13> g_igrf_d13;

template <class T, int N>
void igrf_ecef(void* c) {
  auto& x = *static_cast<IgrfCtx<T, N>*>(c);
  const Result<Vec3<T>> b = x.model.field_ecef_nT(x.pts.next());
  do_not_optimize(b);
}

template <class T, int N>
void igrf_ned(void* c) {
  auto& x = *static_cast<IgrfCtx<T, N>*>(c);
  x.pts.i = (x.pts.i + 1) % kPoints;
  const T colat = T(0.3) + T(0.35) * static_cast<T>(x.pts.i);  // [rad] 0.3 .. 2.75
  const T lon = T(-3.0) + T(0.8) * static_cast<T>(x.pts.i);    // [rad]
  const Result<Vec3<T>> b = x.model.field_ned_nT(T(7008137.0), colat, lon);
  do_not_optimize(b);
}

template <class T, int N>
void igrf_set_date(void* c) {
  auto& x = *static_cast<IgrfCtx<T, N>*>(c);
  x.year = x.year >= T(2029) ? T(2026.5) : x.year + T(0.01);
  const Status s = x.model.set_date(x.year);
  do_not_optimize(s);
}

struct SunCtx {
  est::JulianDate jd_tt{2461119.5, 0.5};  // 2026-03-20 12:00 TT
  Vec3d r_N_km{-6800.0, 1200.0, 300.0};
  Vec3f r_N_km_f{-6800.0F, 1200.0F, 300.0F};
  est::SunVector s{};
  Vec3f sHat_f{1.0F, 0.0F, 0.0F};
  Vec3f r_sun_f{1.49e8F, 0.0F, 0.0F};
};
SunCtx g_sun;

void sun_n(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  x.jd_tt.frac = x.jd_tt.frac >= 0.99 ? 0.0 : x.jd_tt.frac + 0.007;  // ~10 min steps
  x.s = est::sun_N(x.jd_tt);
  do_not_optimize(x.s);
}

// Double case: the umbra point r_N_km (cheapest branch, no lens area).
void eclipse_conical_f64(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const Result<est::Illumination<double>> il =
      est::illumination_conical(x.r_N_km, Vec3d(x.s.sHat * x.s.dist_km));
  do_not_optimize(il);
}

void eclipse_conical_f32(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const Result<est::Illumination<float>> il = est::illumination_conical(x.r_N_km_f, x.r_sun_f);
  do_not_optimize(il);
}

void eclipse_cylindrical_f32(void* c) {
  auto& x = *static_cast<SunCtx*>(c);
  const bool s = est::in_shadow_cylindrical(x.r_N_km_f, x.sHat_f);
  do_not_optimize(s);
}

// Sets up the contexts; prints BENCH_SETUP_FAILED and skips the group if a model refuses.
bool setup(hal::Console& out) {
  if (!est::parse_tle(kL1, kL2, g_tle.tle).ok() || g_sgp4.sgp4.init(g_tle.tle) != est::Sgp4Error::None ||
      g_igrf_f10.model.set_date(2026.5F) != Status::Ok ||
      g_igrf_f13.model.set_date(2026.5F) != Status::Ok ||
      g_igrf_d13.model.set_date(2026.5) != Status::Ok) {
    out.print("BENCH_SETUP_FAILED models\n");
    return false;
  }
  g_sun.s = est::sun_N(g_sun.jd_tt);
  // Float cases: a penumbra geometry (3000 km behind the Earth's centre, 6378 km off the
  // shadow axis: inside the penumbra cone, outside the umbra), so the lens-area branch runs.
  const Vec3d perp = g_sun.s.sHat.cross(Vec3d::UnitZ()).normalized();
  g_sun.r_N_km_f = (-3000.0 * g_sun.s.sHat + 6378.0 * perp).cast<float>();
  g_sun.sHat_f = g_sun.s.sHat.cast<float>();
  g_sun.r_sun_f = (g_sun.s.sHat * g_sun.s.dist_km).cast<float>();
  return true;
}

}  // namespace

void run_model_kernels(TargetBench& b, hal::Console& out) {
  if (!setup(out)) {
    return;
  }
  b.run({"tle_parse", &tle_parse, &g_tle, 20});
  b.run({"sgp4_propagate_f64", &sgp4_propagate, &g_sgp4, 100});
  b.run({"igrf_ecef_f32_deg10", &igrf_ecef<float, 10>, &g_igrf_f10, 200});
  b.run({"igrf_ned_f32_deg10", &igrf_ned<float, 10>, &g_igrf_f10, 200});
  b.run({"igrf_set_date_f32_deg10", &igrf_set_date<float, 10>, &g_igrf_f10, 100});
  b.run({"igrf_ecef_f32_deg13", &igrf_ecef<float, 13>, &g_igrf_f13, 100});
  b.run({"igrf_ecef_f64_deg13", &igrf_ecef<double, 13>, &g_igrf_d13, 20});
  b.run({"sun_N_f64", &sun_n, &g_sun, 50});
  b.run({"eclipse_conical_f64_umbra", &eclipse_conical_f64, &g_sun, 50});
  b.run({"eclipse_conical_f32_penumbra", &eclipse_conical_f32, &g_sun, 200});
  b.run({"eclipse_cylindrical_f32", &eclipse_cylindrical_f32, &g_sun, 1000});
}

}  // namespace adcs::bench

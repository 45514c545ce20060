// Onboard albedo compensation (estimation/sunsensor/albedo_onboard.hpp) against the
// simulator's finer truth (host_sim/env/albedo.hpp GridAlbedoModel, the default truth of the
// scenarios): seed 001 Eq. 4.5–4.6 over 24 × 48 cap cells (96 × 192 under ADCS_VERIFY=1), each
// a separate direction, reflectivity map ECSS-E-ST-10-04C Eq. F-1 zonal mean with its seasonal
// term + seeded ±0.15 cloud/surface patches, Earth radius 6378.137 km (onboard: 6371 km, 4 × 8
// cap cells, the annual zonal mean only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "estimation/sunsensor/albedo_pipeline.hpp"
#include "host_sim/env/albedo.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/sunsensor/test_util.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::sun;
using adcs::test_sun::angle_f;
using math::Quatd;
using math::Vec3d;
using math::Vec3f;

constexpr double kCut = 0.08715574274765817;  // cos 85°
constexpr double kEsun = 1361.0;
// cos(ω (JD − t0)) of ECSS Eq. F-1 at the estimation.toml start (2009-10-06 20:11 UTC)
const double kSeason = adcs::sim::ReflectivityMap::season_cos(2455111.341);

/// The simulator's truth albedo (host_sim/env/albedo.hpp GridAlbedoModel: Bhanderi cells on a
/// cap grid at the sub-satellite point, each its own direction) for sensors with normals n_N;
/// N = Earth-fixed here. Normalised currents (÷ E_cal = E_sun) into out, returns Σ E_c.
class TruthAlbedo {
 public:
  TruthAlbedo(int rings, int sectors, const adcs::sim::ReflectivityConfig& rho, double season)
      : grid_(rings, sectors, rho, 6378137.0), season_(season) {}
  double faces(const Vec3d& r_km, const Vec3d& s, const Vec3d* n_N, int n, double* out) const {
    adcs::sim::AlbedoResult sum;
    adcs::sim::DeviceTruth t;  // dcm_BN = I: the normals are given in N
    t.albedo_cells = grid_.evaluate(r_km * 1e3, s, math::Mat3d::Identity(), kEsun, season_, &sum);
    for (int k = 0; k < n; ++k) out[k] = adcs::sim::albedo_on(t, n_N[k]) / kEsun;
    return sum.total;
  }

 private:
  adcs::sim::GridAlbedoModel grid_;
  double season_;
};

adcs::sim::ReflectivityConfig uniform_rho(double rho) {
  adcs::sim::ReflectivityConfig c;
  c.uniform = rho;
  return c;
}

Quatd random_q(std::mt19937_64& eng) {
  std::normal_distribution<double> nd;
  Quatd q(nd(eng), nd(eng), nd(eng), nd(eng));
  return math::normalized(q);
}

TEST(Albedo, AlignSunMakesPredictionMatch) {
  std::mt19937_64 eng(3);
  for (int k = 0; k < 100; ++k) {
    const math::Quatf q = random_q(eng).cast<float>();
    const Vec3f s_N = Vec3f(0.3f, -0.5f, 0.8f).normalized();
    const Vec3f s_meas = Vec3f(0.2f, 0.9f, -0.1f).normalized();
    const math::Quatf q2 = align_sun(q, s_N, s_meas);
    EXPECT_LT((math::rotate(q2, s_N) - s_meas).norm(), 1e-5f);
  }
}

// The 32-cell cap model against the fine grid with the same uniform ρ = 0.3: total and the
// six face currents.
TEST(Albedo, OnboardCapModelMatchesFineGridForUniformEarth) {
  const TruthAlbedo fine(adcs::test::full_size() ? 96 : 48, adcs::test::full_size() ? 192 : 96, uniform_rho(0.3), 0.0);
  AlbedoConfig cfg;
  cfg.earth_radius_km = 6378.137f;
  cfg.zonal = false;  // uniform ρ = 0.3 as the truth here
  Vec3f nb[kFaces];
  Vec3d nd6[kFaces];
  for (int f = 0; f < kFaces; ++f) {
    nb[f] = face_normal_B(f);
    nd6[f] = nb[f].cast<double>();
  }
  double worst_face = 0.0, worst_rel = 0.0;
  for (double el_deg : {90.0, 60.0, 30.0, 10.0}) {
    const Vec3d r(7008.137, 0, 0);
    const Vec3d s(std::sin(math::deg2rad(el_deg)), std::cos(math::deg2rad(el_deg)), 0);
    double tr[kFaces];
    const double tot = fine.faces(r, s, nd6, kFaces, tr);
    float ob[kFaces];
    const float tot_ob = predict_albedo(cfg, r.cast<float>(), s.cast<float>(), math::Quatf(), nb, kFaces, ob);
    worst_rel = std::max(worst_rel, std::fabs(tot_ob / tot - 1.0));
    std::printf("sun elevation %4.0f deg: total fine %.2f onboard %.2f W/m^2, nadir face fine %.4f onboard %.4f\n",
                el_deg, tot, static_cast<double>(tot_ob), tr[1], static_cast<double>(ob[1]));
    for (int f = 0; f < kFaces; ++f) worst_face = std::max(worst_face, std::fabs(ob[f] - tr[f]));
  }
  EXPECT_LT(worst_rel, 0.06);
  EXPECT_LT(worst_face, 0.01);  // normalised current (of ~0.2 on the nadir face)
}

// Acceptance: albedo-heavy arcs (sub-satellite latitude ≥ 45° where ρ ≥ 0.38, Sun elevation
// 0..45° there), random attitudes, attitude estimate 5° off, photodiode noise of the device
// model (0.5 µA on 170 µA). Three-largest algorithm (seed 001) with and without compensation.
TEST(Albedo, CompensationHalvesP95OnAlbedoHeavyArcs) {
  const bool full = adcs::test::full_size();
  adcs::sim::ReflectivityConfig rho;  // the scenarios' default map, patches of seed 7
  rho.seed = 7;
  const TruthAlbedo truth(full ? 96 : 24, full ? 192 : 48, rho, kSeason);
  const int n_samples = adcs::test::scaled(600, 10000);
  std::mt19937_64 eng(2024);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> ud(-1.0, 1.0);
  const double sigma_c = 0.5e-6 / 170e-6;
  SixFaceConfig cfg;
  cfg.unit_norm_fix = false;
  const AlbedoConfig alb;  // default: zonal ρ, with the albedo unit-norm fix
  AlbedoConfig alb_nofix;
  alb_nofix.norm_fix = false;
  AlbedoConfig alb_uniform;  // the onboard model before session 4: one ρ = 0.3
  alb_uniform.zonal = false;
  const Vec3d s_N = Vec3d(1.0, 0.2, 0.1).normalized();
  std::vector<double> e_raw, e_comp, e_comp0, e_nofix, e_uni, e_floor;
  int guard = 0;
  while (static_cast<int>(e_raw.size()) < n_samples && ++guard < 100 * n_samples) {
    const Vec3d u = Vec3d(nd(eng), nd(eng), nd(eng)).normalized();
    const double lat = std::asin(u.z());
    const double elev = std::asin(u.dot(s_N));
    if (std::fabs(lat) < math::deg2rad(45.0) || elev < 0.0 || elev > math::deg2rad(45.0)) continue;
    const Vec3d r = (6378.137 + 630.0) * u;
    const Quatd q = random_q(eng);
    Vec3d n_N[kFaces];
    for (int f = 0; f < kFaces; ++f) n_N[f] = math::rotate(math::conjugate(q), face_normal_B(f).cast<double>());
    double a[kFaces];
    truth.faces(r, s_N, n_N, kFaces, a);
    const Vec3d s_B = math::rotate(q, s_N);
    float c[kFaces], c_dark[kFaces];  // c_dark: the same currents without albedo (the algorithm's floor)
    for (int f = 0; f < kFaces; ++f) {
      const double d = face_normal_B(f).cast<double>().dot(s_B);
      const double noise = sigma_c * nd(eng);
      c[f] = static_cast<float>((d > kCut ? d : 0.0) + a[f] + noise);
      c_dark[f] = static_cast<float>((d > kCut ? d : 0.0) + noise);
    }
    const Vec3d ax = Vec3d(nd(eng), nd(eng), nd(eng)).normalized();
    const Quatd q_err = math::from_axis_angle<double>(ax, math::deg2rad(5.0));
    AlbedoInputs in;
    in.r_N_km = r.cast<float>();
    in.sHat_N = s_N.cast<float>();
    in.q_BN = math::compose(q_err, q).cast<float>();
    const SunVectorMeas m0 = sun_three_largest(cfg, c);
    const SunVectorMeas m1 = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, alb, c, in, 1);
    const SunVectorMeas m2 = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, alb, c, in, 0);
    const SunVectorMeas m3 = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, alb_nofix, c, in, 1);
    const SunVectorMeas m4 = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, alb_uniform, c, in, 1);
    if (m0.flag != SunFlag::Ok || m1.flag != SunFlag::Ok || m2.flag != SunFlag::Ok || m3.flag != SunFlag::Ok ||
        m4.flag != SunFlag::Ok)
      continue;
    e_uni.push_back(math::rad2deg(angle_f(m4.s_B, s_B)));
    const SunVectorMeas m5 = sun_three_largest(cfg, c_dark);
    e_floor.push_back(m5.flag == SunFlag::Ok ? math::rad2deg(angle_f(m5.s_B, s_B)) : 180.0);
    e_nofix.push_back(math::rad2deg(angle_f(m3.s_B, s_B)));
    e_raw.push_back(math::rad2deg(angle_f(m0.s_B, s_B)));
    e_comp.push_back(math::rad2deg(angle_f(m1.s_B, s_B)));
    e_comp0.push_back(math::rad2deg(angle_f(m2.s_B, s_B)));
  }
  ASSERT_EQ(static_cast<int>(e_raw.size()), n_samples);
  using adcs::test_sun::percentile;
  const double p_raw = percentile(e_raw, 0.95), p_comp = percentile(e_comp, 0.95), p_c0 = percentile(e_comp0, 0.95);
  const double m_raw = percentile(e_raw, 1.0), m_comp = percentile(e_comp, 1.0);
  const double p_nofix = percentile(e_nofix, 0.95), m_nofix = percentile(e_nofix, 1.0);
  const double p_uni = percentile(e_uni, 0.95), m_uni = percentile(e_uni, 1.0);
  std::printf("  compensated without the albedo unit-norm fix: p95 %.3f max %.3f\n", p_nofix, m_nofix);
  std::printf("  compensated with the uniform onboard rho 0.3: p95 %.3f max %.3f\n", p_uni, m_uni);
  const double p_floor = percentile(e_floor, 0.95), m_floor = percentile(e_floor, 1.0);
  std::printf("  same attitudes without albedo (85 deg cut + noise): p95 %.3f max %.3f\n", p_floor, m_floor);
  std::printf("albedo-heavy arcs, n=%d: p95 uncomp %.3f deg max %.3f | comp(iter1) p95 %.3f max %.3f | comp(iter0) p95 %.3f\n",
              n_samples, p_raw, m_raw, p_comp, m_comp, p_c0);
  EXPECT_LE(p_comp, 0.5 * p_raw);
  EXPECT_GT(p_raw, 3.0);  // the arcs are albedo-heavy indeed
  adcs::test::report("G.sun.albedo_uncomp_p95_deg", p_raw, "deg", "info", true);
  adcs::test::report("G.sun.albedo_uncomp_max_deg", m_raw, "deg", "info", true);
  adcs::test::report("G.sun.albedo_comp_p95_deg", p_comp, "deg", "<= 0.5 x uncompensated p95", p_comp <= 0.5 * p_raw);
  adcs::test::report("G.sun.albedo_comp_max_deg", m_comp, "deg", "info", true);
  adcs::test::report("G.sun.albedo_comp_noiter_p95_deg", p_c0, "deg", "info (no re-alignment)", true);
  adcs::test::report("G.sun.albedo_comp_nofix_p95_deg", p_nofix, "deg", "info (without the albedo unit-norm fix)", true);
  adcs::test::report("G.sun.albedo_comp_nofix_max_deg", m_nofix, "deg", "info (without the albedo unit-norm fix)", true);
  adcs::test::report("G.sun.albedo_free_p95_deg", p_floor, "deg", "info (no albedo: the 85 deg cut and noise)", true);
  adcs::test::report("G.sun.albedo_comp_uniform_p95_deg", p_uni, "deg", "info (onboard uniform rho 0.3)", true);
  adcs::test::report("G.sun.albedo_comp_uniform_max_deg", m_uni, "deg", "info (onboard uniform rho 0.3)", true);
}

// The albedo unit-norm fix: the onboard ρ (0.3) is 50 % low against a uniform ρ = 0.45 truth
// (same geometry and grid, so the only error is the albedo residual). Sun 20° above the local
// horizon, body −x face 45° from nadir towards the Sun: it carries most of the albedo and its
// component is rebuilt from the other two faces (almost no albedo, both lit); the compensated
// vector without the fix keeps the residual.
TEST(Albedo, UnitNormFixRemovesTheResidualOfTheEarthFacingFace) {
  AlbedoConfig truth_cfg;
  truth_cfg.zonal = false;
  truth_cfg.reflectivity = 0.45f;
  AlbedoConfig onboard;  // uniform ρ 0.3
  onboard.zonal = false;
  AlbedoConfig onboard_nofix = onboard;
  onboard_nofix.norm_fix = false;
  SixFaceConfig cfg;
  cfg.unit_norm_fix = false;
  Vec3f n_B[kFaces];
  for (int f = 0; f < kFaces; ++f) n_B[f] = face_normal_B(f);
  const Vec3f r_N(7008.0f, 0.0f, 0.0f);  // nadir = −x_N
  // B axes in N (rows of dcm_BN): −x_B 45° between nadir and +y_N, z_B tilted 30° about y_B.
  const Vec3d xb(0.5 * std::sqrt(2.0), -0.5 * std::sqrt(2.0), 0.0), yb0(0.5 * std::sqrt(2.0), 0.5 * std::sqrt(2.0), 0.0);
  const Vec3d zb0(0, 0, 1);
  double worst_fix = 0.0, worst_nofix = 0.0;
  for (double tilt_deg : {20.0, 30.0, 40.0}) {
    const double t = math::deg2rad(tilt_deg);
    const Vec3d yb = std::cos(t) * yb0 + std::sin(t) * zb0, zb = xb.cross(yb);
    math::Mat3d dcm;
    dcm.row(0) = xb.transpose();
    dcm.row(1) = yb.transpose();
    dcm.row(2) = zb.transpose();
    const math::Quatf q = math::from_dcm<double>(dcm).cast<float>();
    const Vec3f s_N = Vec3d(std::sin(math::deg2rad(20.0)), std::cos(math::deg2rad(20.0)), 0.0).cast<float>();
    float a[kFaces];
    (void)predict_albedo(truth_cfg, r_N, s_N, q, n_B, kFaces, a);
    const Vec3f s_B = math::rotate(q, s_N);
    float c[kFaces];
    for (int f = 0; f < kFaces; ++f) {
      const float d = n_B[f].dot(s_B);
      c[f] = (d > static_cast<float>(kCut) ? d : 0.0f) + a[f];
    }
    AlbedoInputs in;
    in.r_N_km = r_N;
    in.sHat_N = s_N;
    in.q_BN = q;
    const SunVectorMeas m_fix = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, onboard, c, in, 1);
    const SunVectorMeas m_nofix = sun_six_compensated(cfg, SixFaceAlgo::ThreeLargest, onboard_nofix, c, in, 1);
    ASSERT_EQ(m_fix.flag, SunFlag::Ok);
    ASSERT_EQ(m_nofix.flag, SunFlag::Ok);
    ASSERT_EQ(m_fix.n_lit, 3);
    worst_fix = std::max(worst_fix, math::rad2deg(angle_f(m_fix.s_B, s_B.cast<double>())));
    worst_nofix = std::max(worst_nofix, math::rad2deg(angle_f(m_nofix.s_B, s_B.cast<double>())));
    std::printf("tilt %2.0f deg: albedo on -x %.4f, +y %.4f; error fix %.3f no fix %.3f deg; var_B x %.2e\n", tilt_deg,
                static_cast<double>(a[1]), static_cast<double>(a[2]), math::rad2deg(angle_f(m_fix.s_B, s_B.cast<double>())),
                math::rad2deg(angle_f(m_nofix.s_B, s_B.cast<double>())), static_cast<double>(m_fix.var_B[0]));
    EXPECT_GT(m_fix.var_B[0], 0.0f);  // the rebuilt axis: propagated from the other two, finite
    EXPECT_LT(m_fix.var_B[0], 0.01f);
  }
  EXPECT_GT(worst_nofix, 1.0);  // the residual is visible without the fix
  EXPECT_LT(worst_fix, 0.5 * worst_nofix);  // measured 0.75 vs 1.80°: the other faces keep ~0.01 of albedo
}

}  // namespace

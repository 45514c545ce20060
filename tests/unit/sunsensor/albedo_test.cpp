// Onboard albedo compensation (estimation/sunsensor/albedo_onboard.hpp) against a finer truth:
// the seed 001 Eq. 4.5–4.6 sum over a global latitude/longitude grid (2° × 2.5° in CI,
// 1° × 1.25° as the seed under ADCS_VERIFY=1) with a latitude- and longitude-varying
// reflectivity map, each cell a separate direction (no single-direction approximation),
// Earth radius 6378.137 km (onboard: 6371 km, uniform ρ = 0.3, 4 × 8 cap cells).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "estimation/sunsensor/albedo_pipeline.hpp"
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

/// Truth reflectivity map: bright poles, darker tropics, a longitude wave (land/ocean stand-in).
double rho_map(double lat, double lon) {
  const double s = std::sin(lat);
  return 0.18 + 0.40 * s * s + 0.05 * std::cos(lat) * std::cos(2.0 * lon);
}

class TruthAlbedo {
 public:
  TruthAlbedo(int nlat, int nlon, bool uniform = false) {
    const double re = 6378.137, dlat = math::kPi<double> / nlat, dlon = 2.0 * math::kPi<double> / nlon;
    for (int i = 0; i < nlat; ++i) {
      const double lat = -math::kPi<double> / 2 + (i + 0.5) * dlat;
      const double area = re * re * dlon * (std::sin(lat + dlat / 2) - std::sin(lat - dlat / 2));
      for (int j = 0; j < nlon; ++j) {
        const double lon = (j + 0.5) * dlon;
        n_.emplace_back(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
        a_.push_back(area * (uniform ? 0.3 : rho_map(lat, lon)));  // ρ A_c
      }
    }
    re_ = re;
  }
  /// Normalised albedo currents of sensors with normals n_N (N = Earth-fixed here), seed 001
  /// Eq. 4.5–4.6, and the total Σ E_c.
  double faces(const Vec3d& r, const Vec3d& s, const Vec3d* n_N, int n, double* out) const {
    for (int k = 0; k < n; ++k) out[k] = 0.0;
    double total = 0.0;
    for (std::size_t c = 0; c < n_.size(); ++c) {
      const double cs = n_[c].dot(s);
      if (cs <= 0.0) continue;
      const Vec3d d = r - re_ * n_[c];
      const double d2 = d.squaredNorm(), dn = std::sqrt(d2);
      const double cv = n_[c].dot(d) / dn;
      if (cv <= 0.0) continue;
      const double e = a_[c] * kEsun * cs * cv / (math::kPi<double> * d2);
      total += e;
      for (int k = 0; k < n; ++k) out[k] += e * std::max(0.0, -n_N[k].dot(d) / dn) / kEsun;
    }
    return total;
  }

 private:
  std::vector<Vec3d> n_;
  std::vector<double> a_;
  double re_ = 0.0;
};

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
  const TruthAlbedo fine(adcs::test::full_size() ? 180 : 90, adcs::test::full_size() ? 288 : 144, true);
  AlbedoConfig cfg;
  cfg.earth_radius_km = 6378.137f;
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
  const TruthAlbedo truth(full ? 180 : 60, full ? 288 : 96);
  const int n_samples = adcs::test::scaled(600, 10000);
  std::mt19937_64 eng(2024);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> ud(-1.0, 1.0);
  const double sigma_c = 0.5e-6 / 170e-6;
  SixFaceConfig cfg;
  cfg.unit_norm_fix = false;
  const AlbedoConfig alb;  // default: with the albedo unit-norm fix
  AlbedoConfig alb_nofix;
  alb_nofix.norm_fix = false;
  const Vec3d s_N = Vec3d(1.0, 0.2, 0.1).normalized();
  std::vector<double> e_raw, e_comp, e_comp0, e_nofix;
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
    float c[kFaces];
    for (int f = 0; f < kFaces; ++f) {
      const double d = face_normal_B(f).cast<double>().dot(s_B);
      c[f] = static_cast<float>((d > kCut ? d : 0.0) + a[f] + sigma_c * nd(eng));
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
    if (m0.flag != SunFlag::Ok || m1.flag != SunFlag::Ok || m2.flag != SunFlag::Ok || m3.flag != SunFlag::Ok) continue;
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
  std::printf("  compensated without the albedo unit-norm fix: p95 %.3f max %.3f\n", p_nofix, m_nofix);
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
}

// The albedo unit-norm fix: the onboard ρ (0.3) is 50 % low against a uniform ρ = 0.45 truth
// (same geometry and grid, so the only error is the albedo residual). Sun 20° above the local
// horizon, body −x face 45° from nadir towards the Sun: it carries most of the albedo and its
// component is rebuilt from the other two faces (almost no albedo, both lit); the compensated
// vector without the fix keeps the residual.
TEST(Albedo, UnitNormFixRemovesTheResidualOfTheEarthFacingFace) {
  AlbedoConfig truth_cfg;
  truth_cfg.reflectivity = 0.45f;
  const AlbedoConfig onboard;  // ρ 0.3
  AlbedoConfig onboard_nofix;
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

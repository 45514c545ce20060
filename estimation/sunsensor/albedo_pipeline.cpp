#include "estimation/sunsensor/albedo_pipeline.hpp"

#include <cmath>
#include <cstddef>

namespace adcs::est::sun {
namespace {

// Face (0..5) that gave component ax of s_B: the one on the side of its sign.
int face_of(const SunVectorMeas& m, int ax) { return 2 * ax + (m.s_B[ax] < 0.0f ? 1 : 0); }

// var_B += (k a)² per axis, a = the albedo subtracted from the face used on the axis (an axis
// without a lit face: the larger of its two faces).
void add_albedo_variance(const AlbedoConfig& alb, const float (&a)[kFaces], SunVectorMeas& m) {
  for (int ax = 0; ax < 3; ++ax) {
    const float lo = a[2 * static_cast<std::ptrdiff_t>(ax)], hi = a[2 * static_cast<std::ptrdiff_t>(ax) + 1];
    const float used = m.s_B[ax] == 0.0f ? (lo > hi ? lo : hi) : a[face_of(m, ax)];
    const float s = alb.rel_sigma * used;
    m.var_B[ax] += s * s;
  }
}

// Albedo unit-norm fix (ours, the seed 000 §5.3 constraint applied where it is well
// conditioned): the component whose face had the most albedo subtracted is the least
// reliable; if it is large (|s_k| ≥ fix_min_component) it is replaced by
// ±√(1 − s_i² − s_j²) from the absolute cosines of the other two faces (E_inc/E_cal known),
// with the propagated variance Σ s_i² var_i / s_k² (+ the 85° cut of a dark axis).
void albedo_norm_fix(const SixFaceConfig& cfg, const AlbedoConfig& alb, const float (&a)[kFaces],
                     const float (&cc)[kFaces], SunVectorMeas& m) {
  math::Vec3f v = math::Vec3f::Zero();
  int k = 0;
  float a_k = -1.0f;
  for (int ax = 0; ax < 3; ++ax) {
    if (m.s_B[ax] == 0.0f) continue;  // dark axis (cut): stays 0
    const int f = face_of(m, ax);
    v[ax] = (m.s_B[ax] < 0.0f ? -cc[f] : cc[f]) / cfg.e_ratio;
    if (a[f] > a_k) {
      a_k = a[f];
      k = ax;
    }
  }
  if (!alb.norm_fix || a_k < alb.fix_min_albedo) return;
  const float rest = v.squaredNorm() - v[k] * v[k];
  const float sk2 = 1.0f - rest;
  if (!(sk2 >= alb.fix_min_component * alb.fix_min_component)) return;
  const float sk = std::sqrt(sk2);
  float var = 0.0f;
  for (int ax = 0; ax < 3; ++ax) {
    if (ax == k) continue;
    if (v[ax] == 0.0f) {
      const float d = 0.5f * cfg.lit_cos * cfg.lit_cos / sk;  // error of setting a cut s_i = 0
      var += d * d / 3.0f;
    } else {
      var += v[ax] * v[ax] * m.var_B[ax] / sk2;
    }
  }
  v[k] = v[k] < 0.0f ? -sk : sk;
  m.s_B = v.normalized();
  m.var_B[k] = var;
}

}  // namespace

SunVectorMeas sun_six(const SixFaceConfig& cfg, SixFaceAlgo algo, const float (&c)[kFaces]) {
  switch (algo) {
    case SixFaceAlgo::Standard: return sun_standard(cfg, c);
    case SixFaceAlgo::MaxCurrent: return sun_max_current(cfg, c);
    case SixFaceAlgo::ThreeLargest: break;
  }
  return sun_three_largest(cfg, c);
}

SunVectorMeas sun_six_compensated(const SixFaceConfig& cfg, SixFaceAlgo algo, const AlbedoConfig& alb,
                                  const float (&c)[kFaces], const AlbedoInputs& in, int iterations) {
  math::Vec3f n_B[kFaces];
  for (int f = 0; f < kFaces; ++f) n_B[f] = face_normal_B(f);
  math::Quatf q = in.q_BN;
  SunVectorMeas m;
  iterations = iterations < 0 ? 0 : (iterations > 4 ? 4 : iterations);
  for (int it = 0; it <= iterations; ++it) {
    float a[kFaces];
    (void)predict_albedo(alb, in.r_N_km, in.sHat_N, q, n_B, kFaces, a);
    float cc[kFaces];
    for (int f = 0; f < kFaces; ++f) cc[f] = c[f] - a[f];
    m = sun_six(cfg, algo, cc);
    if (m.flag != SunFlag::Ok) return m;
    add_albedo_variance(alb, a, m);
    albedo_norm_fix(cfg, alb, a, cc, m);
    q = align_sun(q, in.sHat_N, m.s_B);
  }
  return m;
}

SunVectorMeas sun_tilted_compensated(const TiltedConfig& cfg, const math::Vec3f (&n)[kTiltedCells],
                                     const AlbedoConfig& alb, const float (&c)[kTiltedCells],
                                     const AlbedoInputs& in, int iterations) {
  math::Quatf q = in.q_BN;
  SunVectorMeas m;
  iterations = iterations < 0 ? 0 : (iterations > 4 ? 4 : iterations);
  for (int it = 0; it <= iterations; ++it) {
    float a[kTiltedCells];
    (void)predict_albedo(alb, in.r_N_km, in.sHat_N, q, n, kTiltedCells, a);
    float cc[kTiltedCells];
    for (int k = 0; k < kTiltedCells; ++k) cc[k] = c[k] - a[k];
    m = sun_tilted(cfg, n, cc);
    if (m.flag != SunFlag::Ok) return m;
    q = align_sun(q, in.sHat_N, m.s_B);
  }
  return m;
}

}  // namespace adcs::est::sun

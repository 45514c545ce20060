#include "estimation/sunsensor/six_face_sun.hpp"

#include <cmath>
#include <cstddef>

namespace adcs::est::sun {
namespace {

float lit_or_zero(const SixFaceConfig& cfg, float c) { return c > cfg.lit_cos ? c : 0.0f; }

// Flags common to every algorithm; v is the (scaled) vector before normalisation.
SunVectorMeas finish(const SixFaceConfig& cfg, const float (&c)[kFaces], math::Vec3f v, int n_lit,
                     bool three_axes) {
  SunVectorMeas m;
  m.sigma_rad = cfg.sigma_rad;
  m.n_lit = static_cast<std::uint8_t>(n_lit);
  float c_max = 0.0f;
  for (float x : c) c_max = x > c_max ? x : c_max;
  if (c_max < cfg.eclipse_cos) {
    m.flag = SunFlag::Eclipse;
    return m;
  }
  if (n_lit < cfg.min_lit) {
    m.flag = SunFlag::TooFewLit;
    return m;
  }
  v /= cfg.e_ratio;
  if (cfg.unit_norm_fix && three_axes) v = unit_norm_fix(v);
  const float n = v.norm();
  if (!(n > 1e-6f)) {
    m.flag = SunFlag::Degenerate;
    return m;
  }
  m.s_B = v / n;
  // Per-axis variance: a component from a lit face has the current noise; an axis without a
  // lit face was set to 0 while its true value lies in (−lit_cos, lit_cos): uniform, a²/3.
  const float var_lit = cfg.component_sigma * cfg.component_sigma;
  for (int a = 0; a < 3; ++a) m.var_B[a] = var_lit + (v[a] == 0.0f ? cfg.lit_cos * cfg.lit_cos / 3.0f : 0.0f);
  m.flag = SunFlag::Ok;
  return m;
}

}  // namespace

bool normalise_faces(const ChannelCal (&cal)[kFaces], const float (&i_A)[kFaces],
                     const float (&t_C)[kFaces], TempModel model, float (&c)[kFaces]) {
  bool sat = false;
  for (int f = 0; f < kFaces; ++f) {
    const NormalisedCurrent r = normalise_current(cal[f], i_A[f], t_C[f], model);
    c[f] = r.c;
    sat = sat || r.saturated;
  }
  return sat;
}

SunVectorMeas sun_max_current(const SixFaceConfig& cfg, const float (&c)[kFaces]) {
  math::Vec3f v = math::Vec3f::Zero();
  int n_lit = 0;
  for (int a = 0; a < 3; ++a) {
    const float p = lit_or_zero(cfg, c[2 * static_cast<std::ptrdiff_t>(a)]);
    const float m = lit_or_zero(cfg, c[2 * static_cast<std::ptrdiff_t>(a) + 1]);
    v[a] = p > m ? p : -m;  // seed 000 §3.8 maximum-current rule
    n_lit += v[a] != 0.0f ? 1 : 0;
  }
  return finish(cfg, c, v, n_lit, n_lit == 3);
}

SunVectorMeas sun_standard(const SixFaceConfig& cfg, const float (&c)[kFaces]) {
  math::Vec3f v;
  int n_lit = 0;
  for (int a = 0; a < 3; ++a) {
    v[a] = lit_or_zero(cfg, c[2 * static_cast<std::ptrdiff_t>(a)]) - lit_or_zero(cfg, c[2 * static_cast<std::ptrdiff_t>(a) + 1]);  // seed 000 §3.8
    n_lit += v[a] != 0.0f ? 1 : 0;
  }
  return finish(cfg, c, v, n_lit, n_lit == 3);
}

SunVectorMeas sun_three_largest(const SixFaceConfig& cfg, const float (&c)[kFaces]) {
  int idx[3] = {-1, -1, -1};  // the three largest currents, descending (seed 001 §3.1.3)
  for (int k = 0; k < 3; ++k) {
    for (int f = 0; f < kFaces; ++f) {
      const bool taken = f == idx[0] || f == idx[1];
      if (!taken && (idx[k] < 0 || c[f] > c[idx[k]])) idx[k] = f;
    }
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      if ((idx[a] ^ 1) == idx[b]) return sun_max_current(cfg, c);  // opposite pair: see header
    }
  }
  math::Vec3f v = math::Vec3f::Zero();
  int n_lit = 0;
  for (int f : idx) {
    const float x = lit_or_zero(cfg, c[f]);
    v += x * face_normal_B(f);
    n_lit += x > 0.0f ? 1 : 0;
  }
  return finish(cfg, c, v, n_lit, n_lit == 3);
}

math::Vec3f unit_norm_fix(const math::Vec3f& v) {
  int k = 0;
  for (int a = 1; a < 3; ++a) k = std::fabs(v[a]) < std::fabs(v[k]) ? a : k;
  const float rest = v.squaredNorm() - v[k] * v[k];
  if (rest >= 1.0f) return v;  // the other two already exceed unit norm: leave as measured
  math::Vec3f out = v;
  out[k] = std::copysign(std::sqrt(1.0f - rest), v[k]);  // seed 000 §5.3
  return out;
}

}  // namespace adcs::est::sun

#include "estimation/sunsensor/tilted_cell_sun.hpp"

#include <cmath>

namespace adcs::est::sun {
namespace {

using math::Vec3f;

float mismatch(const TiltedConfig& cfg, const Vec3f (&n)[kTiltedCells], const float (&c)[kTiltedCells],
               const Vec3f& s) {
  float e = 0.0f;
  for (int k = 0; k < kTiltedCells; ++k) {
    const float p = n[k].dot(s);
    const float d = (p > cfg.lit_cos ? p : 0.0f) - (c[k] > cfg.lit_cos ? c[k] : 0.0f);
    e += d * d;
  }
  return e;
}

// Least squares over the cells the solution s predicts lit (normal equations, 3×3).
Vec3f refine_ls(const TiltedConfig& cfg, const Vec3f (&n)[kTiltedCells], const float (&c)[kTiltedCells],
                const Vec3f& s) {
  math::Mat3f a = math::Mat3f::Zero();
  Vec3f b = Vec3f::Zero();
  int used = 0;
  for (int k = 0; k < kTiltedCells; ++k) {
    if (n[k].dot(s) > cfg.refine_cos && c[k] > cfg.refine_cos) {
      a += n[k] * n[k].transpose();
      b += n[k] * c[k];
      ++used;
    }
  }
  if (used < 3 || std::fabs(a.determinant()) < 1e-3f) return s;
  const Vec3f x = a.inverse() * b;
  const float nx = x.norm();
  return nx > 1e-6f ? Vec3f(x / nx) : s;
}

}  // namespace

void tilted_normals(float i, Vec3f (&n)[kTiltedCells]) {
  const float c = std::cos(i), s = std::sin(i);
  const Vec3f v[kTiltedCells] = {{c, 0, s},  {c, 0, -s},  {s, c, 0},   {-s, c, 0},
                                 {0, s, c},  {0, -s, c},  {-c, 0, s},  {-c, 0, -s},
                                 {s, -c, 0}, {-s, -c, 0}, {0, s, -c},  {0, -s, -c}};
  for (int k = 0; k < kTiltedCells; ++k) n[k] = v[k];
}

bool grubin(const Vec3f& n_i, float c_i, const Vec3f& n_j, float c_j, Vec3f& s_plus, Vec3f& s_minus) {
  const float d = n_i.dot(n_j);
  const float den = 1.0f - d * d;
  if (den < 1e-4f) return false;
  const float x = (c_i - d * c_j) / den;
  const float y = (c_j - d * c_i) / den;
  float rad = (1.0f - x * c_i - y * c_j) / den;
  if (rad < -0.02f) return false;  // cones do not intersect (beyond noise)
  rad = rad > 0.0f ? rad : 0.0f;
  const float z = std::sqrt(rad);
  const Vec3f cc = n_i.cross(n_j);
  s_plus = x * n_i + y * n_j + z * cc;
  s_minus = x * n_i + y * n_j - z * cc;
  return true;
}

SunVectorMeas sun_tilted(const TiltedConfig& cfg, const Vec3f (&n)[kTiltedCells], const float (&c)[kTiltedCells]) {
  SunVectorMeas m;
  m.sigma_rad = cfg.sigma_rad;
  int i = 0, n_lit = 0;
  for (int k = 0; k < kTiltedCells; ++k) {
    i = c[k] > c[i] ? k : i;
    n_lit += c[k] > cfg.lit_cos ? 1 : 0;
  }
  m.n_lit = static_cast<std::uint8_t>(n_lit);
  if (c[i] < cfg.eclipse_cos) {
    m.flag = SunFlag::Eclipse;
    return m;
  }
  int j = -1;
  float best = 0.0f;
  for (int k = 0; k < kTiltedCells; ++k) {
    if (k == i || c[k] <= cfg.lit_cos) continue;
    const float w = c[k] * n[i].cross(n[k]).norm();
    if (w > best) {
      best = w;
      j = k;
    }
  }
  if (n_lit < 3 || j < 0) {
    m.flag = SunFlag::TooFewLit;
    return m;
  }
  const float ci = c[i] > 1.0f ? 1.0f : c[i];
  const float cj = c[j] > 1.0f ? 1.0f : c[j];
  Vec3f sp, sm;
  if (!grubin(n[i], ci, n[j], cj, sp, sm)) {
    m.flag = SunFlag::Degenerate;
    return m;
  }
  Vec3f s = mismatch(cfg, n, c, sp) <= mismatch(cfg, n, c, sm) ? sp : sm;
  s.normalize();
  if (cfg.refine) s = refine_ls(cfg, n, c, s);
  m.s_B = s;
  m.flag = SunFlag::Ok;
  return m;
}

}  // namespace adcs::est::sun

#include "estimation/attitude/mag_alignment.hpp"

#include <cmath>

#include "estimation/attitude/small_cholesky.hpp"

namespace adcs::est {

bool MagAlignment::add(const math::Vec3f& m_B_nT, const math::Vec3f& bias_B_nT, const math::Vec3f& b_N_nT,
                       const math::Vec3f& s_B, const math::Vec3f& s_N) {
  const math::Vec3f m = m_B_nT - bias_B_nT;
  const float nm = m.norm(), nb = b_N_nT.norm(), ns = s_B.norm(), nn = s_N.norm();
  if (!(nm > 1.0f) || !(nb > 1.0f) || !(ns > 0.5f) || !(nn > 0.5f) || !std::isfinite(nm + nb + ns + nn)) return false;
  const math::Vec3f u = m / nm, sb = s_B / ns;
  const math::Vec3f h = u.cross(sb);  // ∂z/∂δ
  if (h.norm() < cfg_.min_lever) return false;
  const float z = sb.dot(u) - (s_N / nn).dot(b_N_nT / nb);
  if (!(std::fabs(z) <= cfg_.max_abs_z)) return false;
  info_ += h * h.transpose();
  rhs_ += h * z;
  ++n_;
  return true;
}

void MagAlignment::solve(TimeUs now_us) {
  if (n_ < cfg_.min_samples) return;
  math::Mat3f lo;
  if (!cholesky_lower<float, 3>(info_, lo)) return;
  const math::Mat3f cov = cholesky_solve<float, 3, 3>(lo, math::Mat3f(math::Mat3f::Identity()));
  const math::Vec3f d = cholesky_solve<float, 3, 1>(lo, math::Mat<float, 3, 1>(rhs_));
  for (int i = 0; i < 3; ++i) sigma_[i] = cfg_.z_sigma * std::sqrt(std::fmax(cov(i, i), 0.0f));
  if (!(sigma_.maxCoeff() <= cfg_.max_sigma_rad) || !(d.norm() <= cfg_.max_abs_rad)) return;
  delta_.value = d;
  delta_.t_us = now_us;
  delta_.valid = true;
}

math::Vec3f MagAlignment::correct(const math::Vec3f& m_B_nT, const math::Vec3f& bias_B_nT) const {
  if (!delta_.valid) return m_B_nT;
  return m_B_nT - delta_.value.cross(m_B_nT - bias_B_nT);
}

void MagAlignment::reset() {
  info_.setZero();
  rhs_.setZero();
  n_ = 0;
  sigma_ = math::Vec3f::Constant(1.0f);
  delta_.value.setZero();
  delta_.t_us = 0;
  delta_.valid = false;
}

}  // namespace adcs::est

// Residual-dipole recursive least squares (header: equation (1) and the RLS recursion).
#include "estimation/attitude/residual_dipole.hpp"

#include <cmath>

namespace adcs::est {

namespace {

// Closed-form 3×3 inverse (adjugate / determinant); false when det ≤ det_min.
bool inverse3(const math::Mat3f& a, float det_min, math::Mat3f& inv) {
  math::Mat3f adj;
  adj(0, 0) = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  adj(0, 1) = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
  adj(0, 2) = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  adj(1, 0) = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  adj(1, 1) = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
  adj(1, 2) = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
  adj(2, 0) = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  adj(2, 1) = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  adj(2, 2) = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  const float det = a(0, 0) * adj(0, 0) + a(0, 1) * adj(1, 0) + a(0, 2) * adj(2, 0);
  if (!(det > det_min) || !std::isfinite(det)) return false;
  inv = adj / det;
  return true;
}

}  // namespace

void ResidualDipoleRls::reset() {
  a_.setZero();
  z_.setZero();
  snap_mAm2_.setZero();
  snap_valid_ = false;
  window_n_ = 0;
  est_ = ResidualDipoleEstimate{};
}

bool ResidualDipoleRls::update(const math::Vec3f& tau_B_nNm, const math::Vec3f& b_B_uT) {
  const float b2 = b_B_uT.squaredNorm();
  if (!tau_B_nNm.allFinite() || !b_B_uT.allFinite() || b2 < cfg_.b_min_uT * cfg_.b_min_uT ||
      tau_B_nNm.cwiseAbs().maxCoeff() > cfg_.tau_max_nNm) {
    ++est_.skipped;
    return false;
  }
  // A = λA + |b|² I − b bᵀ (= H^T H for H = −[b×]),  z = λz + b × τ (= H^T τ).
  a_ = cfg_.forgetting * a_ + b2 * math::Mat3f::Identity() - b_B_uT * b_B_uT.transpose();
  z_ = cfg_.forgetting * z_ + b_B_uT.cross(tau_B_nNm);
  ++est_.samples;
  const float tr3 = a_.trace() / 3.0F;
  math::Mat3f inv;
  if (inverse3(a_, cfg_.det_rel_min * tr3 * tr3 * tr3, inv)) {
    const math::Vec3f m_mAm2 = inv * z_;
    const float sigma_mAm2 = cfg_.sigma_tau_nNm * std::sqrt(inv.trace() > 0.0F ? inv.trace() : 0.0F);
    est_.m_B = m_mAm2 * 1e-3F;
    est_.sigma_Am2 = sigma_mAm2 * 1e-3F;
    est_.valid = m_mAm2.allFinite() && sigma_mAm2 <= cfg_.valid_sigma_mAm2;
  } else {
    est_.valid = false;
    est_.sigma_Am2 = 0.0F;
  }
  if (!est_.valid) {
    est_.converged = false;
    snap_valid_ = false;
    window_n_ = 0;
    return true;
  }
  if (++window_n_ >= cfg_.conv_window) {
    const math::Vec3f m_mAm2 = est_.m_B * 1e3F;
    est_.converged = snap_valid_ && (m_mAm2 - snap_mAm2_).norm() <= cfg_.conv_tol_mAm2 &&
                     m_mAm2.norm() <= cfg_.m_max_mAm2;
    snap_mAm2_ = m_mAm2;
    snap_valid_ = true;
    window_n_ = 0;
  }
  return true;
}

}  // namespace adcs::est

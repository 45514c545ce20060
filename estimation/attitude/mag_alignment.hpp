// Onboard magnetometer-to-body alignment from the Sun–field angle (issue G: the seed's 1°
// magnetometer displacement is the largest error left about the Sun axis, docs/ATTITUDE.md
// "Session 5"). Attitude-independent: the angle between the Sun and the field is the same in
// N and in B, so with a small misalignment δ (m_meas = (I + [δ×]) m_true + b)
//   z = ŝ_B · û − ŝ_N · b̂_N ≈ δ · (û × ŝ_B),   û = (m − b̂) / |m − b̂|,
// one scalar equation per sample, linear in δ (Shuster's dot-product invariance; see also
// Alonso & Shuster 2002 for the attitude-independent magnetometer calibration). Normal
// equations accumulate over the accurate samples (the caller gates: three lit faces, filter
// trusted so b̂ has converged); δ is valid once the information bounds its 1σ per axis.
// Correction of a raw sample with the bias estimate b̂: m' = m − δ × (m − b̂) (first order).
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/math/types.hpp"

namespace adcs::est {

struct MagAlignmentConfig {
  float min_lever = 0.3f;           //!< [-] |û × ŝ_B| below this: sample skipped (no information)
  float z_sigma = 0.05f;            //!< [-] 1σ of z per sample (magnetometer 3°, seed §6.3.3)
  float max_sigma_rad = 0.0035f;    //!< [rad] valid when every axis' 1σ is below (0.2°)
  float max_abs_rad = 0.087f;       //!< [rad] |δ| beyond 5°: refused (not a mounting error)
  float max_abs_z = 0.2f;           //!< [-] |z| beyond: outlier (wrong bias, albedo, saturation)
  std::uint32_t min_samples = 600;  //!< at least this many samples before a solution
};

class MagAlignment {
 public:
  explicit MagAlignment(const MagAlignmentConfig& c = MagAlignmentConfig{}) : cfg_(c) {}
  /// One sample: raw field m_B (bias included) [nT], bias estimate [nT], model field b_N [nT],
  /// measured and model Sun directions. Returns false if skipped (degenerate or outlier).
  bool add(const math::Vec3f& m_B_nT, const math::Vec3f& bias_B_nT, const math::Vec3f& b_N_nT,
           const math::Vec3f& s_B, const math::Vec3f& s_N);
  /// Solves the normal equations (call at a low rate, e.g. once per step); the estimate keeps
  /// its last valid value when the solve is refused.
  void solve(TimeUs now_us);
  const Stamped<math::Vec3f>& delta() const { return delta_; }  //!< [rad] δ, valid when trusted
  const math::Vec3f& sigma_rad() const { return sigma_; }        //!< [rad] 1σ per axis (last solve)
  std::uint32_t samples() const { return n_; }
  /// m' = m − δ × (m − b̂) with the valid δ; m unchanged otherwise.
  math::Vec3f correct(const math::Vec3f& m_B_nT, const math::Vec3f& bias_B_nT) const;
  void reset();

 private:
  MagAlignmentConfig cfg_;
  math::Mat3f info_ = math::Mat3f::Zero();  // Σ h hᵀ
  math::Vec3f rhs_ = math::Vec3f::Zero();   // Σ h z
  std::uint32_t n_ = 0;
  math::Vec3f sigma_ = math::Vec3f::Constant(1.0f);
  Stamped<math::Vec3f> delta_{math::Vec3f::Zero(), 0, false};
};

}  // namespace adcs::est

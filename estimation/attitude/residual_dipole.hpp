// Onboard estimate of the residual magnetic dipole m_res_B (issue H, docs/POINTING.md
// "Session 5: residual dipole estimate"). The spacecraft carries a body-fixed dipole besides
// the permanent magnet (seed 001 §2.5.4: up to 0.001 A m²) that the attitude filter's dynamics
// model does not know. Its torque appears as the rate correction of the UKF: with the a-priori
// rate ω⁻ (dynamics with the known torques, seed Table 6.1 step 1.5) and the posterior ω⁺,
//   τ_k = J (ω⁺_k − ω⁻_k) / Δt + m_fed,k × b_k ≈ m_res × b_k = −[b_k×] m_res      (1)
// (Euler's equation J ω̇ = τ_known + m_res × b, Wie 2008 Eq. 6.1; m_fed,k is the part of the
// estimate the filter's model already had in step k, added back so that (1) measures the
// whole residual whatever is fed back). Three unknowns, a linear regression with the
// regressor H_k = −[b_k×]; recursive least squares in information form with exponential
// forgetting λ (Ljung & Söderström 1983, §2.6; Åström & Wittenmark, Adaptive Control §2.2):
//   A_k = λ A_{k−1} + H_kᵀH_k = λ A_{k−1} + |b_k|² I − b_k b_kᵀ,
//   z_k = λ z_{k−1} + H_kᵀ τ_k = λ z_{k−1} + b_k × τ_k,
//   m̂_k = A_k⁻¹ z_k,   P_k = σ_τ² A_k⁻¹ (covariance for white τ noise of 1σ σ_τ per axis).
// One field direction gives rank 2 (the dipole component along b makes no torque): the
// estimate needs the field to turn in B (a polar orbit turns it twice an orbit). Valid: A
// well conditioned and √trace P ≤ valid_sigma; converged: valid and m̂ moved less than
// conv_tol over the last conv_window samples (checked at the end of each window) and
// |m̂| ≤ m_max. Units inside: τ in nN m, b in µT, m in mA m² (τ[nN m] = m[mA m²] × b[µT]).
// Float, fixed size, no heap, O(1) per sample.
#pragma once
#include <cstdint>

#include "common/math/types.hpp"

namespace adcs::est {

struct ResidualDipoleConfig {
  float forgetting = 0.9999F;        //!< [-] λ per sample (1 Hz): memory 1/(1−λ) = 10 000 s ≈ 1.7 orbits
  float sigma_tau_nNm = 60.0F;       //!< [nN m] 1σ of one sample of (1) per axis (ADCS2 UKF, measured)
  float b_min_uT = 5.0F;             //!< [µT] samples with a weaker field are skipped
  //! [nN m] |τ_k| above this: a blunder, skipped. The gyro-residual difference in the sample
  //! carries the gyro noise (1σ ≈ 1.5e-3 rad/s per 1 s step, J/Δt times that ≈ 3000 nN m);
  //! it telescopes in the sums, so only blunders beyond ≈ 7σ are refused.
  float tau_max_nNm = 20000.0F;
  float valid_sigma_mAm2 = 0.08F;    //!< [mA m²] √trace P at or below this: valid
  float conv_tol_mAm2 = 0.05F;       //!< [mA m²] movement over one window for "converged"
  std::uint32_t conv_window = 600;   //!< [samples] convergence check window
  float m_max_mAm2 = 2.0F;           //!< [mA m²] larger estimates are not trusted (seed: ≤ 1)
  float det_rel_min = 1e-4F;         //!< [-] det A / (trace A / 3)³ below this: singular
};

struct ResidualDipoleEstimate {
  math::Vec3f m_B = math::Vec3f::Zero();  //!< [A m²] estimate (last solvable)
  float sigma_Am2 = 0.0F;                 //!< [A m²] √trace P (0 while not solvable)
  bool valid = false;                     //!< solvable and σ ≤ valid_sigma
  bool converged = false;                 //!< valid and settled (use it)
  std::uint32_t samples = 0;              //!< samples taken since reset
  std::uint32_t skipped = 0;              //!< samples refused (weak field, outlier, non-finite)
};

class ResidualDipoleRls {
 public:
  explicit ResidualDipoleRls(const ResidualDipoleConfig& cfg = ResidualDipoleConfig{}) : cfg_(cfg) {}
  void configure(const ResidualDipoleConfig& cfg) {
    cfg_ = cfg;
    reset();
  }
  void reset();
  /// One sample of (1): tau_B_nNm the unmodelled torque (nN m), b_B_uT the field (µT), both in
  /// B. Returns false (and counts a skip) for a weak field, an outlier or non-finite input.
  bool update(const math::Vec3f& tau_B_nNm, const math::Vec3f& b_B_uT);
  const ResidualDipoleEstimate& estimate() const { return est_; }
  const ResidualDipoleConfig& config() const { return cfg_; }

 private:
  ResidualDipoleConfig cfg_{};
  math::Mat3f a_ = math::Mat3f::Zero();   // information matrix Σ λ^(k−i) H_iᵀ H_i  [µT²]
  math::Vec3f z_ = math::Vec3f::Zero();   // Σ λ^(k−i) H_iᵀ τ_i                     [µT nN m]
  math::Vec3f snap_mAm2_ = math::Vec3f::Zero();
  bool snap_valid_ = false;
  std::uint32_t window_n_ = 0;
  ResidualDipoleEstimate est_{};
};

}  // namespace adcs::est

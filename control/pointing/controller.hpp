// Magnetorquer-only three-axis pointing controller (issue H; stability argument in
// docs/POINTING.md).
//   q_BR = attitude_error(q_BN, q_RN), δθ = 2 vec(q_BR) (w ≥ 0),
//   ω_BR_B = ω_BN_B − C_BR ω_RN_R,
//   τ_des = −k_p δθ − k_d ω_BR_B + ω_BN × J ω_BN + J (C_BR ω̇_RN_R − ω_BR × C_BR ω_RN_R)
//           (with rate_limit_rad_s > 0: −k_p δθ → k_d sat(−(k_p/k_d) δθ), a clamped rate command)
//           − τ_gg,  τ_gg = 3 μ/|r|³ r̂_B × J r̂_B (gravity gradient, Wie 2008 Eq. 6.30; the
//           Table B.2 inertia makes nadir pointing pitch-unstable under τ_gg, J_x < J_z)
//   m_des = b × τ_des / |b|²  (the torque m × b is then the part of τ_des ⊥ b;
//           Lovera & Astolfi, Automatica 40 (2004) 1405, Eq. 7)
//   m_coil = (m_des − m_pm_B − m_res_B) / duty  (cancels the permanent magnet, Table 3.6, the
//           onboard residual-dipole estimate PointingInput::m_res_B when given, and the
//           on-time average: the coils realise duty · m_coil over a period),
//   then scaled by one factor so that |m_coil,i| ≤ m_max,i on every axis (the direction, hence
//   the ⊥-b property, is kept).
// Units: b in uT, m in A m², τ in N m.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

struct PointingConfig {
  float kp = 0.0F;                           //!< [N m/rad] proportional gain
  float kd = 0.0F;                           //!< [N m s/rad] derivative gain
  Vec3f inertia_B = Vec3f::Zero();           //!< [kg m²] principal inertia (feedforward)
  Vec3f m_pm_B = Vec3f::Zero();              //!< [A m²] permanent-magnet dipole, compensated
  Vec3f m_max_B = Vec3f::Zero();             //!< [A m²] per-axis coil limit
  float duty = 1.0F;                         //!< [-] coil on-time fraction of the period
  float b_min_uT = 1.0F;                     //!< [uT] below: no command (field unknown)
  bool compensate_gg = true;                 //!< subtract the gravity-gradient torque
  //! [N m/(rad s)] integral gain per body axis on δθ (PointingIntegral; 0: PD). Removes the
  //! part of the disturbance that is constant in B (drag and solar pressure about the pitch
  //! axis in nadir pointing).
  Vec3f ki_B = Vec3f::Zero();
  float integral_max_Nm = 0.0F;              //!< [N m] per-axis clamp of the integral torque
  float integral_window_rad = 0.0F;          //!< [rad] integrate only while the error is below
  //! [rad/s] > 0: the proportional term acts as a rate command −(k_p/k_d) δθ clamped to this
  //! norm (large errors closed at a bounded rate); 0: plain PD
  float rate_limit_rad_s = 0.0F;

  /// Designed preset: Table B.2 inertia, magnet 0.003 A m² along −z (Table 3.6),
  /// m_max = 0.0222 A m² (control/bdot presets, Table 3.8), duty 0.88, gains of
  /// docs/POINTING.md.
  static PointingConfig designed();
  /// Ground-station pass preset (docs/POINTING.md "Session 6: passes"): designed() with a
  /// high-bandwidth PD, ω_n = 0.04 rad/s, ζ = 0.8 on the Table B.2 inertia (k_p = J ω_n²,
  /// k_d = 2ζJω_n), no integral, the relative rate command clamped to 0.3°/s. Outside the
  /// averaging bound: meant for the minutes of a pass, where the reference turns at up to
  /// 0.72°/s (§6.6.2), not for a hold over orbits.
  static PointingConfig tracking();
};

struct PointingInput {
  Quatf q_BN{};                          //!< attitude estimate
  Vec3f omega_BN_B = Vec3f::Zero();      //!< [rad/s] body rate estimate
  Vec3f b_B_uT = Vec3f::Zero();          //!< [uT] field in B (measured)
  Vec3f r_N_km = Vec3f::Zero();          //!< [km] position (gravity-gradient compensation)
  //! [A m²] estimated residual dipole in B (est::ResidualDipoleRls via EstimationTask),
  //! compensated with m_pm_B; zero when no converged estimate exists
  Vec3f m_res_B = Vec3f::Zero();
  bool r_valid = false;                  //!< r_N_km usable; false: no τ_gg compensation
  TimeUs t_us = 0;                       //!< [us]
  bool valid = false;                    //!< attitude, rate and field usable
};

struct PointingOutput {
  Stamped<Vec3f> m_B{};                  //!< [A m²] coil dipole command; valid=false: zero
  Vec3f tau_des_B = Vec3f::Zero();       //!< [N m] desired torque before projection
  float error_rad = 0.0F;                //!< [rad] angle of q_BR
  std::uint8_t saturated_axes = 0;       //!< bit i: axis i at its limit after scaling
  bool linear = false;                   //!< lqr_pointing_step: the LQR acted (not the PD)
};

/// Integral state of pointing_step (one per reference; reset() on entry or a reference change).
struct PointingIntegral {
  Vec3f tau_i_B = Vec3f::Zero();         //!< [N m] −k_i ∫ δθ dt, clamped per axis
  TimeUs last_t_us = 0;
  bool started = false;
  void reset() {
    tau_i_B.setZero();
    started = false;
  }
};

/// Validates a configuration (gains ≥ 0, inertia > 0, 0 < duty ≤ 1, m_max ≥ 0).
[[nodiscard]] Status validate(const PointingConfig& cfg);

/// Coil dipole from the desired total dipole m_des (⊥ b): m = (m_des − m_pm − m_res) / duty
/// (the magnet and the estimated residual dipole cancelled), scaled by one factor so that
/// |m_i| ≤ m_max_i (direction kept); sets out.m_B (valid) and out.saturated_axes (bit i: axis i
/// at its limit). Shared by pointing_step and lqr_pointing_step (lqr.hpp).
void set_coil_dipole(const PointingConfig& cfg, const PointingInput& in, const Vec3f& m_des, PointingOutput& out);

/// One control step. Invalid input or reference, or |b| < b_min: zero dipole, valid=false.
/// integ (optional): the integral state, advanced by the time since its last step (≤ 10 s).
[[nodiscard]] PointingOutput pointing_step(const PointingConfig& cfg, const PointingInput& in,
                                           const StampedReference& ref, PointingIntegral* integ = nullptr);

}  // namespace adcs::control::pointing

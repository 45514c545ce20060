// Time-varying (receding-horizon) LQR for magnetorquer-only nadir pointing (issue H, session 5;
// derivation and measurements in docs/POINTING.md "Session 5: time-varying LQR").
//
// Linearised about the orbit frame O (nadir reference, B ≈ O), state x = (δθ, δω):
//   δθ = 2 vec(q_BR), δω = ω_BR_B = ω_BN_B − C_BR ω_RN_R, ω_RN_R = w0 = (0, −n, 0):
//   δθ̇ = δω,
//   J δω̇ = K_θ δθ + K_ω δω + τ,   τ = m × b = −[b×] m,
//   K_ω = −J[w0×] − [w0×]J + [(J w0)×],
//   K_θ = (−[w0×]J + [(J w0)×]) [w0×] + 3n² ([r̂×]J[r̂×] − [(J r̂)×][r̂×]),  r̂_O = (0, 0, −1)
// (Euler's equation J ω̇ = −ω × Jω + τ_gg + τ with ω = δω + w0 + w0 × δθ, Wie 2008 Eq. 6.30 for
// τ_gg); A is checked against a finite difference of the nonlinear truth in
// tests/unit/pointing/lqr_test.cpp. B(t) = [0; J⁻¹(−[b_O(t)×])] varies with the field along the
// orbit (Psiaki 2001, J. Guid. Control Dyn. 24(2) 386; Wiśniewski 1996, Aalborg).
// Zero-order hold over h: Φ = e^{Ah}, Γ_k = (∫₀ʰ e^{As} ds) B_k (truncated series, |A h| ≲ 0.02).
// Backward Riccati sweep from the end of the horizon (P_N = Q):
//   K_k = (R + Γ_kᵀ P Γ_k)⁻¹ Γ_kᵀ P Φ,  P ← Q + Φᵀ P (Φ − Γ_k K_k),
// control m_k = −K_k x. Only the first kLqrGainSlots gains of the sweep are stored.
// Capture (session 8): the same model about a waypoint W fixed in O (w0, r̂ and b in W
// components), lqr_waypoint below.
#pragma once
#include <cstdint>

#include <Eigen/LU>

#include "common/core/status.hpp"
#include "control/pointing/controller.hpp"

namespace adcs::control::pointing {

template <class T> using Mat6 = math::Mat<T, 6, 6>;
template <class T> using Mat63 = math::Mat<T, 6, 3>;
template <class T> using Mat36 = math::Mat<T, 3, 6>;
template <class T> using Vec6 = math::Vec<T, 6>;

/// Linearised pointing dynamics matrix A (6×6) about a reference W fixed in the orbit frame
/// (dcm_WO; identity: nadir) for a circular orbit of mean motion n [rad/s], inertia J [kg m²]
/// (diagonal, in B ≈ W): w0 and r̂ above in W components. Away from nadir W is not an
/// equilibrium: the constant gravity-gradient and gyroscopic torques there (≲ 1e-9 N m on
/// Table B.2) are left to the feedback.
template <class T>
Mat6<T> lqr_nadir_A(const math::Vec3<T>& J_diag, T n,
                    const math::Mat3<T>& dcm_WO = math::Mat3<T>::Identity()) {
  const math::Mat3<T> J = J_diag.asDiagonal();
  const math::Vec3<T> w0 = dcm_WO * math::Vec3<T>(T(0), -n, T(0));
  const math::Vec3<T> r_hat = dcm_WO * math::Vec3<T>(T(0), T(0), T(-1));
  const math::Mat3<T> W = math::skew(w0), Rh = math::skew(r_hat);
  const math::Mat3<T> JW = math::skew<T>(J * w0), JR = math::skew<T>(J * r_hat);
  const math::Mat3<T> k_w = -J * W - W * J + JW;
  const math::Mat3<T> k_th = (-W * J + JW) * W + T(3) * n * n * (Rh * J * Rh - JR * Rh);
  const math::Mat3<T> Ji = J_diag.cwiseInverse().asDiagonal();
  Mat6<T> A = Mat6<T>::Zero();
  A.template block<3, 3>(0, 3) = math::Mat3<T>::Identity();
  A.template block<3, 3>(3, 0) = Ji * k_th;
  A.template block<3, 3>(3, 3) = Ji * k_w;
  return A;
}

/// Input matrix B (6×3) for the field b [T] in B ≈ O: torque m × b = −[b×] m.
template <class T>
Mat63<T> lqr_nadir_B(const math::Vec3<T>& J_diag, const math::Vec3<T>& b_T) {
  Mat63<T> B = Mat63<T>::Zero();
  B.template block<3, 3>(3, 0) = J_diag.cwiseInverse().asDiagonal() * (-math::skew(b_T));
  return B;
}

/// Zero-order-hold discretisation: phi = e^{Ah}, psi = ∫₀ʰ e^{As} ds (series to order 6,
/// bounded loop; accurate for |A h| ≪ 1).
template <class T>
void lqr_discretise(const Mat6<T>& A, T h, Mat6<T>& phi, Mat6<T>& psi) {
  Mat6<T> term = Mat6<T>::Identity() * h;  // A^(k−1) h^k / k!
  psi = term;
  phi = Mat6<T>::Identity();
  for (int k = 1; k <= 6; ++k) {
    phi += term * A;                               // A^k h^k / k!
    term = (term * A * h / T(k + 1)).eval();
    psi += term;
  }
}

/// One backward Riccati step: returns K (3×6) and replaces P by its predecessor.
template <class T>
Mat36<T> lqr_riccati_step(const Mat6<T>& phi, const Mat63<T>& gam, const Mat6<T>& Q, const math::Mat3<T>& R,
                          Mat6<T>& P) {
  const Mat36<T> gtp = gam.transpose() * P;
  const math::Mat3<T> S = R + gtp * gam;
  // S = R + Γᵀ P Γ is 3×3 SPD (R > 0): Eigen's closed-form inverse. An LLT solve with this
  // 3×6 right-hand side goes through the blocked triangular solver, which allocates (the
  // ADCS2 image check found malloc).
  Mat36<T> K = S.inverse() * (gtp * phi);
  const Mat6<T> P_prev = Q + phi.transpose() * P * (phi - gam * K);
  P = T(0.5) * (P_prev + P_prev.transpose());
  return K;
}

inline constexpr int kLqrGainSlots = 32;   //!< gains kept from one sweep (32 × step_s ahead)
inline constexpr int kLqrMaxHorizon = 720;  //!< bound of the backward sweep [steps]

struct LqrConfig {
  float q_theta = 0.0F;    //!< [1/rad²] weight on δθ (Q = diag(q_θ I, q_ω diag(f, 1, f)))
  float q_omega = 0.0F;    //!< [s²/rad²] weight on δω about the pitch axis y_W (orbit normal)
  //! [-] f: the roll (x_W) and yaw (z_W) rate weights are f q_ω. Roll and yaw are the axes the
  //! capture leaves swinging (docs/POINTING.md "Session 13")
  float q_omega_roll_yaw_factor = 1.0F;
  float r_m = 1.0F;        //!< [1/(A m²)²] weight on the dipole (R = r I)
  float step_s = 10.0F;    //!< [s] grid of the sweep and the gain table
  int horizon_steps = 300; //!< sweep length (≤ kLqrMaxHorizon); 300 × 10 s ≈ half an orbit
  float n_rad_s = 0.0F;    //!< [rad/s] mean motion of the reference orbit
  //! [rad] above this error lqr_pointing_step hands over to pointing_step (the PD): the linear
  //! model leans on the gravity gradient, which also holds the inverted attitude.
  float handover_rad = 0.35F;
  //! [rad] > 0: capture by waypoints (lqr_waypoint): a table is swept about the attitude this
  //! much closer to nadir than the body when it is further out; 0: every table about nadir
  float waypoint_step_rad = 0.0F;
  //! [rad/s] > 0: above this relative rate |ω_BW| lqr_pointing_step also hands over to the PD
  //! (outside the linear model: the LQR spun bodies entering at 0.3°/s up to ω_hys2)
  float linear_rate_max_rad_s = 0.0F;
  /// Preset of docs/POINTING.md "Session 5" for the Table B.2 inertia on the 630 km orbit.
  static LqrConfig designed();
};

/// Gains of one sweep: K[k] applies at t0_us + k step_s (held to the next grid point).
struct LqrGainTable {
  Mat36<float> K[kLqrGainSlots];
  int count = 0;
  TimeUs t0_us = 0;
  float step_s = 10.0F;
  Quatf q_WO{};  //!< the table's reference W relative to the orbit frame (identity: nadir)
  bool valid = false;
};

/// Capture waypoint (docs/POINTING.md "Session 8"): for the body at q_BO (relative to the orbit
/// frame O) more than step_rad from O, the attitude on the shortest rotation from O to B at
/// angle |q_BO| − step_rad from O, fixed in O; identity (nadir) otherwise or for step_rad ≤ 0.
[[nodiscard]] Quatf lqr_waypoint(const Quatf& q_BO, float step_rad);

/// Receding-horizon sweep about the reference W = q_WO (fixed in the orbit frame; identity:
/// nadir). b_O_T(k) returns the predicted field [T] in the orbit frame at t0 + k step_s (called
/// for k = horizon_steps − 1 … 0). Fills table (count = min(slots, steps)).
/// InvalidArgument for a bad configuration or a non-finite result (table then invalid).
template <class FieldFn>
[[nodiscard]] Status lqr_sweep(const LqrConfig& lc, const Vec3f& inertia_B, TimeUs t0_us, FieldFn&& b_O_T,
                               LqrGainTable& table, const Quatf& q_WO = Quatf{}) {
  table.valid = false;
  table.count = 0;
  if (!(lc.q_theta > 0.0F && lc.q_omega >= 0.0F && lc.q_omega_roll_yaw_factor > 0.0F &&
        lc.q_omega_roll_yaw_factor < 1e6F && lc.r_m > 0.0F && lc.step_s > 0.0F && lc.n_rad_s > 0.0F) ||
      lc.horizon_steps < 1 || lc.horizon_steps > kLqrMaxHorizon || !((inertia_B.array() > 0.0F).all())) {
    return Status::InvalidArgument;
  }
  const Mat3f dcm_WO = math::to_dcm(q_WO);
  const Mat6<float> A = lqr_nadir_A<float>(inertia_B, lc.n_rad_s, dcm_WO);
  Mat6<float> phi, psi;
  lqr_discretise<float>(A, lc.step_s, phi, psi);
  Mat6<float> Q = Mat6<float>::Zero();
  const float q_ry = lc.q_omega * lc.q_omega_roll_yaw_factor;
  Q.diagonal() << lc.q_theta, lc.q_theta, lc.q_theta, q_ry, lc.q_omega, q_ry;
  const math::Mat3<float> R = math::Mat3<float>::Identity() * lc.r_m;
  Mat6<float> P = Q;
  const int slots = lc.horizon_steps < kLqrGainSlots ? lc.horizon_steps : kLqrGainSlots;
  for (int k = lc.horizon_steps - 1; k >= 0; --k) {
    const Mat63<float> gam = psi * lqr_nadir_B<float>(inertia_B, Vec3f(dcm_WO * b_O_T(k)));
    const Mat36<float> K = lqr_riccati_step<float>(phi, gam, Q, R, P);
    if (k < slots) table.K[k] = K;
  }
  if (!P.allFinite()) return Status::InvalidArgument;
  table.count = slots;
  table.t0_us = t0_us;
  table.step_s = lc.step_s;
  table.q_WO = q_WO;
  table.valid = true;
  return Status::Ok;
}

/// Gain for time t: the grid point at or before t; nullptr outside the table.
[[nodiscard]] const Mat36<float>* lqr_gain_at(const LqrGainTable& table, TimeUs t_us);

/// Control step with the table's gain: m = −K x, x = (2 vec q_BW, ω_BW_B) about the table's
/// reference W = q_WO ∘ ref (ref: nadir), made ⊥ the measured field, then the controller's
/// magnet compensation, duty and per-axis scaling (set_coil_dipole). Error to W above
/// lc.handover_rad or |ω_BW| above lc.linear_rate_max_rad_s: pointing_step(cfg, …, ref, integ)
/// instead. No gain for t or invalid input: zero, valid = false. error_rad is the error to ref;
/// linear tells which law acted.
[[nodiscard]] PointingOutput lqr_pointing_step(const PointingConfig& cfg, const LqrConfig& lc,
                                               const LqrGainTable& table, const PointingInput& in,
                                               const StampedReference& ref, PointingIntegral* integ = nullptr);

}  // namespace adcs::control::pointing

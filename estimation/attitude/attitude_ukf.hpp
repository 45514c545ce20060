// Quaternion UKF for attitude, rate and (optionally) magnetometer + gyro bias
// (seed 001 §6.1, §6.3, Table 6.1, Eq. 5.18–5.33; tuning §6.3.3).
//
// State: q_CN (attitude of the filter frame C rel. N), ω_CN_C [rad/s], and with kBias
// b_mag_C [µT] and b_gyro_C [rad/s]. C is the control reference frame: C = B unless
// use_crf (then every input is rotated into C with q_CB, Table 6.1 steps 1.3/2.4/2.14).
// Error state (L = 6 or 12): δq = vec(q_i ⊗ q̄⁻¹) in our convention δq = vec(compose(q_i,
// inverse(q̄))) (Eq. 6.3/6.4, half-angle units, so the seed's Q/P0 apply unchanged), δω, δb.
// Scaled symmetric sigma points, 2L+1 of them, λ = α²(L+κ) − L (Eq. 5.18–5.26).
// Measurements (M = 9): sun unit vector, magnetometer unit vector, gyro rate (Table 6.1
// 2.4–2.7), each block gated by eclipse / fresh-sample flag / finiteness; a gated block gets
// zero residual and zero gain (the seed's step 2.6 hard-coding, without the wasted work).
// Magnetometer model with bias: h = normalise(A(q) B_N + b_mag); gyro: h = ω + b_gyro.
// Magnetometer-bias rows of the gain are zeroed unless the sun block is active (§6.3.3),
// with the covariance update valid for any gain (P − K Pxzᵀ − Pxz Kᵀ + K Pzz Kᵀ).
//
// Robustness (never a NaN out): non-finite inputs are gated and flagged; a Cholesky failure
// of (L+λ)P resets P to P0 keeping the state (fault bit + counter); a failure of Pzz skips the
// update; a non-finite result reverts to the last good state with P = P0.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "common/math/quaternion.hpp"
#include "estimation/attitude/attitude_dynamics.hpp"
#include "estimation/attitude/wahba.hpp"

namespace adcs::est {

/// Fault bits of the UKF (telemetry).
enum UkfFault : std::uint16_t {
  kUkfFaultNone = 0,
  kUkfFaultCholP = 1u << 0,         //!< (L+λ)P not positive definite: P reset to P0
  kUkfFaultCholPzz = 1u << 1,       //!< innovation covariance not SPD: update skipped
  kUkfFaultInputNonFinite = 1u << 2,  //!< a measurement/torque/dt was NaN/Inf: gated
  kUkfFaultStateNonFinite = 1u << 3,  //!< result not finite: reverted to last good state
  kUkfFaultNotInitialised = 1u << 4,
};

/// Measurement blocks that entered an update (bit mask).
enum UkfBlock : std::uint8_t { kBlockSun = 1u << 0, kBlockMag = 1u << 1, kBlockGyro = 1u << 2 };

template <class T>
struct UkfConfig {
  math::Mat3<T> inertia_C = (math::Vec3<T>(T(0.0017), T(0.0022), T(0.0022))).asDiagonal();  //!< [kg m^2] seed Table B.2
  math::Quat<T> q_CB;       //!< CRF relative to SBRF (^c q); used only if use_crf
  bool use_crf = false;
  T alpha = T(1.7320508075688772);  //!< √3 (§6.3.3)
  T beta = T(2);
  T kappa = T(0);
  int rk4_substeps = 1;             //!< §6.4 recommends 1
  T dt_s = T(1);                    //!< [s] nominal step (1 Hz)
  //! Q, P0 (§6.3.3): δq (3), ω [rad²/s²] (3), b_mag [µT²] (3), b_gyro [rad²/s²] (3).
  //! The seed's b_mag entries (1e-6, 1e-4) are in unit-vector units; here they are scaled by
  //! (40 µT)² (nominal field) to µT², see docs/ATTITUDE.md.
  T q_diag[12] = {T(1e-6), T(1e-6), T(1e-6), T(1e-5), T(1e-5), T(1e-5),
                  T(1.6e-3), T(1.6e-3), T(1.6e-3), T(1e-8), T(1e-8), T(1e-8)};
  T p0_diag[12] = {T(1e-3), T(1e-3), T(1e-3), T(1e-3), T(1e-3), T(1e-3),
                   T(0.16), T(0.16), T(0.16), T(1e-3), T(1e-3), T(1e-3)};
  //! R (§6.3.3): sun unit vector (3), magnetometer unit vector (3), gyro [rad²/s²] (3).
  T r_diag[9] = {T(3.4e-3), T(3.4e-3), T(3.4e-3), T(2.7e-3), T(2.7e-3), T(2.7e-3),
                 T(1.2e-5), T(1.2e-5), T(1.2e-5)};
  bool mag_bias_needs_sun = true;   //!< §6.3.3: update b_mag only with sun + mag
  //! [A m^2] permanent-magnet dipole in B (seed 001 §6.3.4: 0.003 A m² along z). Non-zero:
  //! the filter adds its torque m × A(q_i) B_N per sigma point from the modelled field
  //! (mag_N_nT of the step), instead of the caller computing it from the biased measurement
  //! (a 5 µT bias makes a constant 1.5e-8 N m torque error that the gyro update turns into a
  //! 0.04 °/s rate lag and ~7° of eclipse drift, see docs/ATTITUDE.md).
  math::Vec3<T> magnet_B = math::Vec3<T>::Zero();
  //! Gyro propagation (ADCS2 tuning, docs/ATTITUDE.md): each sigma point's attitude is
  //! propagated with the measured rate averaged over the step minus its gyro-bias sample,
  //! ω_i = ω̄_gyro − b_gyro,i (exact constant-rate rotation, common/math propagate), and the
  //! gyro block is not used as a measurement (it was the input). The rate state becomes the
  //! bias-corrected gyro; Q_δq then stands for the gyro noise (σ²Δt²/(4n), half-angle) and
  //! the dynamics model (inertia, torque) is not used, so inertia errors and unmodelled torques
  //! do not enter. Steps without a usable gyro sample fall back to the dynamics model.
  bool gyro_propagation = false;
  //! true: sigma points drawn from P + Q (Kraft 2003), so Pzz/Pxz contain the process noise.
  //! false: the seed's literal order (Q added after step 1.8; the reused sigma points then
  //! miss Q and the update is overconfident: see docs/ATTITUDE.md).
  bool process_noise_before_sigma = true;
};

/// One filter step's inputs (B = SBRF components, N = inertial TEME of date).
template <class T>
struct UkfInput {
  TimeUs t_us = 0;                                  //!< [us] time of the measurements
  T dt_s = T(0);                                    //!< [s] since last step; ≤ 0: config dt_s
  math::Vec3<T> sun_B = math::Vec3<T>::Zero();      //!< [-] measured sun direction
  math::Vec3<T> sun_N = math::Vec3<T>::Zero();      //!< [-] modelled sun direction
  bool sun_fresh = false;                           //!< a sun sample taken since the last step
  //! [-] per-step sun-vector variance per SBRF axis (unit-vector units, e.g. from the lit-face
  //! geometry of the sun sensor); used when all three are > 0 and finite, else the configured
  //! R (r_diag[0..2]).
  math::Vec3<T> sun_var_B = math::Vec3<T>::Zero();
  bool eclipse = false;                             //!< model says eclipse: sun gated
  math::Vec3<T> mag_B_nT = math::Vec3<T>::Zero();   //!< [nT] measured field (bias included)
  math::Vec3<T> mag_N_nT = math::Vec3<T>::Zero();   //!< [nT] modelled field (IGRF)
  bool mag_fresh = false;
  math::Vec3<T> omega_meas_B = math::Vec3<T>::Zero();  //!< [rad/s] gyro (bias included)
  bool gyro_fresh = false;
  math::Vec3<T> torque_B = math::Vec3<T>::Zero();   //!< [N m] other known torque (held over the step)
  //! [A m^2] coil dipole realised over the step (on-time average of the magnetorquer command):
  //! added to UkfConfig::magnet_B in the per-sigma-point torque m × A(q_i) B_N, so the
  //! dynamics model sees the actuation (without it a pointing loop that cancels the magnet
  //! leaves the filter predicting the magnet's 1e-7 N m, which the gyro bias absorbs).
  math::Vec3<T> dipole_B = math::Vec3<T>::Zero();
};

/// Bias estimate kept across filter off/on cycles (§6.3.3), SBRF components.
template <class T>
struct UkfBiasMemory {
  math::Vec3<T> mag_bias_B_nT = math::Vec3<T>::Zero();  //!< [nT]
  math::Vec3<T> gyro_bias_B = math::Vec3<T>::Zero();    //!< [rad/s]
  bool valid = false;
};

template <class T, int L>
struct UkfEstimate {
  math::Quat<T> q_BN;                                   //!< attitude of SBRF rel. N
  math::Vec3<T> omega_BN_B = math::Vec3<T>::Zero();     //!< [rad/s]
  //! [rad/s] a-priori rate of the last step (step 1.5, before the update): J (ω − ω⁻)/dt is
  //! the torque the dynamics model missed (est::ResidualDipoleRls)
  math::Vec3<T> omega_prior_BN_B = math::Vec3<T>::Zero();
  //! a-priori attitude of the last step (step 1.5): propagated from the previous posterior by
  //! the dynamics, so free of this step's measurements (with gyro_propagation the step's gyro
  //! drives it); the residual-dipole regressor (firmware/adcs2/estimation_task.cpp)
  math::Quat<T> q_prior_BN;
  math::Vec3<T> mag_bias_B_nT = math::Vec3<T>::Zero();  //!< [nT] zero without bias states
  math::Vec3<T> gyro_bias_B = math::Vec3<T>::Zero();    //!< [rad/s]
  math::Vec<T, L> p_diag = math::Vec<T, L>::Zero();     //!< diag P (error-state units)
  T attitude_sigma_rad = T(0);  //!< [rad] 2·sqrt(max attitude diag P) (δq is half-angle)
  math::Vec<T, 9> residual = math::Vec<T, 9>::Zero();   //!< z − ẑ (zero for gated blocks), C frame
  math::Vec<T, 9> innovation_var = math::Vec<T, 9>::Zero();  //!< diag Pzz
  std::uint8_t blocks = 0;       //!< UkfBlock mask of the last update
  std::uint16_t faults = 0;      //!< UkfFault bits of the last step
  std::uint32_t fault_count = 0; //!< steps with any fault since init
  std::uint32_t p_reset_count = 0;
};

template <class T, bool kBias>
class AttitudeUkf {
 public:
  static constexpr int L = kBias ? 12 : 6;  //!< error states
  static constexpr int S = 2 * L + 1;       //!< sigma points
  static constexpr int M = 9;               //!< measurements
  using VecL = math::Vec<T, L>;
  using MatL = math::Mat<T, L, L>;
  using VecM = math::Vec<T, M>;
  using MatM = math::Mat<T, M, M>;
  using Estimate = UkfEstimate<T, L>;

  /// Validates the configuration (SPD inertia, positive Q/R/P0, λ+L > 0) and computes weights.
  Status configure(const UkfConfig<T>& cfg);
  /// Starts from q_BN and ω_BN_B; biases from `bias` if valid (else zero).
  Status init(const math::Quat<T>& q_BN, const math::Vec3<T>& omega_BN_B, TimeUs t_us,
              const UkfBiasMemory<T>* bias = nullptr);
  /// Starts from a trusted Wahba solution (Table 6.1 step 0.1–0.3); NotReady if untrusted.
  Status init_from_wahba(const WahbaSolution<T>& w, const math::Vec3<T>& omega_meas_B,
                         TimeUs t_us, const UkfBiasMemory<T>* bias = nullptr);
  /// One predict + update. Returns Ok, NotReady (not initialised) or Numerical (a fault was
  /// handled; the output stays finite, see faults).
  Status step(const UkfInput<T>& in);

  const Stamped<Estimate>& output() const { return out_; }
  UkfBiasMemory<T> bias_memory() const;
  const MatL& covariance() const { return P_; }
  /// Replaces P (ground command / test hook). Must be finite and symmetric; it is checked for
  /// positive definiteness at the next step (Cholesky), which resets it to P0 if not.
  Status set_covariance(const MatL& P);
  /// Replaces the rate process noise Q_ω (rad²/s² per step, all three axes) of the dynamics
  /// model, e.g. scheduled by mode (firmware EstimationTask). InvalidArgument when negative,
  /// not finite, not configured, or with gyro_propagation (where Q_ω is the gyro's noise).
  [[nodiscard]] Status set_rate_process_noise(T q_omega);
  bool initialised() const { return init_; }
  void stop() { init_ = false; out_.valid = false; }

 private:
  struct Sigma {
    math::Quat<T> q;
    math::Vec3<T> w;
  };
  Status predict(const math::Vec3<T>& torque_C, const math::Vec3<T>& dipole_C, const math::Vec3<T>& field_N_T,
                 const math::Vec3<T>* gyro_C, T dt);
  void update(const UkfInput<T>& in, bool gyro_is_measurement);
  void publish(TimeUs t_us);
  void fault(std::uint16_t bit);

  UkfConfig<T> cfg_{};
  RigidBodyModel<T> model_{};
  T wm0_ = T(0), wc0_ = T(0), wi_ = T(0), gamma_ = T(0);  // weights, sqrt(L+λ)
  MatL Q_ = MatL::Zero(), P0_ = MatL::Zero(), P_ = MatL::Zero();
  VecM R_ = VecM::Zero();
  math::Quat<T> q_;                               // q_CN
  math::Vec3<T> w_ = math::Vec3<T>::Zero();       // ω_CN_C
  math::Vec3<T> bm_ = math::Vec3<T>::Zero();      // [µT] C
  math::Vec3<T> bg_ = math::Vec3<T>::Zero();      // [rad/s] C
  Sigma sig_[S];                                  // propagated sigma points
  math::Mat<T, L, S> dX_ = math::Mat<T, L, S>::Zero();  // error sigma points (centred)
  VecL dx_mean_ = VecL::Zero();
  bool configured_ = false, init_ = false;
  Stamped<Estimate> out_{};
};

extern template class AttitudeUkf<float, false>;
extern template class AttitudeUkf<float, true>;
extern template class AttitudeUkf<double, false>;
extern template class AttitudeUkf<double, true>;

using AttitudeUkf6f = AttitudeUkf<float, false>;
using AttitudeUkf12f = AttitudeUkf<float, true>;
using AttitudeUkf6d = AttitudeUkf<double, false>;
using AttitudeUkf12d = AttitudeUkf<double, true>;

}  // namespace adcs::est

// Gyro-less angular-rate EKF (seed 000 §5.1; re-initialisation and switch-off of §5.3), float
// (ADCS2). State x = ω_BN_B [rad/s] (the seed says "inertial reference frame"; its Euler
// equations and H = [b×]Δt are body-frame, so is x). One vector sensor sampled sequentially
// (magnetometer at 10 Hz, or sun vectors). Per sample:
//   predict  x ← RK4 of torque-free Euler equations, P ← Φ P Φᵀ + q_psd Δt I, Φ = I + F Δt;
//   update   z = b_{k+1} − b'_k, b'_k = b_k + d_k,  h = [(b'_k + b_{k+1})×] g(ω_mid)
//            (rate_model.hpp: exact for constant ω; exact_rotation = false gives the seed's
//            H = [b_k×] Δt), R = 2σ_b² I (n_k = v_{k+1} − v_k, the MA(1) correlation
//            between consecutive z is ignored as in the seed: P is pessimistic).
// d_k (optional, "field rotation" term, ours): the change of the reference direction in
// inertial space over the step, rotated into body axes with an attitude estimate:
// d_k = A(q_BN) (b̂_N(t_{k+1}) − b̂_N(t_k)) (field_step_B()). For the geomagnetic field
// b̂_N turns at about twice the orbit rate, ~0.13 °/s in LEO, which otherwise biases ω̂.
// A coarse attitude (10° error) leaves < 0.03 °/s of that bias.
// Outages (eclipse for sun vectors, invalid samples, unobservable vector): the filter only
// propagates; after more than max_gap_s without an update P is re-initialised to p_reinit
// and the state kept (seed 000 §5.3: "the initial state ... before the eclipse").
// Limit: |ω|Δt ≤ max_step_angle_rad (default 150°: 1500 °/s at 10 Hz); beyond, the sample is
// skipped.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::est::rate {

struct RateEkfConfig {
  math::Vec3f J_kgm2{0.0017f, 0.0018f, 0.0020f};  //!< [kg m^2] principal inertias
  float sigma_b_rad = 0.0524f;        //!< [rad] per-axis vector noise (3°, seed 001 §4.6.1)
  float q_psd = 1e-8f;                //!< [rad^2/s^3] process noise density
  float p0 = 3.046f;                  //!< [(rad/s)^2] initial P (1.7453², seed 000 §5.2)
  float p_reinit = 0.1f;              //!< [(rad/s)^2] P after an outage
  float max_gap_s = 2.0f;             //!< [s] longer outage -> P re-initialised
  float valid_sigma_rad_s = 0.05f;    //!< [rad/s] estimate valid below this 1σ (P diagonal)
  int min_updates = 50;               //!< [-] updates after (re)init before the estimate is valid
  bool exact_rotation = true;         //!< false: seed's linear H = [b×]Δt
  float max_step_angle_rad = 2.618f;  //!< [rad] |ω|Δt limit (150°)
};

struct RateEstimate {
  math::Vec3f omega_BN_B = math::Vec3f::Zero();  //!< [rad/s]
  math::Vec3f sigma_rad_s = math::Vec3f::Zero(); //!< [rad/s] sqrt of P diagonal
  std::uint32_t updates = 0;                     //!< since the last (re)initialisation
};

/// d = A(q_BN)(b̂_N,now − b̂_N,prev) in body axes (inputs any magnitude, normalised here).
math::Vec3f field_step_B(const math::Quatf& q_BN_est, const math::Vec3f& bN_prev, const math::Vec3f& bN_now);

class RateEkf {
 public:
  explicit RateEkf(const RateEkfConfig& cfg = RateEkfConfig{});

  /// Back to x = omega0, P = p0 I, no previous sample.
  void reset(const math::Vec3f& omega0 = math::Vec3f::Zero());

  /// One sample at t_us. b_valid false: propagate only (eclipse, sensor fault, unobservable).
  /// field_step_B: see header (zero: the seed's db/dt|_N ≈ 0).
  /// InvalidArgument for a non-finite vector or time going backwards; Numerical if the
  /// innovation covariance is singular (state kept).
  [[nodiscard]] Status step(const math::Vec3f& b_B, bool b_valid, TimeUs t_us,
                            const math::Vec3f& field_step_B = math::Vec3f::Zero());

  Stamped<RateEstimate> estimate() const;
  const math::Mat3f& covariance() const { return P_; }

 private:
  void predict(float dt);
  [[nodiscard]] Status update(const math::Vec3f& b_now, float dt, const math::Vec3f& d_B, const math::Vec3f& w_prev);

  RateEkfConfig cfg_;
  math::Vec3f x_ = math::Vec3f::Zero();
  math::Mat3f P_ = math::Mat3f::Identity();
  math::Vec3f b_prev_ = math::Vec3f::UnitX();
  bool have_prev_ = false;   //!< b_prev_ holds a valid sample taken at t_prev_
  bool started_ = false;     //!< t_prev_ set
  TimeUs t_prev_ = 0;
  TimeUs t_last_update_ = 0;
  std::uint32_t updates_ = 0;
};

}  // namespace adcs::est::rate

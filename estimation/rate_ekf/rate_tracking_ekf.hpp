// Gyro-less rate EKF, vector-tracking form (ours, improves on seed 000 §5.1): the state adds
// the body-frame reference direction, x = [ω_BN_B; b̂_B] (6), so the measurement is the
// sample itself, b̃_k = b̂_k + v_k, with WHITE noise R = σ_b² I. The seed's differenced
// measurement z_k = b̃_{k+1} − b̃_k has MA(1) noise v_{k+1} − v_k that its filter treats as
// white (pessimistic P, slow convergence); tracking b̂ avoids that.
//   predict  ω: RK4 of torque-free Euler equations, Φ_ωω = I + F Δt (seed 000 §5.1 F);
//            b̂_{k+1} = exp(−[ω_mid Δt ×]) (b̂_k + d_k)  (exact rotation at the mid-step rate,
//            any step angle < π), Φ_bb = that rotation, Φ_bω = [b̂_{k+1}×] Δt;
//            d_k: optional field-rotation term, see rate_ekf.hpp / field_step_B().
//   update   K = P Hᵀ (H P Hᵀ + R)⁻¹ with H = [0 I]; b̂ renormalised after the update.
// Outages: propagate only; after more than max_gap_s without an update the filter restarts
// b̂ from the next sample and re-initialises P (ω kept, seed 000 §5.3).
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "common/math/types.hpp"
#include "estimation/rate_ekf/rate_ekf.hpp"

namespace adcs::est::rate {

struct TrackingConfig {
  math::Vec3f J_kgm2{0.0017f, 0.0018f, 0.0020f};  //!< [kg m^2] principal inertias
  float sigma_b_rad = 0.0524f;        //!< [rad] per-axis vector noise (3°, seed 001 §4.6.1)
  float q_psd = 1e-8f;                //!< [rad^2/s^3] rate process noise density
  float qb_psd = 1e-5f;               //!< [rad^2/s] direction process noise density (model error)
  float q_psd_start = 1e-4f;          //!< [rad^2/s^3] rate process noise during the first
                                      //!< anneal_updates after a (re)start: forgets the
                                      //!< linearisation errors of the first, noisy estimates
  int anneal_updates = 400;           //!< [-]
  float p0 = 3.046f;                  //!< [(rad/s)^2] initial rate variance (1.7453², seed 000 §5.2)
  float p_reinit = 0.1f;              //!< [(rad/s)^2] rate variance after an outage
  float max_gap_s = 2.0f;             //!< [s] longer outage -> restart
  float valid_sigma_rad_s = 0.01f;    //!< [rad/s] valid below this 1σ (largest rate std)
  int min_updates = 50;               //!< [-] updates after (re)start before valid
};

class RateTrackingEkf {
 public:
  explicit RateTrackingEkf(const TrackingConfig& cfg = TrackingConfig{});
  void reset(const math::Vec3f& omega0 = math::Vec3f::Zero());
  /// Same contract as RateEkf::step().
  [[nodiscard]] Status step(const math::Vec3f& b_B, bool b_valid, TimeUs t_us,
                            const math::Vec3f& field_step_B = math::Vec3f::Zero());
  Stamped<RateEstimate> estimate() const;
  const math::Vec3f& b_hat_B() const { return b_; }

 private:
  void predict(float dt, const math::Vec3f& d_B);
  void start(const math::Vec3f& b, float p_rate);
  [[nodiscard]] Status update(const math::Vec3f& b);

  using Mat6f = math::Mat<float, 6, 6>;
  TrackingConfig cfg_;
  math::Vec3f w_ = math::Vec3f::Zero();
  math::Vec3f b_ = math::Vec3f::UnitX();
  Mat6f P_ = Mat6f::Identity();
  bool tracking_ = false;  //!< b_ initialised from a sample
  bool started_ = false;
  TimeUs t_prev_ = 0;
  TimeUs t_last_update_ = 0;
  std::uint32_t updates_ = 0;
};

}  // namespace adcs::est::rate

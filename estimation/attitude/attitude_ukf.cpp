// Quaternion UKF, seed 001 Table 6.1 (see attitude_ukf.hpp for the design notes).
#include "estimation/attitude/attitude_ukf.hpp"

#include <cmath>

#include "estimation/attitude/small_cholesky.hpp"

namespace adcs::est {
namespace {

using math::Quat;
using math::Vec3;

template <class T>
bool finite(const Vec3<T>& v) { return v.allFinite(); }

template <class T>
bool usable_dir(const Vec3<T>& v) { return v.allFinite() && v.squaredNorm() > T(1e-20); }

/// Error quaternion of a 3-element error state δq = vec(q) (Eq. 6.6): (√(1−|δq|²), δq).
template <class T>
Quat<T> expand(const Vec3<T>& dq) { return math::from_small_angle_error<T>(T(2) * dq); }
/// The attitude q corrected by the error state δq (Eq. 6.6), normalised.
template <class T>
Quat<T> corrected(const Quat<T>& q, const Vec3<T>& dq) { return math::normalized(math::compose(expand<T>(dq), q)); }

template <class T>
Vec3<T> to_crf(const UkfConfig<T>& c, const Vec3<T>& v_B) {
  return c.use_crf ? math::rotate(c.q_CB, v_B) : v_B;
}
/// Replaces the configured sun R block of Pzz by a per-step diagonal SBRF variance (rotated
/// into the CRF when use_crf): Pzz_ss += A diag(v) Aᵀ − diag(R_s). Unusable v: no change.
template <class T, int M>
void add_sun_variance(const UkfConfig<T>& c, const math::Vec<T, M>& R, const Vec3<T>& v_B, math::Mat<T, M, M>& Pzz) {
  if (!(v_B.minCoeff() > T(0)) || !v_B.allFinite()) return;
  const math::Mat3<T> A = c.use_crf ? math::to_dcm(c.q_CB) : math::Mat3<T>(math::Mat3<T>::Identity());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      T r = T(0);
      for (int k = 0; k < 3; ++k) r += A(i, k) * v_B(k) * A(j, k);
      Pzz(i, j) += r;
    }
    Pzz(i, i) -= R(i);
  }
}
template <class T>
Vec3<T> to_sbrf(const UkfConfig<T>& c, const Vec3<T>& v_C) {
  return c.use_crf ? math::rotate(math::inverse(c.q_CB), v_C) : v_C;
}
template <class T>
Quat<T> to_sbrf(const UkfConfig<T>& c, const Quat<T>& q_CN) {
  return c.use_crf ? math::normalized(math::compose(math::inverse(c.q_CB), q_CN)) : q_CN;
}

}  // namespace

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::configure(const UkfConfig<T>& cfg) {
  configured_ = false;
  init_ = false;
  math::Mat3<T> li;
  if (!cfg.inertia_C.allFinite() || !cholesky_lower<T, 3>(cfg.inertia_C, li) ||
      !((cfg.inertia_C - cfg.inertia_C.transpose()).norm() <= T(1e-6) * cfg.inertia_C.norm())) {
    return Status::InvalidArgument;
  }
  const T lam = cfg.alpha * cfg.alpha * (T(L) + cfg.kappa) - T(L);  // Eq. 5.19
  const T n = T(L) + lam;
  if (!(n > T(0)) || !std::isfinite(n) || !(cfg.dt_s > T(0)) || cfg.rk4_substeps < 1 ||
      cfg.rk4_substeps > 64 || !(cfg.q_CB.norm() > T(0.5))) {
    return Status::InvalidArgument;
  }
  for (int i = 0; i < L; ++i) {
    if (!(cfg.q_diag[i] >= T(0)) || !(cfg.p0_diag[i] > T(0)) || !std::isfinite(cfg.q_diag[i]) ||
        !std::isfinite(cfg.p0_diag[i])) {
      return Status::InvalidArgument;
    }
  }
  for (int i = 0; i < M; ++i) {
    if (!(cfg.r_diag[i] > T(0)) || !std::isfinite(cfg.r_diag[i])) return Status::InvalidArgument;
  }
  cfg_ = cfg;
  cfg_.q_CB = math::normalized(cfg.q_CB);
  model_.I = cfg.inertia_C;
  model_.I_inv = cfg.inertia_C.inverse();
  wm0_ = lam / n;                                          // Eq. 5.24
  wc0_ = lam / n + (T(1) - cfg.alpha * cfg.alpha + cfg.beta);  // Eq. 5.25
  wi_ = T(1) / (T(2) * n);                                 // Eq. 5.26
  gamma_ = std::sqrt(n);
  Q_.setZero();
  P0_.setZero();
  for (int i = 0; i < L; ++i) {
    Q_(i, i) = cfg.q_diag[i];
    P0_(i, i) = cfg.p0_diag[i];
  }
  for (int i = 0; i < M; ++i) R_(i) = cfg.r_diag[i];
  configured_ = true;
  return Status::Ok;
}

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::set_rate_process_noise(T q_omega) {
  if (!configured_ || cfg_.gyro_propagation || !(q_omega >= T(0)) || !std::isfinite(q_omega)) {
    return Status::InvalidArgument;
  }
  for (int i = 3; i < 6; ++i) Q_(i, i) = q_omega;
  return Status::Ok;
}

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::init(const Quat<T>& q_BN, const Vec3<T>& omega_BN_B, TimeUs t_us,
                                   const UkfBiasMemory<T>* bias) {
  if (!configured_) return Status::NotReady;
  const T qn = q_BN.norm();
  if (!std::isfinite(qn) || !(qn > T(0.5)) || !finite(omega_BN_B)) return Status::InvalidArgument;
  // Table 6.1 step 0.3: x = [^c q ∘ q0, A(^c q) ω0].
  const Quat<T> q = math::normalized(q_BN);
  q_ = cfg_.use_crf ? math::normalized(math::compose(cfg_.q_CB, q)) : q;
  w_ = to_crf(cfg_, omega_BN_B);
  bm_.setZero();
  bg_.setZero();
  if (kBias && bias != nullptr && bias->valid && finite(bias->mag_bias_B_nT) &&
      finite(bias->gyro_bias_B)) {
    bm_ = to_crf(cfg_, Vec3<T>(bias->mag_bias_B_nT / T(1000)));
    bg_ = to_crf(cfg_, bias->gyro_bias_B);
  }
  P_ = P0_;
  dx_mean_.setZero();
  init_ = true;
  out_.value = Estimate{};
  publish(t_us);
  return Status::Ok;
}

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::init_from_wahba(const WahbaSolution<T>& w, const Vec3<T>& omega_meas_B,
                                              TimeUs t_us, const UkfBiasMemory<T>* bias) {
  if (!w.trusted()) return Status::NotReady;
  Vec3<T> omega = omega_meas_B;
  if (kBias && bias != nullptr && bias->valid && finite(bias->gyro_bias_B)) {
    omega -= bias->gyro_bias_B;
  }
  return init(w.q_BN, finite(omega) ? omega : Vec3<T>(Vec3<T>::Zero()), t_us, bias);
}

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::set_covariance(const MatL& P) {
  if (!P.allFinite() || !((P - P.transpose()).cwiseAbs().maxCoeff() <= T(0))) {
    return Status::InvalidArgument;
  }
  P_ = P;
  return Status::Ok;
}

template <class T, bool kBias>
void AttitudeUkf<T, kBias>::fault(std::uint16_t bit) { out_.value.faults |= bit; }

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::predict(const Vec3<T>& torque_C, const Vec3<T>& dipole_C, const Vec3<T>& field_N_T,
                                      const Vec3<T>* gyro_C, T dt) {
  // Step 1.1: error sigma points from the lower Cholesky factor of (L+λ)P = γ² P.
  const bool q_first = cfg_.process_noise_before_sigma;
  MatL Lo;
  Status st = Status::Ok;
  if (!P_.allFinite() || !cholesky_lower<T, L>(q_first ? MatL(P_ + Q_) : P_, Lo)) {
    fault(kUkfFaultCholP);
    ++out_.value.p_reset_count;
    P_ = P0_;  // documented recovery: keep the state, restart the covariance
    (void)cholesky_lower<T, L>(q_first ? MatL(P_ + Q_) : P_, Lo);  // P0 (+Q) SPD by configure()
    st = Status::Numerical;
  }
  const MatL Sq = gamma_ * Lo;
  const Vec3<T> magnet_C = to_crf(cfg_, cfg_.magnet_B) + dipole_C;  // magnet + coils
  const bool magnet = magnet_C.squaredNorm() > T(0) && field_N_T.squaredNorm() > T(0);
  // Steps 1.2–1.4: full sigma points, propagated.
  for (int j = 0; j < S; ++j) {
    VecL d = VecL::Zero();
    if (j >= 1 && j <= L) d = Sq.col(j - 1);
    if (j > L) d = -Sq.col(j - 1 - L);
    dX_.col(j) = d;
    AttitudeRate<T> x;
    x.q = math::compose(expand<T>(d.template head<3>()), q_);
    x.omega = w_ + d.template segment<3>(3);
    if (gyro_C != nullptr) {
      // Gyro propagation: ω_i = ω̄ − b_gyro,i held over dt (exact rotation).
      Vec3<T> bg = Vec3<T>::Zero();
      if constexpr (kBias) bg = bg_ + d.template segment<3>(9);
      x.omega = *gyro_C - bg;
      x.q = math::propagate(x.q, x.omega, dt);
    } else {
      // Magnet + coil torque m × B_C at the sigma point's attitude (held over dt).
      const Vec3<T> tq = magnet ? Vec3<T>(torque_C + magnet_C.cross(math::rotate(x.q, field_N_T))) : torque_C;
      x = rk4_propagate(model_, x, tq, dt, cfg_.rk4_substeps);
    }
    sig_[j].q = x.q;
    sig_[j].w = x.omega;
  }
  // Step 1.5: a-priori state, weighted quaternion sum (same hemisphere) normalised.
  const Quat<T>& q0 = sig_[0].q;
  T qs[4] = {T(0), T(0), T(0), T(0)};
  Vec3<T> ws = Vec3<T>::Zero();
  for (int j = 0; j < S; ++j) {
    const Quat<T>& q = sig_[j].q;
    const T wgt = j == 0 ? wm0_ : wi_;
    const T sgn = (q.w * q0.w + q.x * q0.x + q.y * q0.y + q.z * q0.z) < T(0) ? -wgt : wgt;
    qs[0] += sgn * q.w; qs[1] += sgn * q.x; qs[2] += sgn * q.y; qs[3] += sgn * q.z;
    ws += wgt * sig_[j].w;
  }
  q_ = math::normalized(Quat<T>(qs[0], qs[1], qs[2], qs[3]));
  w_ = ws;
  // Steps 1.6–1.8: back to error states (bias parts are unchanged by the propagation).
  const Quat<T> q_inv = math::inverse(q_);
  dx_mean_.setZero();
  for (int j = 0; j < S; ++j) {
    dX_.col(j).template head<3>() = math::normalized(math::compose(sig_[j].q, q_inv)).vec();
    dX_.col(j).template segment<3>(3) = sig_[j].w - w_;
    dx_mean_ += (j == 0 ? wm0_ : wi_) * dX_.col(j);
  }
  dX_.colwise() -= dx_mean_;
  math::Mat<T, L, S> Wd = wi_ * dX_;
  Wd.col(0) = wc0_ * dX_.col(0);
  P_ = Wd.lazyProduct(dX_.transpose());
  if (!q_first) P_ += Q_;  // Eq. 5.23 / step 1.8
  return st;
}

template <class T, bool kBias>
void AttitudeUkf<T, kBias>::update(const UkfInput<T>& in, bool gyro_is_measurement) {
  Estimate& o = out_.value;
  o.residual.setZero();
  o.innovation_var.setZero();
  o.blocks = 0;
  // Steps 2.2–2.7: eclipse, fresh-sample and finiteness gating per block.
  const bool sun_ok = usable_dir(in.sun_B) && usable_dir(in.sun_N);
  const bool mag_ok = usable_dir(in.mag_B_nT) && usable_dir(in.mag_N_nT);
  const bool gyr_ok = finite(in.omega_meas_B);
  if ((in.sun_fresh && !in.eclipse && !sun_ok) || (in.mag_fresh && !mag_ok) || (in.gyro_fresh && !gyr_ok)) {
    fault(kUkfFaultInputNonFinite);
  }
  const bool use_sun = in.sun_fresh && !in.eclipse && sun_ok;
  const bool use_mag = in.mag_fresh && mag_ok;
  const bool use_gyr = in.gyro_fresh && gyr_ok && gyro_is_measurement;
  if (!use_sun && !use_mag && !use_gyr) return;
  o.blocks = std::uint8_t((use_sun ? kBlockSun : 0) | (use_mag ? kBlockMag : 0) | (use_gyr ? kBlockGyro : 0));

  VecM z = VecM::Zero();
  const Vec3<T> sN = use_sun ? Vec3<T>(in.sun_N.normalized()) : Vec3<T>(Vec3<T>::Zero());
  const Vec3<T> bN = use_mag ? Vec3<T>(kBias ? Vec3<T>(in.mag_N_nT / T(1000)) : Vec3<T>(in.mag_N_nT.normalized()))
                             : Vec3<T>(Vec3<T>::Zero());
  if (use_sun) z.template segment<3>(0) = to_crf(cfg_, Vec3<T>(in.sun_B.normalized()));
  if (use_mag) z.template segment<3>(3) = to_crf(cfg_, Vec3<T>(in.mag_B_nT.normalized()));
  if (use_gyr) z.template segment<3>(6) = to_crf(cfg_, in.omega_meas_B);

  // Step 2.5: predicted measurements, one DCM per sigma point.
  math::Mat<T, M, S> Z = math::Mat<T, M, S>::Zero();
  for (int j = 0; j < S; ++j) {
    const math::Mat3<T> A = math::to_dcm(sig_[j].q);
    if (use_sun) Z.col(j).template segment<3>(0) = A * sN;
    if (use_mag) {
      if constexpr (kBias) {
        const Vec3<T> m = A * bN + bm_ + dX_.col(j).template segment<3>(6);
        Z.col(j).template segment<3>(3) = m / m.norm();
      } else {
        Z.col(j).template segment<3>(3) = A * bN;
      }
    }
    if (use_gyr) {
      if constexpr (kBias) {
        Z.col(j).template segment<3>(6) = sig_[j].w + bg_ + dX_.col(j).template segment<3>(9);
      } else {
        Z.col(j).template segment<3>(6) = sig_[j].w;
      }
    }
  }
  VecM zbar = wm0_ * Z.col(0);
  for (int j = 1; j < S; ++j) zbar += wi_ * Z.col(j);
  Z.colwise() -= zbar;
  // Step 2.8: Eq. 5.31, 5.32.
  math::Mat<T, M, S> Wz = wi_ * Z;
  Wz.col(0) = wc0_ * Z.col(0);
  MatM Pzz = Wz.lazyProduct(Z.transpose());
  Pzz.diagonal() += R_;
  if (use_sun) add_sun_variance(cfg_, R_, in.sun_var_B, Pzz);
  const math::Mat<T, L, M> Pxz = dX_.lazyProduct(Wz.transpose());
  MatM Lz;
  if (!Pzz.allFinite() || !cholesky_lower<T, M>(Pzz, Lz)) {
    fault(kUkfFaultCholPzz);
    return;
  }
  // Steps 2.9–2.13.
  math::Mat<T, L, M> K = cholesky_solve<T, M, L>(Lz, math::Mat<T, M, L>(Pxz.transpose())).transpose();  // Eq. 5.30
  const VecM r = z - zbar;
  VecM rr = r;
  if (!use_sun) rr.template segment<3>(0).setZero();
  if (!use_mag) rr.template segment<3>(3).setZero();
  if (!use_gyr) rr.template segment<3>(6).setZero();
  bool gated_gain = false;
  if constexpr (kBias) {
    if (cfg_.mag_bias_needs_sun && !use_sun) {
      K.template middleRows<3>(6).setZero();
      gated_gain = true;
    }
  }
  const VecL dx = dx_mean_ + K.lazyProduct(rr);  // Eq. 6.5 (plus the a-priori error mean)
  q_ = corrected<T>(q_, dx.template head<3>());  // Eq. 6.6, step 2.11
  w_ += dx.template segment<3>(3);
  if constexpr (kBias) {
    bm_ += dx.template segment<3>(6);
    bg_ += dx.template segment<3>(9);
  }
  dx_mean_.setZero();
  if (gated_gain) {
    const MatL KPxz = K.lazyProduct(Pxz.transpose());
    const math::Mat<T, L, M> KPzz = K.lazyProduct(Pzz);
    P_ = P_ - KPxz - KPxz.transpose() + KPzz.lazyProduct(K.transpose());
  } else {
    const math::Mat<T, L, M> KPzz = K.lazyProduct(Pzz);
    P_ -= KPzz.lazyProduct(K.transpose());  // Eq. 5.33
  }
  const MatL Pt = P_.transpose();  // no aliasing: P_ = ½(P_ + P_ᵀ) in place is wrong
  P_ = T(0.5) * (P_ + Pt);
  o.residual = rr;
  o.innovation_var = Pzz.diagonal();
}

template <class T, bool kBias>
Status AttitudeUkf<T, kBias>::step(const UkfInput<T>& in) {
  if (!init_) {
    out_.valid = false;
    out_.value.faults = kUkfFaultNotInitialised;
    return Status::NotReady;
  }
  out_.value.faults = 0;
  T dt = cfg_.dt_s;
  if (std::isfinite(in.dt_s) && in.dt_s > T(0) && in.dt_s <= T(100) * cfg_.dt_s) {
    dt = in.dt_s;
  } else if (!(in.dt_s == T(0))) {
    fault(kUkfFaultInputNonFinite);
  }
  Vec3<T> torque = Vec3<T>::Zero();
  if (finite(in.torque_B)) {
    torque = to_crf(cfg_, in.torque_B);
  } else {
    fault(kUkfFaultInputNonFinite);
  }
  Vec3<T> dipole = Vec3<T>::Zero();
  if (finite(in.dipole_B)) {
    dipole = to_crf(cfg_, in.dipole_B);
  } else {
    fault(kUkfFaultInputNonFinite);
  }
  const Quat<T> q_prev = q_;
  const Vec3<T> w_prev = w_, bm_prev = bm_, bg_prev = bg_;
  const bool field_ok = usable_dir(in.mag_N_nT);
  const Vec3<T> field_N_T = field_ok ? Vec3<T>(in.mag_N_nT * T(1e-9)) : Vec3<T>(Vec3<T>::Zero());
  const bool gyro_prop = cfg_.gyro_propagation && in.gyro_fresh && finite(in.omega_meas_B);
  const Vec3<T> gyro_C = gyro_prop ? to_crf(cfg_, in.omega_meas_B) : Vec3<T>(Vec3<T>::Zero());
  (void)predict(torque, dipole, field_N_T, gyro_prop ? &gyro_C : nullptr, dt);
  // A-priori state: the sigma mean plus the error-state mean (update() adds dx_mean_ too; with
  // the small α the weighted sum alone loses the rate to float cancellation).
  out_.value.omega_prior_BN_B = to_sbrf(cfg_, Vec3<T>(w_ + dx_mean_.template segment<3>(3)));
  out_.value.q_prior_BN = to_sbrf(cfg_, corrected<T>(q_, dx_mean_.template head<3>()));
  update(in, !gyro_prop);
  const bool ok_state = std::isfinite(q_.norm()) && finite(w_) && finite(bm_) && finite(bg_) &&
                        P_.allFinite() && std::isfinite(w_.norm());
  if (!ok_state) {
    fault(kUkfFaultStateNonFinite);
    q_ = q_prev;
    w_ = w_prev;
    bm_ = bm_prev;
    bg_ = bg_prev;
    P_ = P0_;
    ++out_.value.p_reset_count;
    out_.value.residual.setZero();
    out_.value.innovation_var.setZero();
  }
  if (!out_.value.residual.allFinite()) out_.value.residual.setZero();
  if (!out_.value.innovation_var.allFinite()) out_.value.innovation_var.setZero();
  if (out_.value.faults != 0) ++out_.value.fault_count;
  publish(in.t_us);
  return out_.value.faults == 0 ? Status::Ok : Status::Numerical;
}

template <class T, bool kBias>
void AttitudeUkf<T, kBias>::publish(TimeUs t_us) {
  Estimate& o = out_.value;
  o.q_BN = to_sbrf(cfg_, q_);  // step 2.14
  o.omega_BN_B = to_sbrf(cfg_, w_);
  o.mag_bias_B_nT = to_sbrf(cfg_, Vec3<T>(T(1000) * bm_));
  o.gyro_bias_B = to_sbrf(cfg_, bg_);
  o.p_diag = P_.diagonal();
  const T pm = P_.diagonal().template head<3>().maxCoeff();
  o.attitude_sigma_rad = T(2) * std::sqrt(pm > T(0) ? pm : T(0));
  out_.t_us = t_us;
  out_.valid = init_;
}

template <class T, bool kBias>
UkfBiasMemory<T> AttitudeUkf<T, kBias>::bias_memory() const {
  UkfBiasMemory<T> m;
  m.mag_bias_B_nT = to_sbrf(cfg_, Vec3<T>(T(1000) * bm_));
  m.gyro_bias_B = to_sbrf(cfg_, bg_);
  m.valid = kBias && init_;
  return m;
}

template class AttitudeUkf<float, false>;
template class AttitudeUkf<float, true>;
template class AttitudeUkf<double, false>;
template class AttitudeUkf<double, true>;

}  // namespace adcs::est

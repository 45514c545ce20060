#include "estimation/rate_ekf/rate_ekf.hpp"

#include <cmath>

#include "estimation/rate_ekf/rate_model.hpp"

namespace adcs::est::rate {

using math::Mat3f;
using math::Vec3f;

Vec3f field_step_B(const math::Quatf& q_BN_est, const Vec3f& bN_prev, const Vec3f& bN_now) {
  const float a = bN_prev.norm(), b = bN_now.norm();
  if (!(a > 0.0f) || !(b > 0.0f)) return Vec3f::Zero();
  return math::rotate(q_BN_est, Vec3f(bN_now / b - bN_prev / a));
}

RateEkf::RateEkf(const RateEkfConfig& cfg) : cfg_(cfg) { reset(); }

void RateEkf::reset(const Vec3f& omega0) {
  x_ = omega0;
  P_ = cfg_.p0 * Mat3f::Identity();
  have_prev_ = false;
  started_ = false;
  updates_ = 0;
}

void RateEkf::predict(float dt) {
  const Mat3f phi = Mat3f::Identity() + euler_jacobian(cfg_.J_kgm2, x_) * dt;  // seed Φ = I + F Δt
  x_ = propagate_rate(cfg_.J_kgm2, x_, dt);
  P_ = phi * P_ * phi.transpose() + (cfg_.q_psd * dt) * Mat3f::Identity();
  P_ = 0.5f * (P_ + P_.transpose());
}

Status RateEkf::update(const Vec3f& b_now, float dt, const Vec3f& d_B, const Vec3f& w_prev) {
  const Vec3f b_prev = b_prev_ + d_B;
  const Vec3f z = b_now - b_prev;
  Vec3f h;
  Mat3f H;
  if (cfg_.exact_rotation) {
    const Vec3f w_mid = 0.5f * (w_prev + x_);
    if (w_mid.norm() * dt > cfg_.max_step_angle_rad) return Status::Ok;  // beyond the model: skip
    Vec3f g;
    Mat3f G;
    cayley_vector(w_mid, dt, g, G);
    const Mat3f S = math::skew<float>(Vec3f(b_prev + b_now));
    h = S * g;
    H = S * G;
  } else {
    H = math::skew<float>(b_prev) * dt;  // seed 000 §5.1, sign of z corrected
    h = H * x_;
  }
  const float r = 2.0f * cfg_.sigma_b_rad * cfg_.sigma_b_rad;
  const Mat3f Rm = r * Mat3f::Identity();
  const Mat3f Sinn = H * P_ * H.transpose() + Rm;
  const float det = Sinn.determinant();
  if (!(std::fabs(det) > 1e-30f)) return Status::Numerical;
  const Mat3f K = P_ * H.transpose() * Sinn.inverse();
  x_ += K * (z - h);
  const Mat3f ikh = Mat3f::Identity() - K * H;
  P_ = ikh * P_ * ikh.transpose() + K * Rm * K.transpose();  // Joseph form
  P_ = 0.5f * (P_ + P_.transpose());
  ++updates_;
  return Status::Ok;
}

Status RateEkf::step(const Vec3f& b_B, bool b_valid, TimeUs t_us, const Vec3f& d_B) {
  if (b_valid && !b_B.allFinite()) return Status::InvalidArgument;
  if (started_ && t_us < t_prev_) return Status::InvalidArgument;
  const float dt = started_ ? static_cast<float>(t_us - t_prev_) * 1e-6f : 0.0f;
  const Vec3f w_prev = x_;
  if (dt > 0.0f) predict(dt);
  if (!started_) t_last_update_ = t_us;
  started_ = true;
  t_prev_ = t_us;
  const float nb = b_valid ? b_B.norm() : 0.0f;
  if (!(nb > 0.0f)) {  // outage: propagate only (seed 000 §5.2 "switched off")
    have_prev_ = false;
    return Status::Ok;
  }
  const Vec3f b = b_B / nb;
  const float gap = static_cast<float>(t_us - t_last_update_) * 1e-6f;
  if (gap > cfg_.max_gap_s) {  // seed 000 §5.3 re-initialisation after an eclipse
    P_ = cfg_.p_reinit * Mat3f::Identity();
    updates_ = 0;
    t_last_update_ = t_us;
  }
  Status s = Status::Ok;
  if (have_prev_ && dt > 0.0f) {
    s = update(b, dt, d_B, w_prev);
    t_last_update_ = t_us;
  }
  b_prev_ = b;
  have_prev_ = true;
  return s;
}

Stamped<RateEstimate> RateEkf::estimate() const {
  Stamped<RateEstimate> e;
  e.value.omega_BN_B = x_;
  e.value.sigma_rad_s = P_.diagonal().cwiseMax(0.0f).cwiseSqrt();
  e.value.updates = updates_;
  e.t_us = t_prev_;
  e.valid = started_ && updates_ >= static_cast<std::uint32_t>(cfg_.min_updates) &&
            e.value.sigma_rad_s.maxCoeff() < cfg_.valid_sigma_rad_s;
  return e;
}

}  // namespace adcs::est::rate

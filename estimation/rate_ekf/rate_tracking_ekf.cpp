#include "estimation/rate_ekf/rate_tracking_ekf.hpp"

#include <cmath>

#include "estimation/rate_ekf/rate_model.hpp"

namespace adcs::est::rate {

using math::Mat3f;
using math::Vec3f;

namespace {

// exp([θ×]) (Rodrigues), the active rotation by the rotation vector θ.
Mat3f rodrigues(const Vec3f& th) {
  const float a = th.norm();
  const Mat3f k = math::skew<float>(th);
  if (a < 1e-4f) return Mat3f::Identity() + k + 0.5f * k * k;
  return Mat3f::Identity() + (std::sin(a) / a) * k + ((1.0f - std::cos(a)) / (a * a)) * (k * k);
}

}  // namespace

RateTrackingEkf::RateTrackingEkf(const TrackingConfig& cfg) : cfg_(cfg) { reset(); }

void RateTrackingEkf::reset(const Vec3f& omega0) {
  w_ = omega0;
  P_ = Mat6f::Identity() * cfg_.p0;
  tracking_ = false;
  started_ = false;
  updates_ = 0;
}

void RateTrackingEkf::start(const Vec3f& b, float p_rate) {
  b_ = b;
  P_.setZero();
  P_.topLeftCorner<3, 3>() = p_rate * Mat3f::Identity();
  P_.bottomRightCorner<3, 3>() = (cfg_.sigma_b_rad * cfg_.sigma_b_rad) * Mat3f::Identity();
  tracking_ = true;
  updates_ = 0;
}

void RateTrackingEkf::predict(float dt, const Vec3f& d_B) {
  const Mat3f f = Mat3f::Identity() + euler_jacobian(cfg_.J_kgm2, w_) * dt;  // seed Φ = I + F Δt
  const Vec3f w1 = propagate_rate(cfg_.J_kgm2, w_, dt);
  const Mat3f rot = rodrigues(Vec3f(-0.5f * dt * (w_ + w1)));  // body sees −ω
  b_ = rot * (b_ + d_B);
  w_ = w1;
  Mat6f phi = Mat6f::Zero();
  phi.topLeftCorner<3, 3>() = f;
  phi.bottomRightCorner<3, 3>() = rot;
  phi.bottomLeftCorner<3, 3>() = math::skew<float>(b_) * dt;  // ∂(−ω×b Δt)/∂ω
  P_ = phi * P_ * phi.transpose();
  const bool early = updates_ < static_cast<std::uint32_t>(cfg_.anneal_updates);
  P_.topLeftCorner<3, 3>() += ((early ? cfg_.q_psd_start : cfg_.q_psd) * dt) * Mat3f::Identity();
  P_.bottomRightCorner<3, 3>() += (cfg_.qb_psd * dt) * Mat3f::Identity();
  P_ = 0.5f * (P_ + P_.transpose());
}

Status RateTrackingEkf::update(const Vec3f& b) {
  const float r = cfg_.sigma_b_rad * cfg_.sigma_b_rad;
  const Mat3f S = P_.bottomRightCorner<3, 3>() + r * Mat3f::Identity();
  if (!(std::fabs(S.determinant()) > 1e-30f)) return Status::Numerical;
  const math::Mat<float, 6, 3> K = P_.rightCols<3>() * S.inverse();  // P Hᵀ S⁻¹, H = [0 I]
  const Vec3f innov = b - b_;
  const math::Vec<float, 6> dx = K * innov;
  w_ += dx.head<3>();
  b_ += dx.tail<3>();
  b_.normalize();
  math::Mat<float, 6, 6> ikh = Mat6f::Identity();
  ikh.rightCols<3>() -= K;  // I − K H
  P_ = ikh * P_ * ikh.transpose() + (r * K) * K.transpose();  // Joseph form
  P_ = 0.5f * (P_ + P_.transpose());
  ++updates_;
  return Status::Ok;
}

Status RateTrackingEkf::step(const Vec3f& b_B, bool b_valid, TimeUs t_us, const Vec3f& d_B) {
  if (b_valid && !b_B.allFinite()) return Status::InvalidArgument;
  if (started_ && t_us < t_prev_) return Status::InvalidArgument;
  const float dt = started_ ? static_cast<float>(t_us - t_prev_) * 1e-6f : 0.0f;
  if (dt > 0.0f) predict(dt, tracking_ ? d_B : Vec3f::Zero());
  if (!started_) t_last_update_ = t_us;
  started_ = true;
  t_prev_ = t_us;
  const float nb = b_valid ? b_B.norm() : 0.0f;
  if (!(nb > 0.0f)) return Status::Ok;  // outage: propagate only
  const Vec3f b = b_B / nb;
  const float gap = static_cast<float>(t_us - t_last_update_) * 1e-6f;
  t_last_update_ = t_us;
  if (!tracking_) {
    start(b, cfg_.p0);
    return Status::Ok;
  }
  if (gap > cfg_.max_gap_s) {  // seed 000 §5.3 re-initialisation, ω kept
    start(b, cfg_.p_reinit);
    return Status::Ok;
  }
  return update(b);
}

Stamped<RateEstimate> RateTrackingEkf::estimate() const {
  Stamped<RateEstimate> e;
  e.value.omega_BN_B = w_;
  e.value.sigma_rad_s = P_.topLeftCorner<3, 3>().diagonal().cwiseMax(0.0f).cwiseSqrt();
  e.value.updates = updates_;
  e.t_us = t_prev_;
  e.valid = tracking_ && updates_ >= static_cast<std::uint32_t>(cfg_.min_updates) &&
            e.value.sigma_rad_s.maxCoeff() < cfg_.valid_sigma_rad_s;
  return e;
}

}  // namespace adcs::est::rate

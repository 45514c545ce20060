#include "control/pointing/rate_guard.hpp"

#include <cmath>

namespace adcs::control::pointing {

Status RateGuard::configure(const RateGuardConfig& cfg) {
  if (!(cfg.omega_max_rad_s > 0.0F) || !std::isfinite(cfg.omega_max_rad_s) || cfg.persist == 0) {
    return Status::InvalidArgument;
  }
  cfg_ = cfg;
  reset();
  return Status::Ok;
}

bool RateGuard::update(const Vec3f& omega_BN_B, bool valid) {
  if (tripped_ || !valid || !omega_BN_B.allFinite()) {
    return tripped_;
  }
  const float lim = cfg_.omega_max_rad_s;
  if (omega_BN_B.squaredNorm() > lim * lim) {
    count_ = static_cast<std::uint16_t>(count_ + 1U);
    tripped_ = count_ >= cfg_.persist;
  } else {
    count_ = 0;
  }
  return tripped_;
}

}  // namespace adcs::control::pointing

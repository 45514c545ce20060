// Rate guard of the pointing mode: requests DETUMBLE when |ω_BN| stays above a threshold for
// `persist` consecutive steps (one high sample from a glitch does not leave POINTING). The
// mode machine (issue F, modes/) owns the transition and its hysteresis; this only raises the
// request. Invalid rate samples neither count nor reset the counter.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

struct RateGuardConfig {
  float omega_max_rad_s = 0.0349F;  //!< [rad/s] 2 deg/s (slews need 0.72 deg/s, §6.6.2)
  std::uint16_t persist = 10;       //!< [steps] consecutive samples above before requesting
};

class RateGuard {
 public:
  [[nodiscard]] Status configure(const RateGuardConfig& cfg);
  /// Feeds one rate sample; returns true (request DETUMBLE) once tripped, until reset().
  [[nodiscard]] bool update(const Vec3f& omega_BN_B, bool valid);
  void reset() { count_ = 0; tripped_ = false; }
  [[nodiscard]] bool tripped() const { return tripped_; }

 private:
  RateGuardConfig cfg_{};
  std::uint16_t count_ = 0;
  bool tripped_ = false;
};

}  // namespace adcs::control::pointing

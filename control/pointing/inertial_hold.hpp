// Inertial-hold reference: a fixed attitude q_RN (commanded, or the attitude at entry),
// omega_RN_R = 0, omega_dot_RN_R = 0.
#pragma once
#include <cmath>

#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

/// Reference holding q_RN; invalid if q_RN is not (close to) a unit quaternion.
[[nodiscard]] inline StampedReference inertial_hold_reference(const Quatf& q_RN, TimeUs t_us) {
  StampedReference out;
  out.t_us = t_us;
  const float n = q_RN.norm();
  if (!(std::abs(n - 1.0F) < 1e-3F)) {
    return out;
  }
  out.value.q_RN = math::normalized(q_RN);
  out.valid = true;
  return out;
}

}  // namespace adcs::control::pointing

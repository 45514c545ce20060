// Boresight reference (issue H, docs/POINTING.md "Session 6: passes"): a reference whose
// rotation about its z_R axis (the boresight, e.g. the line of sight to a ground station) is
// left free and taken from the body, so only the pointing of z_B is controlled.
// Swing–twist split of the error q_BR = compose(s, t): t = (w, 0, 0, z)/|·| is the twist about
// z_R and s the swing with no z component (Hamilton product: compose(s, t) = t ⊗ s has
// w = t_w s_w, z = s_w t_z when s_z = t_x = t_y = 0). The returned reference R' has
// q_R'N = compose(t, q_RN), so q_BR' = s: its angle is the angle between z_B and z_R.
// The rates are rotated into R' (the twist's own rate is not added: it is the body's, and the
// controller then only damps the body's z rate towards the reference's).
#pragma once
#include <cmath>

#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

/// ref with its twist about z_R replaced by the body's (q_BN); ref unchanged when invalid or
/// when the twist is undefined (error of 180° about an axis ⊥ z_R).
inline StampedReference boresight_reference(const StampedReference& ref, const Quatf& q_BN) {
  if (!ref.valid) return ref;
  const Quatf q_BR = math::attitude_error(q_BN, ref.value.q_RN);
  const float n = std::sqrt(q_BR.w * q_BR.w + q_BR.z * q_BR.z);
  if (!(n > 1e-6F)) return ref;
  const Quatf t{q_BR.w / n, 0.0F, 0.0F, q_BR.z / n};
  StampedReference out = ref;
  out.value.q_RN = math::normalized(math::compose(t, ref.value.q_RN));
  out.value.omega_RN_R = math::rotate(t, ref.value.omega_RN_R);
  out.value.omega_dot_RN_R = math::rotate(t, ref.value.omega_dot_RN_R);
  return out;
}

}  // namespace adcs::control::pointing

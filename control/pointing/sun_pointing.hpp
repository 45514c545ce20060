// Sun-pointing reference: a chosen body axis a_B points at the Sun; a second body axis c_B
// (perpendicular part used) points as close as possible to the orbit normal h = r × v.
// R is defined so that B = R means exactly that: dcm_RN = T_B T_Nᵀ with the orthonormal
// triads T_B = [â, ĉ⊥, â × ĉ⊥] (B components) and T_N = [ŝ, ĥ⊥, ŝ × ĥ⊥] (N components),
// the TRIAD construction (Shuster & Oh 1981, J. Guid. Control 4(1)).
// Rate: the Sun moves 0.986°/day and h precesses with the node (≈ 1°/day for a
// sun-synchronous orbit), ≈ 2e-7 rad/s: omega_RN_R = 0 and omega_dot_RN_R = 0.
// If the Sun is within kSunSecondaryMin of the orbit normal (β ≈ ±90°) the secondary target
// becomes the N z axis (or the N x axis if that is parallel too).
#pragma once
#include "common/core/status.hpp"
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

inline constexpr float kSunSecondaryMinSin = 0.0349F;  //!< sin 2°: secondary-target switch

class SunPointingReference {
 public:
  /// a_B: body axis to point at the Sun; c_B: secondary body axis (not parallel to a_B).
  [[nodiscard]] Status configure(const Vec3f& a_B, const Vec3f& c_B);
  /// Valid if nav.sun_valid (r, v are used only for the secondary target; if nav.valid is
  /// false the N z axis is the secondary target).
  [[nodiscard]] StampedReference evaluate(const NavInput& nav) const;

 private:
  Mat3f t_B_ = Mat3f::Identity();  //!< body triad (columns)
  bool configured_ = false;
};

}  // namespace adcs::control::pointing

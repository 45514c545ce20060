// Orbit reference frame O (seed 001 §2.2.3, "ORF"): z_O nadir (towards the Earth's centre),
// x_O in the orbit plane perpendicular to z_O (along the velocity for a circular orbit),
// y_O = z_O × x_O completing the right-handed triad, i.e. y_O = −(orbit normal).
//   z_O = −r/|r|,  y_O = (z_O × v)/|z_O × v| = −(r × v)/|r × v|,  x_O = y_O × z_O.
// Roll, pitch, yaw are the rotations about x_O, y_O, z_O (seed 001 §2.2.3).
// dcm_ON has the O axes as rows in N components: v_O = dcm_ON * v_N.
#pragma once
#include <cmath>

#include "common/core/status.hpp"
#include "common/math/quaternion.hpp"
#include "common/math/types.hpp"

namespace adcs::est {

/// dcm_ON from position and velocity in N (any consistent units).
/// InvalidArgument if r is ~0 or r and v are ~parallel (|r̂ × v̂| < 1e-6).
template <class T>
Result<math::Mat3<T>> dcm_ON(const math::Vec3<T>& r_N, const math::Vec3<T>& v_N) {
  const T rn = r_N.norm(), vn = v_N.norm();
  if (!(rn > T(0)) || !(vn > T(0)) || !std::isfinite(rn) || !std::isfinite(vn)) {
    return Status::InvalidArgument;
  }
  const math::Vec3<T> z = -r_N / rn;
  const math::Vec3<T> zxv = z.cross(v_N / vn);
  const T h = zxv.norm();
  if (!(h > T(1e-6))) {
    return Status::InvalidArgument;
  }
  const math::Vec3<T> y = zxv / h;
  const math::Vec3<T> x = y.cross(z);
  math::Mat3<T> m;
  m.row(0) = x.transpose();
  m.row(1) = y.transpose();
  m.row(2) = z.transpose();
  return m;
}

/// q_ON (attitude of O relative to N), see dcm_ON.
template <class T>
Result<math::Quat<T>> q_ON(const math::Vec3<T>& r_N, const math::Vec3<T>& v_N) {
  const Result<math::Mat3<T>> m = dcm_ON(r_N, v_N);
  if (!m.ok()) {
    return m.status();
  }
  return math::from_dcm(m.value());
}

}  // namespace adcs::est

// Attitude quaternions — THE convention of this project (docs/CONVENTIONS.md):
//
//  * Hamilton algebra (i*j = k), stored scalar first: q = (w, x, y, z).
//  * q_BN is the attitude of frame B relative to frame N. If B is N turned by the angle θ
//    about the unit axis e (right hand), q_BN = (cos θ/2, sin θ/2 · e).
//  * dcm_BN = to_dcm(q_BN) maps N components into B components: v_B = dcm_BN · v_N.
//    In quaternion algebra v_B = q_BN* ⊗ v_N ⊗ q_BN (a frame rotation; seed 001 Eq. A.13).
//  * Composition mirrors DCM products: q_CN = compose(q_CB, q_BN)  ⇔  dcm_CN = dcm_CB · dcm_BN.
//    (In Hamilton algebra that is q_CN = q_BN ⊗ q_CB; only this file multiplies raw quaternions.)
//  * Kinematics: dq_BN/dt = ½ q_BN ⊗ (0, ω_BN_B).
//
// Pinned by tests/unit/common/quaternion_test.cpp: B = N turned +90° about z gives
// q_BN = (cos 45°, 0, 0, sin 45°), x_B = y_N, and x_N has components (0, −1, 0) in B.
//
// Seed 001 App. A writes the scalar last and its Eq. (A.8) product matrix is the Hamilton
// product with swapped arguments; nothing here is transcribed from it without a test.
#pragma once
#include <cmath>

#include "common/math/types.hpp"

namespace adcs::math {

template <class T>
struct Quat {
  T w = T(1), x = T(0), y = T(0), z = T(0);

  constexpr Quat() = default;
  constexpr Quat(T w_, T x_, T y_, T z_) : w(w_), x(x_), y(y_), z(z_) {}
  Quat(T w_, const Vec3<T>& v) : w(w_), x(v.x()), y(v.y()), z(v.z()) {}

  using Vec3T = Vec3<T>;  //!< vector type; lets Eigen expressions bind without deduction

  static constexpr Quat identity() { return Quat(); }

  Vec3<T> vec() const { return Vec3<T>(x, y, z); }
  T norm() const { return std::sqrt(w * w + x * x + y * y + z * z); }

  template <class U>
  Quat<U> cast() const { return Quat<U>(U(w), U(x), U(y), U(z)); }
};

using Quatf = Quat<float>;
using Quatd = Quat<double>;

/// Raw Hamilton product p ⊗ q. Attitude code outside this file uses compose().
template <class T>
Quat<T> hamilton(const Quat<T>& p, const Quat<T>& q) {
  return Quat<T>(p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
                 p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
                 p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
                 p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w);
}

template <class T>
Quat<T> conjugate(const Quat<T>& q) { return Quat<T>(q.w, -q.x, -q.y, -q.z); }

/// Inverse attitude of a unit quaternion: inverse(q_BN) = q_NB.
template <class T>
Quat<T> inverse(const Quat<T>& q) { return conjugate(q); }

/// Unit quaternion with non-negative scalar part (q and −q are the same attitude).
/// A zero or non-finite input returns identity; callers that care check norm() first.
template <class T>
Quat<T> normalized(const Quat<T>& q) {
  const T n = q.norm();
  if (!(n > T(0)) || !std::isfinite(n)) {
    return Quat<T>::identity();
  }
  const T s = (q.w < T(0) ? T(-1) : T(1)) / n;
  return Quat<T>(q.w * s, q.x * s, q.y * s, q.z * s);
}

/// q_CN = compose(q_CB, q_BN), mirroring dcm_CN = dcm_CB * dcm_BN.
template <class T>
Quat<T> compose(const Quat<T>& q_CB, const Quat<T>& q_BN) { return hamilton(q_BN, q_CB); }

/// Components in B of a vector given in N: v_B = rotate(q_BN, v_N) = dcm_BN * v_N.
template <class T>
Vec3<T> rotate(const Quat<T>& q_BN, const typename Quat<T>::Vec3T& v_N) {
  // v_B = v + 2 u × (u × v − w v) with u the vector part (expanded q* ⊗ v ⊗ q).
  const Vec3<T> u = q_BN.vec();
  const Vec3<T> t = T(2) * u.cross(v_N);
  return v_N - q_BN.w * t + u.cross(t);
}

/// dcm_BN from q_BN.
template <class T>
Mat3<T> to_dcm(const Quat<T>& q) {
  const T ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Mat3<T> m;
  m << ww + xx - yy - zz, T(2) * (xy + wz), T(2) * (xz - wy),
       T(2) * (xy - wz), ww - xx + yy - zz, T(2) * (yz + wx),
       T(2) * (xz + wy), T(2) * (yz - wx), ww - xx - yy + zz;
  return m;
}

/// q_BN from dcm_BN (Shepperd's method: picks the largest pivot, no branch divides by ~0).
template <class T>
Quat<T> from_dcm(const Mat3<T>& m) {
  const T tr = m.trace();
  const T d0 = m(0, 0), d1 = m(1, 1), d2 = m(2, 2);
  Quat<T> q;
  if (tr >= d0 && tr >= d1 && tr >= d2) {
    const T s = std::sqrt(T(1) + tr) * T(2);  // 4w
    q = Quat<T>(s / T(4), (m(1, 2) - m(2, 1)) / s, (m(2, 0) - m(0, 2)) / s, (m(0, 1) - m(1, 0)) / s);
  } else if (d0 >= d1 && d0 >= d2) {
    const T s = std::sqrt(T(1) + d0 - d1 - d2) * T(2);  // 4x
    q = Quat<T>((m(1, 2) - m(2, 1)) / s, s / T(4), (m(0, 1) + m(1, 0)) / s, (m(0, 2) + m(2, 0)) / s);
  } else if (d1 >= d2) {
    const T s = std::sqrt(T(1) + d1 - d0 - d2) * T(2);  // 4y
    q = Quat<T>((m(2, 0) - m(0, 2)) / s, (m(0, 1) + m(1, 0)) / s, s / T(4), (m(1, 2) + m(2, 1)) / s);
  } else {
    const T s = std::sqrt(T(1) + d2 - d0 - d1) * T(2);  // 4z
    q = Quat<T>((m(0, 1) - m(1, 0)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s, s / T(4));
  }
  return normalized(q);
}

/// q_BN for B = N turned by angle [rad] about unit axis axis_N.
template <class T>
Quat<T> from_axis_angle(const Vec3<T>& axis, T angle) {
  const T h = angle / T(2);
  return Quat<T>(std::cos(h), std::sin(h) * axis);
}

/// Rotation vector (axis · angle [rad], angle in [0, π]) of a unit quaternion.
template <class T>
Vec3<T> to_rotation_vector(const Quat<T>& q_in) {
  const Quat<T> q = normalized(q_in);
  const Vec3<T> v = q.vec();
  const T s = v.norm();
  if (s < T(1e-6)) {
    return T(2) * v;  // small-angle limit, error O(θ³)
  }
  return v * (T(2) * std::atan2(s, q.w) / s);
}

/// Quaternion of a rotation vector (inverse of to_rotation_vector()).
template <class T>
Quat<T> from_rotation_vector(const Vec3<T>& rv) {
  const T angle = rv.norm();
  if (angle < T(1e-6)) {
    return normalized(Quat<T>(T(1), rv / T(2)));
  }
  return from_axis_angle<T>(rv / angle, angle);
}

/// Error attitude of B relative to the reference R: q_BR = compose(q_BN, inverse(q_RN)).
template <class T>
Quat<T> attitude_error(const Quat<T>& q_BN, const Quat<T>& q_RN) {
  return normalized(compose(q_BN, inverse(q_RN)));
}

/// Small-angle error vector of q_BR: 2·vec(q_BR) with w ≥ 0 [rad]; equals the rotation
/// vector to first order (seed 001 §6.1 error state, multiplicative form).
template <class T>
Vec3<T> small_angle_error(const Quat<T>& q_BR) {
  const Quat<T> q = normalized(q_BR);
  return T(2) * q.vec();
}

/// Quaternion of a small-angle error vector a = 2·vec(δq): δq = (sqrt(1 − |a/2|²), a/2),
/// saturated at 180° when |a| > 2.
template <class T>
Quat<T> from_small_angle_error(const Vec3<T>& a) {
  const Vec3<T> h = a / T(2);
  const T n2 = h.squaredNorm();
  if (n2 >= T(1)) {
    return normalized(Quat<T>(T(0), h));
  }
  return Quat<T>(std::sqrt(T(1) - n2), h);
}

/// Angle [rad] of the rotation between two attitudes, in [0, π].
template <class T>
T angle_between(const Quat<T>& q_BN, const Quat<T>& q_RN) {
  const Quat<T> e = attitude_error(q_BN, q_RN);
  return T(2) * std::atan2(e.vec().norm(), e.w);
}

/// Euler angles 1-2-3 (roll φ about x, then pitch θ about the rotated y, then yaw ψ about the
/// rotated z) for reporting only: dcm_BN = R3(ψ) R2(θ) R1(φ). Returns (φ, θ, ψ) [rad];
/// θ in [−π/2, π/2]. Near θ = ±90° φ and ψ are not separable (gimbal lock).
template <class T>
Vec3<T> to_euler123(const Quat<T>& q_BN) {
  const Mat3<T> c = to_dcm(q_BN);
  T s = c(2, 0);
  s = s > T(1) ? T(1) : (s < T(-1) ? T(-1) : s);
  return Vec3<T>(std::atan2(-c(2, 1), c(2, 2)), std::asin(s), std::atan2(-c(1, 0), c(0, 0)));
}

template <class T>
Quat<T> from_euler123(const Vec3<T>& e) {
  const Quat<T> q1 = from_axis_angle<T>(Vec3<T>::UnitX(), e.x());  // q_AN
  const Quat<T> q2 = from_axis_angle<T>(Vec3<T>::UnitY(), e.y());  // q_A'A
  const Quat<T> q3 = from_axis_angle<T>(Vec3<T>::UnitZ(), e.z());  // q_BA'
  return compose(q3, compose(q2, q1));
}

/// Kinematics: dq_BN/dt for body rate omega_BN_B [rad/s].
template <class T>
Quat<T> derivative(const Quat<T>& q_BN, const typename Quat<T>::Vec3T& omega_BN_B) {
  const Quat<T> d = hamilton(q_BN, Quat<T>(T(0), omega_BN_B));
  return Quat<T>(d.w / T(2), d.x / T(2), d.y / T(2), d.z / T(2));
}

/// Exact propagation for a rate constant over dt [s]: q(t+dt) = compose(exp(ω dt), q).
template <class T>
Quat<T> propagate(const Quat<T>& q_BN, const typename Quat<T>::Vec3T& omega_BN_B, T dt) {
  return normalized(compose(from_rotation_vector<T>(omega_BN_B * dt), q_BN));
}

}  // namespace adcs::math

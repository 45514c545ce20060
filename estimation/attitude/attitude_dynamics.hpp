// Onboard attitude model of the UKF predict step (seed 001 Table 6.1 step 1.4):
//   kinematics  dq_CN/dt = ½ q_CN ⊗ (0, ω)   (Eq. C.11, our convention: quaternion.hpp)
//   dynamics    I ω̇ = N − ω × (I ω)          (Euler, Eq. C.18), N = control + magnet torque
// integrated with classical RK4 over dt in `substeps` equal steps, quaternion normalised after
// each sub-step (§6.3.3 recommends one sub-step at the post-detumble rates).
#pragma once
#include "common/math/quaternion.hpp"

namespace adcs::est {

template <class T>
struct RigidBodyModel {
  math::Mat3<T> I = math::Mat3<T>::Identity();      //!< [kg m^2] inertia in the filter frame
  math::Mat3<T> I_inv = math::Mat3<T>::Identity();  //!< [1/(kg m^2)]
};

template <class T>
struct AttitudeRate {
  math::Quat<T> q;                                  //!< attitude of the filter frame rel. N
  math::Vec3<T> omega = math::Vec3<T>::Zero();      //!< [rad/s] rate, filter-frame components
};

template <class T>
inline math::Vec3<T> euler_rhs(const RigidBodyModel<T>& m, const math::Vec3<T>& w,
                               const math::Vec3<T>& torque) {
  return m.I_inv * (torque - w.cross(m.I * w));
}

/// One RK4 propagation of (q, ω) by dt [s] split into `substeps` (≥ 1, ≤ 64) steps.
template <class T>
inline AttitudeRate<T> rk4_propagate(const RigidBodyModel<T>& m, const AttitudeRate<T>& x0,
                                     const math::Vec3<T>& torque, T dt, int substeps) {
  const int n = substeps < 1 ? 1 : (substeps > 64 ? 64 : substeps);
  const T h = dt / T(n);
  AttitudeRate<T> x = x0;
  for (int s = 0; s < n; ++s) {
    using math::Quat;
    const auto add = [](const Quat<T>& q, const Quat<T>& d, T k) {
      return Quat<T>(q.w + k * d.w, q.x + k * d.x, q.y + k * d.y, q.z + k * d.z);
    };
    const Quat<T> k1q = math::derivative(x.q, x.omega);
    const math::Vec3<T> k1w = euler_rhs(m, x.omega, torque);
    const math::Vec3<T> w2 = x.omega + (h / T(2)) * k1w;
    const Quat<T> k2q = math::derivative(add(x.q, k1q, h / T(2)), w2);
    const math::Vec3<T> k2w = euler_rhs(m, w2, torque);
    const math::Vec3<T> w3 = x.omega + (h / T(2)) * k2w;
    const Quat<T> k3q = math::derivative(add(x.q, k2q, h / T(2)), w3);
    const math::Vec3<T> k3w = euler_rhs(m, w3, torque);
    const math::Vec3<T> w4 = x.omega + h * k3w;
    const Quat<T> k4q = math::derivative(add(x.q, k3q, h), w4);
    const math::Vec3<T> k4w = euler_rhs(m, w4, torque);
    const T c = h / T(6);
    x.q = math::normalized(Quat<T>(x.q.w + c * (k1q.w + T(2) * (k2q.w + k3q.w) + k4q.w),
                                   x.q.x + c * (k1q.x + T(2) * (k2q.x + k3q.x) + k4q.x),
                                   x.q.y + c * (k1q.y + T(2) * (k2q.y + k3q.y) + k4q.y),
                                   x.q.z + c * (k1q.z + T(2) * (k2q.z + k3q.z) + k4q.z)));
    x.omega += c * (k1w + T(2) * (k2w + k3w) + k4w);
  }
  return x;
}

}  // namespace adcs::est

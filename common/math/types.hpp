// Fixed-size linear-algebra types for flight code (Eigen, never dynamic-size: EIGEN_NO_MALLOC
// makes any heap use in Eigen an error at run time, and target builds fail to link malloc).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace adcs::math {

template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T, int R, int C> using Mat = Eigen::Matrix<T, R, C>;
template <class T, int N> using Vec = Eigen::Matrix<T, N, 1>;

using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;
using Mat3f = Mat3<float>;
using Mat3d = Mat3<double>;

/// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
template <class T>
Mat3<T> skew(const Vec3<T>& a) {
  Mat3<T> m;
  m << T(0), -a.z(), a.y(),
       a.z(), T(0), -a.x(),
       -a.y(), a.x(), T(0);
  return m;
}

template <class T> constexpr T kPi = T(3.14159265358979323846264338327950288);
template <class T> constexpr T deg2rad(T deg) { return deg * (kPi<T> / T(180)); }
template <class T> constexpr T rad2deg(T rad) { return rad * (T(180) / kPi<T>); }

}  // namespace adcs::math

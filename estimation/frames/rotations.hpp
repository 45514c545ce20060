// Elementary frame rotations (passive, "coordinate" rotations): R_k(θ) gives the components
// in frame B of a vector known in A, when B is A turned by +θ about its axis k.
// Vallado 4th ed. §3.3 Eq. 3-15; matches common/math/quaternion.hpp:
//   R3(θ) == to_dcm(from_axis_angle(UnitZ, θ)).
#pragma once
#include <cmath>

#include "common/math/types.hpp"

namespace adcs::est {

template <class T>
math::Mat3<T> rot1(T a) {
  const T c = std::cos(a), s = std::sin(a);
  math::Mat3<T> m;
  m << T(1), T(0), T(0), T(0), c, s, T(0), -s, c;
  return m;
}

template <class T>
math::Mat3<T> rot2(T a) {
  const T c = std::cos(a), s = std::sin(a);
  math::Mat3<T> m;
  m << c, T(0), -s, T(0), T(1), T(0), s, T(0), c;
  return m;
}

template <class T>
math::Mat3<T> rot3(T a) {
  const T c = std::cos(a), s = std::sin(a);
  math::Mat3<T> m;
  m << c, s, T(0), -s, c, T(0), T(0), T(0), T(1);
  return m;
}

}  // namespace adcs::est

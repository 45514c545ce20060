// Minimal 3-vector for the B-dot chain, usable with float and with the saturating Q<F>
// fixed-point type (Eigen is not needed for three independent axes and would not accept a
// saturating scalar without extra traits). Frames and units are carried by the variable names.
#pragma once

namespace adcs::control::bdot {

template <class T>
struct Vec3T {
  T x{}, y{}, z{};

  constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  friend constexpr Vec3T operator+(const Vec3T& a, const Vec3T& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3T operator-(const Vec3T& a, const Vec3T& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3T operator-(const Vec3T& a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr bool operator==(const Vec3T& a, const Vec3T& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend constexpr bool operator!=(const Vec3T& a, const Vec3T& b) { return !(a == b); }
};

}  // namespace adcs::control::bdot

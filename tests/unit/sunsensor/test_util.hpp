// Helpers of the sun-sensor tests: Fibonacci sphere, angle between vectors, percentiles.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/math/types.hpp"

namespace adcs::test_sun {

inline math::Vec3d fibonacci(int k, int n) {
  const double golden = 3.0 - std::sqrt(5.0);
  const double z = 1.0 - (2.0 * k + 1.0) / n;
  const double r = std::sqrt(1.0 - z * z);
  const double phi = math::kPi<double> * golden * k;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

inline double angle(const math::Vec3d& a, const math::Vec3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}
inline double angle_f(const math::Vec3f& a, const math::Vec3d& b) { return angle(a.cast<double>(), b); }

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min<double>(p * static_cast<double>(v.size()), static_cast<double>(v.size() - 1)));
  return v[i];
}

inline double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace adcs::test_sun

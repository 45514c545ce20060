// WGS-84 geodetic and geocentric coordinates of ECEF positions.
//
//  * ellipsoid: a = 6378137 m, f = 1/298.257223563 (NIMA TR8350.2, 3rd ed., Table 3.1);
//  * ecef_from_geodetic: Vallado 4th ed. Eq. 3-7 (N = a / sqrt(1 − e² sin² φ));
//  * geodetic_from_ecef: fixed-point iteration φ ← atan2(z + e² N sin φ, p) started from the
//    geocentric latitude (Vallado §3.4, Algorithm 12 idea), height from
//    h = p cos φ + z sin φ − a²/N (well conditioned at the poles). Each step shrinks the
//    error by ~e² (0.0067): at most kGeodeticMaxIter = 10 steps, stopping once the change is
//    below 4 ulp; 6 steps reach 1e-12 rad from any start. Valid for |r| > 100 km from the
//    centre (p = 0 and z = 0 together is rejected).
//  * geocentric: latitude φ' = atan2(z, p), radius |r| (what IGRF's spherical harmonics use).
// Units: metres and radians.
#pragma once
#include <cmath>
#include <limits>

#include "common/core/status.hpp"
#include "common/math/types.hpp"

namespace adcs::est {

template <class T> inline constexpr T kWgs84A = T(6378137.0);                 //!< [m]
template <class T> inline constexpr T kWgs84F = T(1.0 / 298.257223563);       //!< [-]
template <class T> inline constexpr T kWgs84E2 = kWgs84F<T> * (T(2) - kWgs84F<T>);  //!< e² [-]
inline constexpr int kGeodeticMaxIter = 10;

template <class T>
struct Geodetic {
  T lat = T(0);  //!< [rad] geodetic latitude, north positive
  T lon = T(0);  //!< [rad] east longitude, (−π, π]
  T alt = T(0);  //!< [m] height above the WGS-84 ellipsoid
};

template <class T>
struct Geocentric {
  T lat = T(0);     //!< [rad] geocentric latitude φ' (colatitude = π/2 − φ')
  T lon = T(0);     //!< [rad] east longitude
  T radius = T(0);  //!< [m] distance from the Earth's centre
};

template <class T>
math::Vec3<T> ecef_from_geodetic(const Geodetic<T>& g) {
  const T s = std::sin(g.lat), c = std::cos(g.lat);
  const T n = kWgs84A<T> / std::sqrt(T(1) - kWgs84E2<T> * s * s);
  return math::Vec3<T>((n + g.alt) * c * std::cos(g.lon), (n + g.alt) * c * std::sin(g.lon),
                       (n * (T(1) - kWgs84E2<T>) + g.alt) * s);
}

template <class T>
Result<Geodetic<T>> geodetic_from_ecef(const math::Vec3<T>& r_E) {
  const T p = std::sqrt(r_E.x() * r_E.x() + r_E.y() * r_E.y());
  const T z = r_E.z();
  if (!std::isfinite(p) || !std::isfinite(z) || (p + std::abs(z)) < T(1e5)) {
    return Status::InvalidArgument;
  }
  Geodetic<T> g;
  g.lon = std::atan2(r_E.y(), r_E.x());
  T lat = std::atan2(z, p);
  T n = kWgs84A<T>;
  for (int i = 0; i < kGeodeticMaxIter; ++i) {
    const T s = std::sin(lat);
    n = kWgs84A<T> / std::sqrt(T(1) - kWgs84E2<T> * s * s);
    const T next = std::atan2(z + kWgs84E2<T> * n * s, p);
    const T step = std::abs(next - lat);
    lat = next;
    if (step <= T(4) * std::numeric_limits<T>::epsilon()) {
      break;
    }
  }
  const T s = std::sin(lat);
  n = kWgs84A<T> / std::sqrt(T(1) - kWgs84E2<T> * s * s);
  g.lat = lat;
  g.alt = p * std::cos(lat) + z * s - kWgs84A<T> * kWgs84A<T> / n;
  return g;
}

template <class T>
Geocentric<T> geocentric_from_ecef(const math::Vec3<T>& r_E) {
  const T p = std::sqrt(r_E.x() * r_E.x() + r_E.y() * r_E.y());
  return Geocentric<T>{std::atan2(r_E.z(), p), std::atan2(r_E.y(), r_E.x()), r_E.norm()};
}

template <class T>
math::Vec3<T> ecef_from_geocentric(const Geocentric<T>& g) {
  const T c = std::cos(g.lat);
  return math::Vec3<T>(g.radius * c * std::cos(g.lon), g.radius * c * std::sin(g.lon),
                       g.radius * std::sin(g.lat));
}

}  // namespace adcs::est

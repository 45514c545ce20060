// Local North-East-Down frame L at a point given by latitude and longitude.
// Pass the geodetic latitude for a local-level frame on the ellipsoid, or the geocentric
// latitude for the spherical NED that IGRF's (X, Y, Z) = (north, east, down) refer to.
// Columns of dcm_EL are the N, E, D unit vectors in ECEF (Vallado 4th ed. Eq. 3-28 rotated to
// NED; Farrell & Barth, "The Global Positioning System and Inertial Navigation", §2.3).
#pragma once
#include <cmath>

#include "common/math/types.hpp"

namespace adcs::est {

/// dcm_EL: v_E = dcm_EL * v_L for v_L = (north, east, down).
template <class T>
math::Mat3<T> dcm_EL(T lat_rad, T lon_rad) {
  const T sp = std::sin(lat_rad), cp = std::cos(lat_rad);
  const T sl = std::sin(lon_rad), cl = std::cos(lon_rad);
  math::Mat3<T> m;
  m << -sp * cl, -sl, -cp * cl,
       -sp * sl, cl, -cp * sl,
       cp, T(0), -sp;
  return m;
}

/// dcm_LE = dcm_EL^T: v_L = dcm_LE * v_E.
template <class T>
math::Mat3<T> dcm_LE(T lat_rad, T lon_rad) { return dcm_EL(lat_rad, lon_rad).transpose(); }

}  // namespace adcs::est

// WGS-84 geodetic -> geocentric point, for IGRF's geodetic-input convenience.
// Kept local to the IGRF module (the frames module owns the general geodetic conversions);
// closed form, no iteration: ECEF meridian-plane coordinates from the ellipsoid
// (NIMA TR8350.2, 3rd ed., eq. 4-14), then the geocentric colatitude and the angle
// delta = geodetic latitude - geocentric latitude used to rotate NED vectors.
#pragma once
#include <cmath>

namespace adcs::est::igrf_detail {

inline constexpr double kWgs84A_m = 6378137.0;              //!< [m] semi-major axis
inline constexpr double kWgs84F = 1.0 / 298.257223563;      //!< flattening
inline constexpr double kWgs84E2 = kWgs84F * (2.0 - kWgs84F);  //!< first eccentricity^2

template <class T>
struct GeocentricPoint {
  T r_m;        //!< [m] geocentric radius
  T rho_m;      //!< [m] distance from the spin axis
  T z_m;        //!< [m] ECEF z
  T cos_colat;  //!< cos(geocentric colatitude) = z / r
  T sin_colat;  //!< sin(geocentric colatitude) = rho / r
  T cos_delta;  //!< cos(geodetic lat - geocentric lat)
  T sin_delta;  //!< sin(geodetic lat - geocentric lat)
};

template <class T>
GeocentricPoint<T> geodetic_to_geocentric(T lat_rad, T alt_m) {
  const T a = static_cast<T>(kWgs84A_m);
  const T e2 = static_cast<T>(kWgs84E2);
  const T sl = std::sin(lat_rad);
  const T cl = std::cos(lat_rad);
  const T n_m = a / std::sqrt(T(1) - e2 * sl * sl);  // prime-vertical radius of curvature
  GeocentricPoint<T> p{};
  p.rho_m = (n_m + alt_m) * cl;
  p.z_m = (n_m * (T(1) - e2) + alt_m) * sl;
  p.r_m = std::sqrt(p.rho_m * p.rho_m + p.z_m * p.z_m);
  p.cos_colat = p.z_m / p.r_m;  // = sin(geocentric latitude)
  p.sin_colat = p.rho_m / p.r_m;  // = cos(geocentric latitude)
  p.cos_delta = cl * p.sin_colat + sl * p.cos_colat;
  p.sin_delta = sl * p.sin_colat - cl * p.cos_colat;
  return p;
}

}  // namespace adcs::est::igrf_detail

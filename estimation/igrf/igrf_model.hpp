// IGRF-14 geomagnetic main-field model, degree N <= 13, scalar T (float on the boards).
//
// Use: set_date() once per epoch of use (it interpolates the Gauss coefficients, the costly
// part is then gone), then field_*() as often as needed. Output in nanotesla (suffix _nT;
// multiply by 1e-9 for tesla).
//
// Frames: "geocentric NED" is X north (towards decreasing colatitude), Y east, Z down
// (towards the Earth's centre) at the geocentric point (r, colatitude, east longitude);
// "geodetic NED" is the same rotated about east so that Z is along the WGS-84 ellipsoid
// normal (what BGS/NOAA calculators print for geodetic input); E is ECEF (ITRF-like, the frame
// the IGRF coefficients are expressed in).
//
// References: Alken et al. 2021, "International Geomagnetic Reference Field: the thirteenth
// generation", EPS 73:49, eqs. 1-2 (potential, reference radius a = 6371.2 km, linear
// interpolation between 5-year epochs, SV after the last DGRF/IGRF epoch); IGRF-14 (IAGA
// 2024) coefficients from data/igrf/IGRF14.SHC. Seed 001 App. E.3 for the degree choice.
#pragma once
#include "common/core/status.hpp"
#include "common/math/types.hpp"
#include "estimation/igrf/igrf14_coeffs.hpp"
#include "estimation/igrf/schmidt_recurrence.hpp"

namespace adcs::est {

/// IGRF reference radius a [m] (Alken et al. 2021, eq. 1).
inline constexpr double kIgrfRadius_m = 6371200.0;
/// First and last decimal year accepted by IgrfModel::set_date().
inline constexpr double kIgrfFirstYear = igrf14::kFirstEpoch;
inline constexpr double kIgrfLastYear = igrf14::kLastEpoch;

/// Onboard truncation degree (docs/IGRF.md: degree 10 keeps the 630 km truncation error
/// below 25 nT max |dB|, against about 100 nT for degree 8; seed 001 Table E.3).
inline constexpr int kIgrfOnboardDegree = 10;

template <class T, int N>
class IgrfModel {
  static_assert(N >= 1 && N <= igrf14::kMaxDegree, "IGRF-14 has degrees 1..13");

 public:
  static constexpr int kDegree = N;
  static constexpr int kSize = (N + 1) * (N + 2) / 2;  //!< triangular (n, m) slots

  /// Interpolate g, h to a decimal year in [1900, 2030] (linear between 5-year epochs; after
  /// 2025 the 2030 column is 2025 + 5 SV, so this is the IGRF SV extrapolation).
  /// OutOfRange outside [1900, 2030] or for NaN; the previous date is kept then.
  [[nodiscard]] Status set_date(T decimal_year);

  bool date_set() const { return date_set_; }
  T decimal_year() const { return year_; }  //!< [year] of the last successful set_date()

  /// Gauss coefficients at the set date [nT], 1 <= n <= N, 0 <= m <= n (h(n,0) = 0).
  T g_nT(int n, int m) const { return g_[igrf_detail::tri(n, m)]; }
  T h_nT(int n, int m) const { return h_[igrf_detail::tri(n, m)]; }

  /// Field in geocentric NED [nT] at geocentric radius r_m [m], colatitude [rad] (0 at the
  /// north pole, pole-safe) and east longitude [rad].
  /// NotReady before set_date(); InvalidArgument for r_m <= 0 or non-finite input.
  [[nodiscard]] Result<math::Vec3<T>> field_ned_nT(T r_m, T colat_rad, T lon_rad) const;

  /// Field in ECEF [nT] at ECEF position r_E_m [m] (no trigonometric calls).
  [[nodiscard]] Result<math::Vec3<T>> field_ecef_nT(const math::Vec3<T>& r_E_m) const;

  /// Field in geodetic NED [nT] at WGS-84 geodetic latitude [rad], longitude [rad] and
  /// height above the ellipsoid [m] (geodetic -> geocentric, then the vector is rotated back
  /// to the ellipsoid normal, as the BGS igrf_utils gg_to_geo/ rotation does).
  [[nodiscard]] Result<math::Vec3<T>> field_geodetic_ned_nT(T lat_rad, T lon_rad, T alt_m) const;

  /// Core synthesis [nT], geocentric NED, from a/r and the sines/cosines of colatitude and
  /// longitude. No checks; callers above validate.
  math::Vec3<T> synthesize(T a_over_r, T cos_colat, T sin_colat, T cos_lon, T sin_lon) const;

 private:
  T g_[kSize]{};  //!< [nT]
  T h_[kSize]{};  //!< [nT]
  T year_{0};
  bool date_set_{false};
};

/// Rotate a geocentric NED vector to ECEF at the point with the given colatitude/longitude
/// sines and cosines: v_E = v_N * north + v_E * east + v_D * down.
template <class T>
math::Vec3<T> ned_to_ecef(const math::Vec3<T>& v_ned, T cos_colat, T sin_colat, T cos_lon,
                          T sin_lon) {
  const math::Vec3<T> north(-cos_colat * cos_lon, -cos_colat * sin_lon, sin_colat);
  const math::Vec3<T> east(-sin_lon, cos_lon, T(0));
  const math::Vec3<T> down(-sin_colat * cos_lon, -sin_colat * sin_lon, -cos_colat);
  return v_ned.x() * north + v_ned.y() * east + v_ned.z() * down;
}

// Instantiated in igrf_model.cpp; other (T, N) need igrf_model_impl.hpp.
extern template class IgrfModel<float, 8>;
extern template class IgrfModel<float, 10>;
extern template class IgrfModel<float, 13>;
extern template class IgrfModel<double, 8>;
extern template class IgrfModel<double, 10>;
extern template class IgrfModel<double, 13>;

using IgrfOnboard = IgrfModel<float, kIgrfOnboardDegree>;  //!< the flight configuration
using IgrfFull = IgrfModel<double, 13>;                    //!< reference / ground

}  // namespace adcs::est

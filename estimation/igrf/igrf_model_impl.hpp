// Definitions of IgrfModel<T, N>. Included by igrf_model.cpp (explicit instantiations);
// include it directly only for a (T, N) that is not instantiated there.
#pragma once
#include <cmath>

#include "estimation/frames/geodetic.hpp"
#include "estimation/igrf/igrf_model.hpp"

namespace adcs::est {

template <class T, int N>
Status IgrfModel<T, N>::set_date(T decimal_year) {
  // The negated comparison also rejects NaN.
  if (!(decimal_year >= static_cast<T>(kIgrfFirstYear) &&
        decimal_year <= static_cast<T>(kIgrfLastYear))) {
    return Status::OutOfRange;
  }
  const T years = decimal_year - static_cast<T>(igrf14::kFirstEpoch);
  int i = static_cast<int>(years / static_cast<T>(igrf14::kEpochStep));
  if (i > igrf14::kEpochCount - 2) i = igrf14::kEpochCount - 2;  // 2030.0 itself
  const T frac = (years - static_cast<T>(i * igrf14::kEpochStep)) /
                 static_cast<T>(igrf14::kEpochStep);
  const std::int32_t* c0 = igrf14::kGh_cnT[i];
  const std::int32_t* c1 = igrf14::kGh_cnT[i + 1];
  const T cnt_to_nT = T(0.01);
  auto interp = [&](int k) {
    const T v0 = static_cast<T>(c0[k]);
    return (v0 + frac * (static_cast<T>(c1[k]) - v0)) * cnt_to_nT;
  };
  for (int n = 1; n <= N; ++n) {
    const int base = n * n - 1;  // packed index of g(n,0), see igrf14_coeffs.hpp
    g_[igrf_detail::tri(n, 0)] = interp(base);
    h_[igrf_detail::tri(n, 0)] = T(0);
    for (int m = 1; m <= n; ++m) {
      g_[igrf_detail::tri(n, m)] = interp(base + 2 * m - 1);
      h_[igrf_detail::tri(n, m)] = interp(base + 2 * m);
    }
  }
  year_ = decimal_year;
  date_set_ = true;
  return Status::Ok;
}

// Field components from V = a sum (a/r)^(n+1) sum (g cos m phi + h sin m phi) P(n,m)
// (Alken et al. 2021 eq. 1), B = -grad V:
//   X =  sum (a/r)^(n+2) sum (g cos + h sin) dP/dtheta
//   Y =  sum (a/r)^(n+2) sum m (g sin - h cos) P / sin(theta)
//   Z = -sum (n+1) (a/r)^(n+2) sum (g cos + h sin) P
// With P = u^m R (schmidt_recurrence.hpp): P/u = u^(m-1) R and
// dP/dtheta = m x u^(m-1) R - u^(m+1) dR/dx, so no division by u = sin(theta) occurs and the
// poles need no special case. Loop over m outside, n inside: O(N) state, sums per m are then
// scaled by the powers of u. cos(m phi), sin(m phi) by the angle-addition recurrence.
template <class T, int N>
math::Vec3<T> IgrfModel<T, N>::synthesize(T a_over_r, T x, T u, T cos_lon, T sin_lon) const {
  const auto& rec = igrf_detail::kSchmidt<T, N>;
  T rpow[N + 1];  // (a/r)^(n+2)
  rpow[0] = a_over_r * a_over_r;
  for (int n = 1; n <= N; ++n) rpow[n] = rpow[n - 1] * a_over_r;

  T bx = T(0), by = T(0), bz = T(0);
  T cm = T(1), sm = T(0);        // cos(m phi), sin(m phi)
  T um_1 = T(0), um = T(1);      // u^(m-1) (unused for m = 0), u^m
  for (int m = 0; m <= N; ++m) {
    T r2 = T(0), dr2 = T(0);                 // R(n-2,m), dR(n-2,m)/dx
    T r1 = rec.diag[m], dr1 = T(0);          // R(n-1,m), dR(n-1,m)/dx, start at n = m
    T s_r = T(0), s_dr = T(0), s_rn1 = T(0), s_y = T(0);
    for (int n = m; n <= N; ++n) {
      T rn = r1, drn = dr1;
      if (n > m) {
        const int k = igrf_detail::tri(n, m);
        rn = rec.a[k] * x * r1 - rec.b[k] * r2;
        drn = rec.a[k] * (r1 + x * dr1) - rec.b[k] * dr2;
        r2 = r1;
        dr2 = dr1;
        r1 = rn;
        dr1 = drn;
      }
      if (n == 0) continue;  // monopole: no coefficient
      const int k = igrf_detail::tri(n, m);
      const T gc = g_[k] * cm + h_[k] * sm;
      const T gs = g_[k] * sm - h_[k] * cm;
      const T w = rpow[n];
      s_r += w * gc * rn;
      s_rn1 += w * static_cast<T>(n + 1) * gc * rn;
      s_dr += w * gc * drn;
      s_y += w * gs * rn;
    }
    const T fm = static_cast<T>(m);
    const T um1 = um * u;  // u^(m+1)
    bx += fm * x * um_1 * s_r - um1 * s_dr;
    by += fm * um_1 * s_y;
    bz -= um * s_rn1;
    // advance m
    const T c_next = cm * cos_lon - sm * sin_lon;
    sm = sm * cos_lon + cm * sin_lon;
    cm = c_next;
    um_1 = um;
    um = um1;
  }
  return math::Vec3<T>(bx, by, bz);
}

template <class T, int N>
Result<math::Vec3<T>> IgrfModel<T, N>::field_ned_nT(T r_m, T colat_rad, T lon_rad) const {
  if (!date_set_) return Status::NotReady;
  if (!(r_m > T(0)) || !std::isfinite(r_m) || !std::isfinite(colat_rad) ||
      !std::isfinite(lon_rad)) {
    return Status::InvalidArgument;
  }
  const T a_over_r = static_cast<T>(kIgrfRadius_m) / r_m;
  return synthesize(a_over_r, std::cos(colat_rad), std::sin(colat_rad), std::cos(lon_rad),
                    std::sin(lon_rad));
}

template <class T, int N>
Result<math::Vec3<T>> IgrfModel<T, N>::field_ecef_nT(const math::Vec3<T>& r_E_m) const {
  if (!date_set_) return Status::NotReady;
  if (!r_E_m.allFinite()) return Status::InvalidArgument;
  const T rho = std::sqrt(r_E_m.x() * r_E_m.x() + r_E_m.y() * r_E_m.y());
  const T r = std::sqrt(rho * rho + r_E_m.z() * r_E_m.z());
  if (!(r > T(0))) return Status::InvalidArgument;
  const T x = r_E_m.z() / r;
  const T u = rho / r;
  // On the spin axis the longitude is undefined: take 0 (the field vector is still right
  // because ned_to_ecef uses the same longitude).
  const T cl = rho > T(0) ? r_E_m.x() / rho : T(1);
  const T sl = rho > T(0) ? r_E_m.y() / rho : T(0);
  const math::Vec3<T> b_ned = synthesize(static_cast<T>(kIgrfRadius_m) / r, x, u, cl, sl);
  return ned_to_ecef(b_ned, x, u, cl, sl);
}

template <class T, int N>
Result<math::Vec3<T>> IgrfModel<T, N>::field_geodetic_ned_nT(T lat_rad, T lon_rad,
                                                             T alt_m) const {
  if (!date_set_) return Status::NotReady;
  if (!std::isfinite(lat_rad) || !std::isfinite(lon_rad) || !std::isfinite(alt_m)) {
    return Status::InvalidArgument;
  }
  // WGS-84 geodetic -> ECEF in the meridian plane of the point (estimation/frames,
  // Vallado Eq. 3-7 / NIMA TR8350.2 eq. 4-14): x = distance from the spin axis, z = ECEF z.
  const math::Vec3<T> r_M = ecef_from_geodetic(Geodetic<T>{lat_rad, T(0), alt_m});
  const T rho = r_M.x();
  const T z = r_M.z();
  const T r = std::sqrt(rho * rho + z * z);
  if (!(r > T(0))) return Status::InvalidArgument;
  const T cos_colat = z / r;    // = sin(geocentric latitude)
  const T sin_colat = rho / r;  // = cos(geocentric latitude)
  const math::Vec3<T> b = synthesize(static_cast<T>(kIgrfRadius_m) / r, cos_colat, sin_colat,
                                     std::cos(lon_rad), std::sin(lon_rad));
  // Rotate about east by delta = geodetic - geocentric latitude (geodetic north/down from
  // geocentric north/down), as BGS igrf_utils does after gg_to_geo.
  const T sl = std::sin(lat_rad);
  const T cl = std::cos(lat_rad);
  const T cos_delta = cl * sin_colat + sl * cos_colat;
  const T sin_delta = sl * sin_colat - cl * cos_colat;
  return math::Vec3<T>(b.x() * cos_delta + b.z() * sin_delta, b.y(),
                       b.z() * cos_delta - b.x() * sin_delta);
}

}  // namespace adcs::est

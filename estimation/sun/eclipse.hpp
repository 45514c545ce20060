// Earth shadow models for a satellite (spherical Earth, no atmosphere, no Moon).
//
// 1. Cylindrical (seed 001 §4.4.1, Eq. 4.1–4.4; Vallado 4th ed. Algorithm 34 "cylindrical"):
//    point Sun at infinity; the satellite is in shadow when it is behind the Earth
//    (r·ŝ < 0) and closer to the Earth–Sun axis than R⊕ (d = |r × ŝ| < R⊕).
//    Seed check (tests/unit/sun/eclipse_test.cpp): the text defines θ as the angle between
//    −R_Ese (satellite -> Earth; the text calls it "Earth to satellite", but Eq. 4.2 needs
//    R_Ese = Earth -> satellite) and R_sS, and then d = |R_Ese| sin θ (4.1) and "d < r_E and
//    θ < 90°" are right. Eq. 4.3 as printed (and 4.4 after it) uses −R_ES in place of
//    −R_Ese: θ is then ~180° for every LEO position, d ~ 0, and no eclipse is ever found.
// 2. Conical with illuminated fraction (seed 000 §3.5 after Wertz, "Spacecraft Attitude
//    Determination and Control" §3.5): seen from the satellite, the Sun disc has angular
//    radius ρ☉ = asin(R☉/D☉), the Earth disc ρ⊕ = asin(R⊕/D⊕), separated by θ.
//      θ ≥ ρ☉ + ρ⊕            sunlit,      fraction 1
//      θ ≤ ρ⊕ − ρ☉            umbra,       fraction 0
//      θ ≤ ρ☉ − ρ⊕            antumbra (annular, beyond the umbra cone tip), 1 − ρ⊕²/ρ☉²
//      otherwise              penumbra,    fraction = 1 − (overlap area)/(π ρ☉²)
//    with the overlap of two flat discs (lens area). Seed 000 prints the umbra condition as
//    "S < D☉ or D☉ < S + C and ρ⊕ − ρ☉ > θ"; the "or" must be "and" (it would otherwise be
//    always true), and ρ⊕ − ρ☉ > θ alone already implies both distance conditions.
//    Treating the discs as flat is the model's main approximation: the Earth limb at ρ⊕ ≈ 64°
//    (LEO) curves differently from a flat circle, which changes the fraction by ~1e-3; the
//    test compares against a brute-force 3-D ray count and finds event times within 5 s.
// Positions in km, frame N (any inertial frame, as long as Sun and satellite share it).
#pragma once
#include <cmath>
#include <cstdint>

#include "common/core/status.hpp"
#include "common/math/types.hpp"

namespace adcs::est {

template <class T> inline constexpr T kEarthRadiusKm = T(6378.137);  //!< [km] WGS-84 a
template <class T> inline constexpr T kSunRadiusKm = T(695700.0);    //!< [km] IAU 2015 B3 nominal

enum class Shadow : std::uint8_t { Sunlit = 0, Penumbra, Umbra, Antumbra };

template <class T>
struct Illumination {
  T fraction = T(1);           //!< [-] visible fraction of the solar disc, 0..1
  Shadow state = Shadow::Sunlit;
  T rho_sun = T(0);            //!< [rad] apparent radius of the Sun
  T rho_earth = T(0);          //!< [rad] apparent radius of the Earth
  T theta = T(0);              //!< [rad] angular separation of their centres
};

/// Cylindrical shadow: true if in shadow. sHat_N: unit Earth -> Sun vector.
template <class T>
bool in_shadow_cylindrical(const math::Vec3<T>& r_sat_N_km, const math::Vec3<T>& sHat_N,
                           T earth_radius_km = kEarthRadiusKm<T>) {
  const T along = r_sat_N_km.dot(sHat_N);
  if (along >= T(0)) {
    return false;
  }
  const math::Vec3<T> perp = r_sat_N_km - along * sHat_N;
  return perp.squaredNorm() < earth_radius_km * earth_radius_km;
}

/// Length of the Earth's umbra cone behind the Earth [km]: C = R⊕ S / (R☉ − R⊕) (seed 000 §3.5).
template <class T>
T umbra_cone_length_km(T sun_dist_km, T earth_radius_km = kEarthRadiusKm<T>,
                       T sun_radius_km = kSunRadiusKm<T>) {
  return earth_radius_km * sun_dist_km / (sun_radius_km - earth_radius_km);
}

namespace detail {

/// Area of the segment cut from a disc of radius rad by a chord at distance d from its
/// centre (|d| <= rad): rad²(φ − sin φ cos φ), φ = half-angle. Cancellation-free for thin
/// segments (φ from atan2, and a series below φ = 1e-2), so it also works in float.
template <class T>
T segment_area(T rad, T d) {
  const T h2 = (rad - d) * (rad + d);
  const T phi = std::atan2(std::sqrt(h2 > T(0) ? h2 : T(0)), d);
  if (phi < T(1e-2)) {
    const T p2 = phi * phi;
    return rad * rad * phi * p2 * (T(2) / T(3) - p2 * (T(2) / T(15)));
  }
  return rad * rad * (phi - std::sin(phi) * std::cos(phi));
}

/// Overlap area of discs of radii a, b whose centres are c apart, |a − b| < c < a + b.
template <class T>
T lens_area(T a, T b, T c) {
  const T x = (c * c + a * a - b * b) / (T(2) * c);  // chord distance from centre of disc a
  return segment_area(a, x) + segment_area(b, c - x);
}

}  // namespace detail

/// Conical shadow with the illuminated fraction. InvalidArgument if the satellite is not
/// outside the Earth or coincides with the Sun.
template <class T>
Result<Illumination<T>> illumination_conical(const math::Vec3<T>& r_sat_N_km, const math::Vec3<T>& r_sun_N_km,
                                             T earth_radius_km = kEarthRadiusKm<T>,
                                             T sun_radius_km = kSunRadiusKm<T>) {
  const math::Vec3<T> to_sun = r_sun_N_km - r_sat_N_km;
  const T d_sun = to_sun.norm();
  const T d_earth = r_sat_N_km.norm();
  if (!(d_earth > earth_radius_km) || !(d_sun > sun_radius_km) || !std::isfinite(d_sun)) {
    return Status::InvalidArgument;
  }
  Illumination<T> il;
  il.rho_sun = std::asin(sun_radius_km / d_sun);
  il.rho_earth = std::asin(earth_radius_km / d_earth);
  // Angle between satellite->Sun and satellite->Earth (−r_sat); atan2 keeps precision near 0.
  il.theta = std::atan2(to_sun.cross(-r_sat_N_km).norm(), -to_sun.dot(r_sat_N_km));
  const T a = il.rho_sun, b = il.rho_earth, c = il.theta;
  if (c >= a + b) {
    il.fraction = T(1);
    il.state = Shadow::Sunlit;
  } else if (c <= b - a) {
    il.fraction = T(0);
    il.state = Shadow::Umbra;
  } else if (c <= a - b) {
    il.fraction = T(1) - (b * b) / (a * a);
    il.state = Shadow::Antumbra;
  } else {
    const T f = T(1) - detail::lens_area(a, b, c) / (math::kPi<T> * a * a);
    il.fraction = f < T(0) ? T(0) : (f > T(1) ? T(1) : f);
    il.state = Shadow::Penumbra;
  }
  return il;
}

}  // namespace adcs::est

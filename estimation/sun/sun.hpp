// Low-precision solar ephemeris: geocentric Sun direction and distance.
//
// Astronomical Almanac low-precision formulae (AA 2006 p. C5, "Sun"), as given by Vallado,
// "Fundamentals of Astrodynamics and Applications" 4th ed., Algorithm 29 (SUN):
//   λ_M = 280.460° + 36000.771° T           (mean longitude)
//   M   = 357.5291092° + 35999.05034° T     (mean anomaly)
//   λ   = λ_M + 1.914666471° sin M + 0.019994643° sin 2M   (ecliptic longitude, β = 0)
//   r   = 1.000140612 − 0.016708617 cos M − 0.000139589 cos 2M   [AU]
//   ε   = 23.439291° − 0.0130042° T          (obliquity)
//   r_M = r (cos λ, cos ε sin λ, sin ε sin λ)
// T: Julian centuries of TT since J2000.0 (Vallado uses UT1 for λ_M; TT − UT1 ≈ 69 s moves
// the Sun by 0.0008°, far below the model's 0.01°). The constants refer to the mean equinox
// and equator of date (frame M) and include the annual aberration, so the result is the
// *apparent* direction, mean of date, without nutation. sun_N() then rotates it into TEME
// (N) with dcm_NM (nutation + equation of the equinoxes, precession_nutation.hpp).
// Verified against ERFA epv00 (tests/unit/sun): see README.md for the measured errors.
#pragma once
#include "common/math/types.hpp"
#include "estimation/time/calendar.hpp"

namespace adcs::est {

inline constexpr double kAuKm = 149597870.7;  //!< astronomical unit [km] (IAU 2012 Res. B2)

struct SunVector {
  math::Vec3d sHat;       //!< unit vector Earth centre -> Sun, frame given by the function
  double dist_km = 0.0;   //!< [km] Earth centre -> Sun distance
};

/// Sun in the mean-of-date frame M (apparent, see above).
SunVector sun_mod(const JulianDate& jd_tt);
/// Sun in N = TEME of date (the project's inertial frame, docs/FRAMES.md): sHat_N, dist.
SunVector sun_N(const JulianDate& jd_tt);
/// Sun in J2000 (J): dcm_MJ^T applied to sun_mod().
SunVector sun_J2000(const JulianDate& jd_tt);

}  // namespace adcs::est

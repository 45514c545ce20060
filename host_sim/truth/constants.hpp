// Physical constants of the truth model (SI). Each value names its source.
#pragma once

namespace adcs::sim {

constexpr double kMuEarth = 3.986004418e14;        //!< [m^3/s^2] GM of the Earth (WGS 84 / IERS 2010)
constexpr double kEarthRadius = 6378137.0;          //!< [m] WGS 84 equatorial radius
constexpr double kEarthRotationRate = 7.2921150e-5; //!< [rad/s] IERS 2010 nominal Earth rotation rate
constexpr double kSpeedOfLight = 299792458.0;       //!< [m/s] exact (SI)
constexpr double kAstronomicalUnit = 1.495978707e11;  //!< [m] exact (IAU 2012 Resolution B2)
constexpr double kSolarConstant = 1366.0;           //!< [W/m^2] TSI used by seed 001 §2.5.3
/// Mean solar radiation pressure at 1 AU, seed 001 Eq. (2.16): P = F_solar / c = 4.5565e-6 N/m^2.
constexpr double kSolarPressure1Au = kSolarConstant / kSpeedOfLight;  //!< [N/m^2]

}  // namespace adcs::sim

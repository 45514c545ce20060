// WGS-72 constants as used by SGP4 and by Vallado's verification output (tcppver.out).
// Source: Vallado et al. 2006, AIAA 2006-6753, sect. "Gravitational constants" ("wgs72").
#pragma once

namespace adcs::est::wgs72 {

constexpr double kMu_km3_s2 = 398600.8;     //!< [km^3/s^2] earth gravitational parameter
constexpr double kRadiusEarth_km = 6378.135;  //!< [km] equatorial radius
constexpr double kJ2 = 0.001082616;         //!< [-] zonal harmonics
constexpr double kJ3 = -0.00000253881;      //!< [-]
constexpr double kJ4 = -0.00000165597;      //!< [-]
constexpr double kJ3oJ2 = kJ3 / kJ2;        //!< [-]

}  // namespace adcs::est::wgs72

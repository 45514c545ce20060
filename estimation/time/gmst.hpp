// Greenwich mean sidereal time, IAU-82 expression (Aoki et al. 1982), the form SGP4 is
// meant to be used with: Vallado, Crawford, Hujsak & Kelso, "Revisiting Spacetrack
// Report #3", AIAA 2006-6753, function gstime; Vallado 4th ed. Eq. 3-47:
//   GMST[s] = 67310.54841 + (876600 h + 8640184.812866 s) T + 0.093104 T² − 6.2e-6 T³,
//   T = Julian centuries of UT1 since J2000.0.
// Onboard UT1 = UTC (< 0.9 s, ≤ 0.004°). Cross-checked against erfa.gmst82.
#pragma once
#include "estimation/time/calendar.hpp"

namespace adcs::est {

/// GMST [rad] in [0, 2π) of a split JD in UT1 (pass the UTC JD onboard).
double gmst82_rad(const JulianDate& jd_ut1);

}  // namespace adcs::est
